# couplet-solid flap.inp --adapter adapter.yml (the preCICE CalculiX adapter's layout: the
# nodes of the deck's *SURFACE SWET, found as S + the upper-case patch name)
participants:
  Solid:
    interfaces:
      - nodes-mesh: Solid-Mesh
        patch: wet
        read-data: [Force]
        write-data: [Displacement]
precice-config-file: ../couplet-config.xml

# couplet-solid flap.inp --adapter adapter.yml, in the preCICE CalculiX adapter's layout:
# patch `surface` is the deck's node set NSURFACE (N + the upper-case patch name).
participants:
  Solid:
    interfaces:
      - nodes-mesh: Solid-Mesh
        patch: surface
        read-data: [Force]
        write-data: [Displacement]
precice-config-file: ../couplet-config.xml

# config-examples/perpendicular-flap/solid/adapter.yml (the CalculiX adapter's layout) with
# write-data misspelt (line 9).
participants:
  Solid:
    interfaces:
      - nodes-mesh: Solid-Mesh
        patch: surface
        read-data: [Force]
        write-dta: [Displacement]
precice-config-file: ../couplet-config.xml

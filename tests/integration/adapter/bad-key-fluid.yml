# config-examples/perpendicular-flap/fluid/adapter.yml with read-data misspelt (line 12).
participant: Fluid
coupling-config: ../couplet-config.xml
interfaces:
  - mesh: Fluid-Mesh-Centres
    patch: flap
    location: face-centres
    write-data: [Force]
  - mesh: Fluid-Mesh-Nodes
    patch: flap
    location: points
    raed-data: [Displacement]

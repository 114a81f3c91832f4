# couplet-fluid fluid-coarse.yml --adapter adapter.yml
participant: Fluid
coupling-config: ../couplet-config.xml
interfaces:
  - mesh: Fluid-Mesh-Centres      # one vertex per flap face: the fluid writes the face forces
    patch: flap
    location: face-centres
    write-data: [Force]
  - mesh: Fluid-Mesh-Nodes        # one vertex per flap point: the fluid reads the displacement
    patch: flap
    location: points
    read-data: [Displacement]

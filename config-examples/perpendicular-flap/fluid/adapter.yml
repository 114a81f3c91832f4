# couplet-fluid fluid.yml --adapter adapter.yml: the fluid writes the forces on the flap's faces
# and reads the displacement of the flap's points (mesh-motion patch `flap: coupled`).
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
    read-data: [Displacement]

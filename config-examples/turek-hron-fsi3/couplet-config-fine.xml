<?xml version="1.0" encoding="UTF-8" ?>
<!-- Turek-Hron FSI3, fine: couplet-fluid (65503 cells) and couplet-solid (40 x 4 C3D20R), window 0.0005 s,
     serial-implicit with IQN-ILS on the displacement (preCICE v3 dialect).
     The fluid maps both ways: its face forces onto the structure's nodes (conservative), the
     structure's displacements onto its flap points (consistent). 2D meshes: x, y; forces per
     unit depth. -->
<precice-configuration>
  <data:vector name="Force" />
  <data:vector name="Displacement" />

  <mesh name="Fluid-Mesh-Centres" dimensions="2">
    <use-data name="Force" />
  </mesh>
  <mesh name="Fluid-Mesh-Nodes" dimensions="2">
    <use-data name="Displacement" />
  </mesh>
  <mesh name="Solid-Mesh" dimensions="2">
    <use-data name="Force" />
    <use-data name="Displacement" />
  </mesh>

  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh-Centres" />
    <provide-mesh name="Fluid-Mesh-Nodes" />
    <receive-mesh name="Solid-Mesh" from="Solid" />
    <write-data name="Force" mesh="Fluid-Mesh-Centres" />
    <read-data name="Displacement" mesh="Fluid-Mesh-Nodes" />
    <mapping:rbf-global-direct direction="write" from="Fluid-Mesh-Centres" to="Solid-Mesh" constraint="conservative">
      <basis-function:thin-plate-splines />
    </mapping:rbf-global-direct>
    <mapping:rbf-global-direct direction="read" from="Solid-Mesh" to="Fluid-Mesh-Nodes" constraint="consistent">
      <basis-function:thin-plate-splines />
    </mapping:rbf-global-direct>
  </participant>

  <participant name="Solid">
    <provide-mesh name="Solid-Mesh" />
    <read-data name="Force" mesh="Solid-Mesh" />
    <write-data name="Displacement" mesh="Solid-Mesh" />
    <watch-point name="A" mesh="Solid-Mesh" coordinate="0.6;0.2" />
  </participant>

  <m2n:sockets acceptor="Fluid" connector="Solid" exchange-directory=".." />

  <!-- Serial: the fluid first, the structure on its forces, the displacement accelerated. On
       the medium mesh released at 2 s, 4.30 iterations per window to 3.31 s against 5.26 in
       parallel with the same history: 20-30 % fewer while the swing grows, about as many once
       it is large. An iteration costs the structure's solve on top of the fluid's (14 % on this
       mesh, where the structure waited 85 % of the time in the parallel scheme). The parallel
       scheme's tuned weighting (displacement 1e6 x force, README) gave 5.24 in the large swing
       on this mesh, but more than 800 / 80 in the small one. -->
  <coupling-scheme:serial-implicit>
    <participants first="Fluid" second="Solid" />
    <max-time value="7.0" />
    <time-window-size value="0.0005" />
    <max-iterations value="50" />
    <!-- The first guess of each window extrapolated from the last three (a Couplet extension):
         with the flap's ALPHA=-0.05 the windows follow each other smoothly, and the quadratic
         guess saves iterations (README). -->
    <extrapolation-order value="2" />
    <exchange data="Force" mesh="Solid-Mesh" from="Fluid" to="Solid" />
    <exchange data="Displacement" mesh="Solid-Mesh" from="Solid" to="Fluid" />
    <relative-convergence-measure data="Force" mesh="Solid-Mesh" limit="1e-3" />
    <relative-convergence-measure data="Displacement" mesh="Solid-Mesh" limit="1e-3" />
    <acceleration:IQN-ILS>
      <data name="Displacement" mesh="Solid-Mesh" />
      <preconditioner type="residual-sum" />
      <initial-relaxation value="0.1" />
      <!-- 200 columns from 20 windows: 50 columns kept only the last 5 windows (9.3 iterations
           per window just after the release at 2 s). 800 columns from 80 windows take fewer
           iterations while the swing is small (3.8 per window), but stall once it is large
           (50 iterations in a window at u_y(A) 19 mm, t = 2.94 s): the windows of an earlier
           phase of the swing no longer fit (README). -->
      <max-used-iterations value="200" />
      <time-windows-reused value="20" />
      <filter type="QR2" limit="1e-3" />
    </acceleration:IQN-ILS>
  </coupling-scheme:serial-implicit>
</precice-configuration>

# Every key of the case file, each with a value other than its default (CaseReaderTest
# checks every field of CaseConfig; CaseReferenceTest that every declared key is here).
mesh:
  file: ../gmsh/channel_41.msh
  scale: 2.0
  patch-types: {walls: wall, frontAndBack: empty}
fluid:
  density: 1.5e3
  viscosity: 1e-3
time: {start: 0.5, end: 10, step: 0.001}
schemes:
  time: euler
  convection: limited-linear
  limited-linear-coefficient: 0.5
  gradient: least-squares
  laplacian-limiter: 0.33
  gradient-limiter: 0.5
pimple:
  outer-correctors: 3
  correctors: 4
  non-orthogonal-correctors: 1
  momentum-predictor: false
  convecting-flux: extrapolated
  relaxation: {U: 0.7, p: 0.3}
  residual-control: {U: 1e-4, p: 1e-3}
  reference-cell: 7
  reference-value: 2.5
solvers:
  p: {method: pcg, preconditioner: amg, tolerance: 1e-7, relative-tolerance: 0.05, max-iterations: 200}
  p-final: {preconditioner: jacobi, tolerance: 1e-9}
  U: {method: bicgstab, preconditioner: jacobi, tolerance: 1e-9, relative-tolerance: 0.2, max-iterations: 50}
  U-final: {method: bicgstab, preconditioner: none, tolerance: 1e-10, relative-tolerance: 0.01, max-iterations: 60}
boundary:
  inlet:
    velocity: {type: parabolic-inflow, mean: 2.0, direction: [2, 0, 0], across: [0, 3, 0], from: 0.1, to: 0.41, ramp: 2.0}
    pressure: zero-gradient
  outlet: {velocity: zero-gradient, pressure: {type: fixed-value, value: -1.5}}
  walls: {velocity: {type: fixed-value, value: [1, 0, 0.5]}, pressure: slip}
  frontAndBack: empty
mesh-motion:
  diffusivity: quadratic-inverse-distance
  distance-patches: [walls, inlet]
  matrix: initial-mesh
  boundary:
    walls: coupled
    inlet: fixed
    outlet: {type: oscillating, amplitude: [0.01, 0, 0], frequency: 2.0, wavelength: 0.5, wave-direction: [0, 0, 4]}
    frontAndBack: empty
  solver: {method: bicgstab, preconditioner: dilu, tolerance: 1e-7, relative-tolerance: 0.001, max-iterations: 300}
output:
  directory: out/run1
  vtu-interval: 0.1
  restart-interval: 0.5
  forces: {obstacle: [walls], inflow: inlet}
initial: {velocity: [0.5, 0.25, 0], pressure: 2.5}

# Turek-Hron FSI3, the fluid on the medium CFD mesh (21512 cells; python3
# ../../turek-hron-cfd/make-mesh.py --level medium --output ../runs/turek-hron-cfd-medium.msh):
# rho 1000 kg/m^3, nu 1e-3 m^2/s, parabolic inflow of mean 2 m/s with the benchmark's smooth
# start over 2 s. The flap patch moves with the structure (mesh motion,
# `coupled`); the adapter (adapter.yml) reads its displacement and writes the forces.
mesh:
  file: ../runs/turek-hron-cfd-medium.msh
  patch-types: {top: wall, bottom: wall, cylinder: wall, flap: wall, front: empty, back: empty}
fluid: {density: 1000, viscosity: 1e-3}
time: {end: 10, step: 0.001}
schemes:
  time: backward
  convection: linear-upwind
  gradient: gauss-linear
  gradient-limiter: 1
pimple:
  outer-correctors: 1
  correctors: 2
  non-orthogonal-correctors: 1
solvers:
  p: {method: pcg, preconditioner: amg, tolerance: 1e-7, relative-tolerance: 0.01}
  p-final: {method: pcg, preconditioner: amg, tolerance: 1e-7}
  U: {method: bicgstab, preconditioner: jacobi, tolerance: 1e-8, relative-tolerance: 0.1}
boundary:
  inlet:
    velocity: {type: parabolic-inflow, mean: 2, direction: [1, 0, 0], across: [0, 1, 0], from: 0, to: 0.41, ramp: 2}
  outlet: {velocity: zero-gradient, pressure: {type: fixed-value, value: 0}}
  top: {velocity: no-slip}
  bottom: {velocity: no-slip}
  cylinder: {velocity: no-slip}
  flap: {velocity: no-slip}
  front: empty
  back: empty
mesh-motion:
  diffusivity: quadratic-inverse-distance
  distance-patches: [flap]
  # One constant motion matrix on the initial mesh, factorised once (docs/fluid-case-reference.md):
  # the motion costs two triangular sweeps per step instead of an AMG solve on the moved mesh.
  matrix: initial-mesh
  solver: {method: pcg, preconditioner: cholesky, tolerance: 1e-8}
  boundary: {flap: coupled, cylinder: fixed, inlet: fixed, outlet: fixed, top: fixed, bottom: fixed}
output:
  directory: results-medium
  vtu-interval: 0.1
  forces: {obstacle: [cylinder, flap], flap: [flap]}

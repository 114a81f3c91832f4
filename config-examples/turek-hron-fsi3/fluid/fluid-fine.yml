# Turek-Hron FSI3, the fluid on the fine CFD mesh (65503 cells, as validated by CFD3 in
# ../../turek-hron-cfd; python3 ../../turek-hron-cfd/make-mesh.py --level fine --output
# ../runs/turek-hron-cfd-fine.msh, which run-fine does when it is missing):
# rho 1000 kg/m^3, nu 1e-3 m^2/s, parabolic inflow of mean 2 m/s with the benchmark's smooth
# start over 2 s. The flap patch moves with the structure (mesh motion,
# `coupled`); the adapter (adapter.yml) reads its displacement and writes the forces.
mesh:
  file: ../runs/turek-hron-cfd-fine.msh
  patch-types: {top: wall, bottom: wall, cylinder: wall, flap: wall, front: empty, back: empty}
fluid: {density: 1000, viscosity: 1e-3}
# dt 0.0005 with one outer corrector and the extrapolated convecting flux, as CFD3 on this
# mesh (at dt 0.001, Courant number 4.3, CFD3 went unstable).
time: {end: 10, step: 0.0005}
schemes:
  time: backward
  convection: linear-upwind
  gradient: gauss-linear
  gradient-limiter: 1
pimple:
  outer-correctors: 1
  convecting-flux: extrapolated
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
# Restartable: run-fine --restart continues from results-fine/fluid-fine.restart (every 0.05 s,
# 100 windows, as the structure's *RESTART, WRITE, FREQUENCY=100).
output:
  directory: results-fine
  vtu-interval: 0.5
  restart-interval: 0.05
  forces: {obstacle: [cylinder, flap], flap: [flap]}

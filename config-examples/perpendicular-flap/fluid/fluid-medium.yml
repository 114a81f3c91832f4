# Perpendicular flap, fluid participant on the medium mesh (15104 cells, every size
# halved; python3 ../make-mesh.py --level medium -> flap-channel-medium.msh, not committed).
# As fluid.yml, with eight pressure correctors: the diffusion number beside the flap is
# 64 here, and four went unstable within 0.3 s (README.md).
mesh:
  file: flap-channel-medium.msh
  patch-types: {top: wall, bottom: wall, flap: wall, front: empty, back: empty}
fluid: {density: 1, viscosity: 1}
time: {end: 5, step: 0.01}
schemes:
  time: backward
  convection: linear-upwind
  gradient: gauss-linear
pimple:
  outer-correctors: 1
  correctors: 8
  non-orthogonal-correctors: 1
solvers:
  p: {method: pcg, preconditioner: amg, tolerance: 1e-7, relative-tolerance: 0.01}
  p-final: {method: pcg, preconditioner: amg, tolerance: 1e-7}
  U: {method: bicgstab, preconditioner: dilu, tolerance: 1e-8, relative-tolerance: 0.1}
# Inflow 10 m/s from t = 0 (no ramp, as the tutorial); no-slip walls top and bottom (as
# the tutorial); the flap is a no-slip wall that moves with its mesh.
boundary:
  inlet: {velocity: {type: fixed-value, value: [10, 0, 0]}}
  outlet: {velocity: zero-gradient, pressure: {type: fixed-value, value: 0}}
  top: {velocity: no-slip}
  bottom: {velocity: no-slip}
  flap: {velocity: no-slip}
  front: empty
  back: empty
# displacementLaplacian with 1/r diffusivity from the flap: the cells around it move
# almost rigidly with it. Top and bottom stay fixed: a no-slip wall takes the velocity of
# its mesh, so sliding points there would make it a moving wall.
mesh-motion:
  diffusivity: inverse-distance
  distance-patches: [flap]
  boundary:
    flap: coupled
    inlet: fixed
    outlet: fixed
    top: fixed
    bottom: fixed
  solver: {method: pcg, preconditioner: amg, tolerance: 1e-8}
output:
  directory: results-medium
  vtu-interval: 0.1
  forces: {flap: [flap]}

# Perpendicular flap (preCICE FSI tutorial), fluid participant: channel [-3, 3] x [0, 4] m
# with the flap [-0.05, 0.05] x [0, 1] clamped on its floor; 2D, one cell thick (depth
# 1 m, so the forces per metre are the forces on the solid's 1 m deep flap). Re = 10 on
# the flap's length (U 10 m/s, nu 1 m^2/s). Mesh: flap-channel.msh from ../make-mesh.py
# (3776 cells, graded towards the flap). The coupling adapter sets the displacement of
# patch `flap` (mesh-motion `coupled`); run alone, the flap stays rigid.
mesh:
  file: flap-channel.msh
  patch-types: {top: wall, bottom: wall, flap: wall, front: empty, back: empty}
fluid: {density: 1, viscosity: 1}
time: {end: 5, step: 0.01}
# The schemes of the preCICE tutorial's pimpleFoam (fluid-openfoam/system/fvSchemes: Euler,
# bounded Gauss upwind), which made the published tip curves of reference/: first order,
# their numerical viscosity (about U h / 2) adds to nu = 1 and raises the force on the flap.
# With backward and linear-upwind (second order) the first maximum is 0.186 m, 6 % lower
# (README.md, "Schemes").
schemes:
  time: euler
  convection: upwind
  gradient: gauss-linear
# PISO as the preCICE tutorial's pimpleFoam: one outer corrector, four pressure
# correctors. The diffusion number nu dt / h^2 is 16 beside the flap (h = 0.025 m): two
# pressure correctors, and outer correctors without strong under-relaxation, went
# unstable there within 0.2 s (README.md). The non-orthogonal corrector matters once the
# mesh has moved (the undeformed cells are rectangles).
pimple:
  outer-correctors: 1
  correctors: 4
  non-orthogonal-correctors: 1
solvers:
  p: {method: pcg, preconditioner: amg, tolerance: 1e-7, relative-tolerance: 0.01}
  p-final: {method: pcg, preconditioner: amg, tolerance: 1e-7}
  U: {method: bicgstab, preconditioner: dilu, tolerance: 1e-8, relative-tolerance: 0.1}
# As the preCICE tutorial whose published results reference/ holds: the whole channel starts
# at 10 m/s (internalField uniform (10 0 0); preCICE tutorials issue #612) with 10 m/s at the
# inlet from t = 0; no-slip walls top and bottom; the flap is a no-slip wall that moves
# with its mesh.
initial: {velocity: [10, 0, 0]}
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
  directory: results
  vtu-interval: 0.1
  forces: {flap: [flap]}

# SPDX-License-Identifier: LGPL-3.0-or-later
# couplet-solid as a program: the shipped cantilever case against Timoshenko beam theory
# (config-examples/solid-cantilever/README.md) and CalculiX 2.20 (data/, see
# data/make-reference.py), stresses and strains of *EL FILE against ccx and beam theory,
# and decks it must refuse cleanly.
set(solid $<TARGET_FILE:couplet-solid>)
set(run ${CMAKE_CURRENT_SOURCE_DIR}/run-solid.sh)
set(case ${PROJECT_SOURCE_DIR}/config-examples/solid-cantilever/cantilever.inp)
# Timoshenko tip deflection P L^3/(3 E I) + P L/(kappa G A), kappa = 10(1+nu)/(12+11nu).
add_test(NAME integration.solid-cantilever
         COMMAND ${run} cantilever ${solid} ${case} ${CMAKE_CURRENT_BINARY_DIR}/work/cantilever
                 -1.919333e-3 0.01)
add_test(NAME integration.solid-cantilever-stress
         COMMAND ${run} cantilever-stress ${solid} ${case}
                 ${CMAKE_CURRENT_BINARY_DIR}/work/cantilever-stress)
add_test(NAME integration.solid-element-output
         COMMAND ${run} elfile ${solid} ${CMAKE_CURRENT_SOURCE_DIR}/elfile.inp
                 ${CMAKE_CURRENT_BINARY_DIR}/work/elfile)
# Output it cannot write is refused, not skipped.
add_test(NAME integration.solid-nlgeom-c3d8i-stress-unsupported
         COMMAND ${run} unsupported ${solid} ${CMAKE_CURRENT_SOURCE_DIR}/nlgeom-c3d8i-elfile.inp
                 ${CMAKE_CURRENT_BINARY_DIR}/work/nlgeom-c3d8i-elfile
                 "\\*EL FILE asks for S in step 1 \\(nlgeom-c3d8i-elfile\\.inp:[0-9]+\\), which is NLGEOM, and element 1 is a C3D8I")
add_test(NAME integration.solid-element-output-unsupported
         COMMAND ${run} unsupported ${solid} ${CMAKE_CURRENT_SOURCE_DIR}/elfile-unsupported.inp
                 ${CMAKE_CURRENT_BINARY_DIR}/work/elfile-unsupported
                 "\\*EL FILE: output variable PEEQ is not supported; use S or E")
add_test(NAME integration.solid-static-velocity-unsupported
         COMMAND ${run} unsupported ${solid} ${CMAKE_CURRENT_SOURCE_DIR}/velocity-static.inp
                 ${CMAKE_CURRENT_BINARY_DIR}/work/velocity-static
                 "\\*NODE PRINT asks for V \\(velocities\\), but step 1 \\(velocity-static\\.inp:[0-9]+\\) is a \\*STATIC step")
# Turek-Hron CSM (config-examples/turek-hron-csm, reference ../shared/reference/turek-hron.md):
# CSM1/CSM2 on the 40 x 4 C3D20R flap within 0.5 % of the benchmark, the first 1.5 s of
# CSM3 (20 x 2) against CalculiX's trace on the same deck, the flap's modes against ccx.
set(csm ${PROJECT_SOURCE_DIR}/config-examples/turek-hron-csm)
set(checkcsm ${CMAKE_CURRENT_SOURCE_DIR}/check-csm.py)
foreach(name csm1 csm2 csm3-short flap-modes)
  add_test(NAME integration.solid-${name}
           COMMAND ${run} case ${solid} ${csm}/${name}.inp ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
endforeach()
set_tests_properties(integration.solid-csm1 PROPERTIES ENVIRONMENT
                     "CHECK=${checkcsm} static csm1.TIP.csv -7.187e-3 -66.10e-3 0.005")
set_tests_properties(integration.solid-csm2 PROPERTIES ENVIRONMENT
                     "CHECK=${checkcsm} static csm2.TIP.csv -0.4690e-3 -16.97e-3 0.005")
set_tests_properties(integration.solid-csm3-short PROPERTIES ENVIRONMENT
                     "CHECK=${checkcsm} trace csm3-short.TIP.csv ${CMAKE_CURRENT_SOURCE_DIR}/data/csm3-ccx-trace.csv 0.001")
set_tests_properties(integration.solid-flap-modes PROPERTIES ENVIRONMENT
                     "CHECK=${checkcsm} frequencies flap-modes.frequencies.csv ${CMAKE_CURRENT_SOURCE_DIR}/data/flap-modes-ccx.csv 0.005")
set_tests_properties(integration.solid-csm1 integration.solid-csm2 integration.solid-csm3-short
                     integration.solid-flap-modes PROPERTIES LABELS integration TIMEOUT 300)
set_tests_properties(integration.solid-cantilever integration.solid-cantilever-stress
                     integration.solid-element-output integration.solid-nlgeom-c3d8i-stress-unsupported
                     integration.solid-element-output-unsupported
                     integration.solid-static-velocity-unsupported
                     PROPERTIES LABELS integration TIMEOUT 60)
# --restart: a run split in two (the first half from a deck with a shorter *DYNAMIC step)
# writes the same files as the run through (run-solid-restart.sh).
add_test(NAME integration.solid-restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-solid-restart.sh ${solid}
                 ${CMAKE_CURRENT_SOURCE_DIR}/restart.inp ${CMAKE_CURRENT_BINARY_DIR}/work/restart)
set_tests_properties(integration.solid-restart PROPERTIES LABELS integration TIMEOUT 60)

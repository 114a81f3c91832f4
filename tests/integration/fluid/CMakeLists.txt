# SPDX-License-Identifier: LGPL-3.0-or-later
# couplet-fluid as a program (run-fluid.sh copies the case folder to work/ and runs it there):
# - the lid-driven cavity example against Ghia et al. (1982), Re 100;
# - Turek-Hron CFD2 on the committed coarse mesh (4858 cells) against the benchmark
#   (2 % on this mesh; the medium mesh meets 1 %, config-examples/turek-hron-cfd/README.md);
# - the first second of CFD3 on the coarse mesh against pimpleFoam on the same mesh;
# - uniform flow through a channel whose mesh the Laplacian motion deforms every step: the
#   force stays zero to round-off (space conservation law);
# - a run stopped and continued with --restart gives the bytes of a run without a stop;
# - a misspelt key is refused with file:line and did-you-mean.
set(fluid $<TARGET_FILE:couplet-fluid>)
set(run ${CMAKE_CURRENT_SOURCE_DIR}/run-fluid.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME integration.fluid-cavity
         COMMAND ${run} ${fluid} ${PROJECT_SOURCE_DIR}/config-examples/lid-driven-cavity cavity.yml ${work}/cavity
                 python3 ${CMAKE_CURRENT_SOURCE_DIR}/check-cavity.py results/cavity.pvd
                 ${PROJECT_SOURCE_DIR}/tests/unit/fluid/data/ghia 0.01)
add_test(NAME integration.fluid-cfd2-coarse
         COMMAND ${run} ${fluid} ${PROJECT_SOURCE_DIR}/config-examples/turek-hron-cfd couplet/cfd2-coarse.yml
                 ${work}/cfd2-coarse python3 ${CMAKE_CURRENT_SOURCE_DIR}/check-forces.py steady
                 results-cfd2-coarse/forces-obstacle.csv 136.7 10.53 0.02)
# The first second of CFD3 on the coarse mesh against pimpleFoam's force history of the same
# case (data/README.md): within 0.1 % of the largest force (measured: 2.7e-5).
add_test(NAME integration.fluid-cfd3-coarse-vs-pimplefoam
         COMMAND ${run} ${fluid} ${PROJECT_SOURCE_DIR}/config-examples/turek-hron-cfd
                 couplet-bench/cfd3-coarse-short.yml ${work}/cfd3-coarse-short
                 python3 ${CMAKE_CURRENT_SOURCE_DIR}/check-forces.py trace
                 results-cfd3-coarse-short/forces-obstacle.csv
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/cfd3-coarse-pimplefoam.csv 0.001)
add_test(NAME integration.fluid-moving-channel
         COMMAND ${run} ${fluid} ${CMAKE_CURRENT_SOURCE_DIR}/moving-channel channel.yml ${work}/moving-channel
                 python3 ${CMAKE_CURRENT_SOURCE_DIR}/check-zero-force.py results/forces-bottom.csv 1e-9)
set_tests_properties(integration.fluid-moving-channel PROPERTIES ENVIRONMENT
                     "COUPLET_BOX_MESH=${PROJECT_SOURCE_DIR}/config-examples/lid-driven-cavity/make-mesh.py")
# Restart through the program: a run stopped at 0.2 s and continued with --restart gives
# the same bytes as the run without a stop (moving mesh, two force groups, VTU frame).
add_test(NAME integration.fluid-restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-restart.sh ${fluid} ${CMAKE_CURRENT_SOURCE_DIR}/moving-channel
                 ${work}/restart)
set_tests_properties(integration.fluid-restart PROPERTIES ENVIRONMENT
                     "COUPLET_BOX_MESH=${PROJECT_SOURCE_DIR}/config-examples/lid-driven-cavity/make-mesh.py")
add_test(NAME integration.fluid-bad-key
         COMMAND ${run} --expect-error "bad-key.yml:6: unknown key 'outer-corectors' in 'pimple'; did you mean 'outer-correctors'"
                 ${fluid} ${CMAKE_CURRENT_SOURCE_DIR} bad-key.yml ${work}/bad-key)
# The timeout leaves room for the sanitizer build (about 10x slower than Release, more on a
# loaded machine: fluid-cfd2-coarse, 14 s in Release, took over 300 s there).
set_tests_properties(integration.fluid-cavity integration.fluid-cfd2-coarse integration.fluid-moving-channel
                     integration.fluid-cfd3-coarse-vs-pimplefoam integration.fluid-restart
                     integration.fluid-bad-key PROPERTIES LABELS integration TIMEOUT 900)

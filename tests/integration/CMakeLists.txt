# SPDX-License-Identifier: LGPL-3.0-or-later
# Integration tests: two real solver-dummy processes over loopback sockets per scheme
# and acceleration; each configuration is generated from DummyCoupling.xml.in and the
# dummies check what they read against the analytic solution (--check).
set(dummy $<TARGET_FILE:couplet-solverdummy>)
set(measures "<max-iterations value=\"100\" />
    <relative-convergence-measure data=\"Data-One\" mesh=\"SolverOne-Mesh\" limit=\"1e-10\" />
    <relative-convergence-measure data=\"Data-Two\" mesh=\"SolverOne-Mesh\" limit=\"1e-10\" />")
set(strictMeasures "<max-iterations value=\"3\" />
    <relative-convergence-measure data=\"Data-Two\" mesh=\"SolverOne-Mesh\" limit=\"1e-14\" strict=\"true\" />")

# couplet_dummy_config(NAME SCHEME ACCEL [WINDOW_METHOD] [STRICT] [TIMEOUT s] [WINDOWS n] [EXTRAPOLATION order])
function(couplet_dummy_config name scheme accel)
  cmake_parse_arguments(ARG "FIRST_PARTICIPANT;STRICT;INIT_ONE;INIT_TWO;OUTPUT" "TIMEOUT;WINDOWS;EXTRAPOLATION" "" ${ARGN})
  set(OUTPUT "")
  if(ARG_OUTPUT)
    set(OUTPUT "<watch-point name=\"Tip\" mesh=\"SolverTwo-Mesh\" coordinate=\"9.0;0.0;0.0\" />
    <export:vtu directory=\"exports\" />")
  endif()
  set(INIT_ONE false)
  set(INIT_TWO false)
  if(ARG_INIT_ONE)
    set(INIT_ONE true)
  endif()
  if(ARG_INIT_TWO)
    set(INIT_TWO true)
  endif()
  set(SCHEME ${scheme})
  set(ACCELERATION_NAME ${accel})
  set(TIMEOUT 30)
  if(ARG_TIMEOUT)
    set(TIMEOUT ${ARG_TIMEOUT})
  endif()
  set(WINDOWS 10)
  if(ARG_WINDOWS)
    set(WINDOWS ${ARG_WINDOWS})
  endif()
  set(TIME_WINDOW "<time-window-size value=\"0.1\" />")
  if(ARG_FIRST_PARTICIPANT)
    set(TIME_WINDOW "<time-window-size method=\"first-participant\" />")
  endif()
  set(IMPLICIT "")
  if(scheme MATCHES implicit)
    set(IMPLICIT "${measures}")
    if(ARG_STRICT)
      set(IMPLICIT "${strictMeasures}")
    endif()
    if(ARG_EXTRAPOLATION)
      set(IMPLICIT "${IMPLICIT}\n    <extrapolation-order value=\"${ARG_EXTRAPOLATION}\" />")
    endif()
  endif()
  set(accData "<data name=\"Data-Two\" mesh=\"SolverOne-Mesh\" />")
  if(scheme MATCHES parallel)
    set(accData "<data name=\"Data-One\" mesh=\"SolverOne-Mesh\" />\n      ${accData}")
  endif()
  set(qn "${accData}\n      <initial-relaxation value=\"0.5\" />\n      <max-used-iterations value=\"30\" />
      <time-windows-reused value=\"3\" />\n      <filter type=\"QR2\" limit=\"1e-3\" />")
  if(accel STREQUAL none)
    set(ACCELERATION "")
  elseif(accel STREQUAL constant)
    set(ACCELERATION "<acceleration:constant>\n      <relaxation value=\"0.8\" />\n    </acceleration:constant>")
  elseif(accel STREQUAL aitken)
    set(ACCELERATION "<acceleration:aitken>\n      ${accData}\n      <initial-relaxation value=\"0.5\" />\n    </acceleration:aitken>")
  elseif(accel STREQUAL IQN-ILS)
    set(ACCELERATION "<acceleration:IQN-ILS>\n      ${qn}\n    </acceleration:IQN-ILS>")
  elseif(accel STREQUAL IQN-IMVJ)
    set(ACCELERATION "<acceleration:IQN-IMVJ>\n      ${qn}\n    </acceleration:IQN-IMVJ>")
  elseif(accel STREQUAL IQN-IMVJ-RS-SVD)
    set(ACCELERATION "<acceleration:IQN-IMVJ>\n      ${qn}\n      <imvj-restart-mode type=\"RS-SVD\" chunk-size=\"3\" truncation-threshold=\"1e-4\" />\n    </acceleration:IQN-IMVJ>")
  endif()
  configure_file(DummyCoupling.xml.in ${CMAKE_CURRENT_BINARY_DIR}/configs/${name}.xml @ONLY)
endfunction()

# couplet_dummy_test(NAME CONFIG EXPECT ARGS...): EXPECT is pass or fail:REGEX.
function(couplet_dummy_test name config expect)
  add_test(NAME integration.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-pair.sh ${dummy} ${CMAKE_CURRENT_BINARY_DIR}/configs/${config}.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${expect} -- ${ARGN})
  set_tests_properties(integration.${name} PROPERTIES LABELS integration TIMEOUT 90)
endfunction()

foreach(scheme serial-explicit parallel-explicit)
  couplet_dummy_config(${scheme} ${scheme} none)
  couplet_dummy_test(${scheme} ${scheme} pass --check ${scheme} --vertices 20)
  couplet_dummy_test(${scheme}-permuted ${scheme} pass --check ${scheme} --vertices 20 two:--reverse)
  couplet_dummy_test(${scheme}-substeps ${scheme} pass --check ${scheme} --substeps 4)
endforeach()
couplet_dummy_config(serial-explicit-first-participant serial-explicit none FIRST_PARTICIPANT)
couplet_dummy_test(serial-explicit-first-participant serial-explicit-first-participant pass --check serial-explicit
                   one:--dt one:0.1)

foreach(scheme serial-implicit parallel-implicit)
  foreach(accel none constant aitken IQN-ILS IQN-IMVJ IQN-IMVJ-RS-SVD)
    couplet_dummy_config(${scheme}-${accel} ${scheme} ${accel})
    couplet_dummy_test(${scheme}-${accel} ${scheme}-${accel} pass --check implicit --vertices 20)
  endforeach()
  # Vertices of SolverTwo numbered the other way round: the mappings really permute.
  couplet_dummy_test(${scheme}-IQN-ILS-permuted ${scheme}-IQN-ILS pass --check implicit --vertices 20 two:--reverse)
  # Plain and relaxed fixed-point iteration diverge on the stiff problem; quasi-Newton must not.
  foreach(accel aitken IQN-ILS IQN-IMVJ)
    couplet_dummy_test(${scheme}-${accel}-stiff ${scheme}-${accel} pass --check implicit --stiff)
  endforeach()
  couplet_dummy_test(${scheme}-IQN-ILS-substeps ${scheme}-IQN-ILS pass --check implicit --substeps 3)
endforeach()

# The first guess of each window extrapolated from the last windows (<extrapolation-order>,
# a Couplet extension): the known solution still, with and without sub-steps.
foreach(scheme serial-implicit parallel-implicit)
  foreach(accel none IQN-ILS)
    foreach(order 1 2)
      couplet_dummy_config(${scheme}-${accel}-extrapolation${order} ${scheme} ${accel} EXTRAPOLATION ${order} WINDOWS 20)
      couplet_dummy_test(${scheme}-${accel}-extrapolation${order} ${scheme}-${accel}-extrapolation${order} pass
                         --check implicit --vertices 20)
    endforeach()
  endforeach()
  # Plain fixed-point iteration: a first guess closer to the solution needs fewer iterations.
  # (Quasi-Newton solves the dummies' linear problem nearly exactly in every window either
  # way, so this toy says nothing about its iteration counts; FSI3 measures those.)
  add_test(NAME integration.${scheme}-extrapolation-saves-iterations
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh extrapolation ${dummy}
                   ${CMAKE_CURRENT_BINARY_DIR}/configs/${scheme}-none-extrapolation1.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${scheme}-extrapolation-saves-iterations)
  set_tests_properties(integration.${scheme}-extrapolation-saves-iterations PROPERTIES LABELS integration TIMEOUT 120)
  couplet_dummy_test(${scheme}-IQN-ILS-extrapolation-substeps ${scheme}-IQN-ILS-extrapolation2 pass
                     --check implicit --substeps 3)
endforeach()

# Initial data (exchange initialize="true"): the reader sees the writer's t = 0 values.
couplet_dummy_config(serial-implicit-initial-data serial-implicit IQN-ILS INIT_TWO)
couplet_dummy_test(serial-implicit-initial-data serial-implicit-initial-data pass --check implicit
                   one:--expect-initial-data)
couplet_dummy_config(parallel-implicit-initial-data parallel-implicit IQN-ILS INIT_ONE INIT_TWO)
couplet_dummy_test(parallel-implicit-initial-data parallel-implicit-initial-data pass --check implicit
                   --expect-initial-data)
couplet_dummy_config(parallel-explicit-initial-data parallel-explicit none INIT_ONE INIT_TWO)
couplet_dummy_test(parallel-explicit-initial-data parallel-explicit-initial-data pass --expect-initial-data)

# Watch point and VTU export files: present, well-formed, one entry per window.
couplet_dummy_config(outputs serial-implicit IQN-ILS OUTPUT)
add_test(NAME integration.outputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh outputs ${dummy}
                 ${CMAKE_CURRENT_BINARY_DIR}/configs/outputs.xml ${CMAKE_CURRENT_BINARY_DIR}/work/outputs)
set_tests_properties(integration.outputs PROPERTIES LABELS integration TIMEOUT 60)
# A restarted run (Participant::setStartTime): the known solution, continued logs, clear errors.
add_test(NAME integration.restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh restart ${dummy}
                 ${CMAKE_CURRENT_BINARY_DIR}/configs/outputs.xml ${CMAKE_CURRENT_BINARY_DIR}/work/restart)
set_tests_properties(integration.restart PROPERTIES LABELS integration TIMEOUT 120)

# Failure tests: each must end with a clear error on both sides, never a hang.
couplet_dummy_config(failure-strict serial-implicit none STRICT)
couplet_dummy_test(failure-strict failure-strict "fail:did not converge in 3 iterations.*strict|participant 'SolverTwo' failed")
couplet_dummy_config(failure-nan parallel-implicit IQN-ILS)
couplet_dummy_test(failure-nan failure-nan "fail:non-finite" two:--fail-at-window two:3)

couplet_dummy_config(failure-killed serial-implicit IQN-ILS WINDOWS 100000)
add_test(NAME integration.failure-killed-peer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh killed ${dummy}
                 ${CMAKE_CURRENT_BINARY_DIR}/configs/failure-killed.xml ${CMAKE_CURRENT_BINARY_DIR}/work/failure-killed)
couplet_dummy_config(failure-lonely serial-implicit IQN-ILS TIMEOUT 2)
add_test(NAME integration.failure-peer-never-comes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh lonely ${dummy}
                 ${CMAKE_CURRENT_BINARY_DIR}/configs/failure-lonely.xml ${CMAKE_CURRENT_BINARY_DIR}/work/failure-lonely)
add_test(NAME integration.failure-wrong-config-hash
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh hash ${dummy}
                 ${CMAKE_CURRENT_BINARY_DIR}/configs/failure-lonely.xml ${CMAKE_CURRENT_BINARY_DIR}/work/failure-hash)
add_test(NAME integration.failure-stale-rendezvous
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh stale ${dummy}
                 ${CMAKE_CURRENT_BINARY_DIR}/configs/failure-lonely.xml ${CMAKE_CURRENT_BINARY_DIR}/work/failure-stale)
add_test(NAME integration.failure-max-iterations-reported
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh nonconverged ${dummy}
                 ${CMAKE_CURRENT_BINARY_DIR}/configs/failure-strict.xml ${CMAKE_CURRENT_BINARY_DIR}/work/failure-nonconverged)
set_tests_properties(integration.failure-max-iterations-reported integration.failure-killed-peer
                     integration.failure-peer-never-comes
                     integration.failure-wrong-config-hash integration.failure-stale-rendezvous
                     PROPERTIES LABELS integration TIMEOUT 60)
# The solver dummies' case folder through the case runner (tools/couplet_case.py), and its
# --quick version (3 windows, the config copy with max-time replaced). Both
# write into config-examples/solverdummy/ (git-ignored), hence the lock.
foreach(mode full quick)
  set(flag "")
  if(mode STREQUAL quick)
    set(flag --quick)
  endif()
  add_test(NAME integration.solverdummy-case-${mode}
           COMMAND python3 ${PROJECT_SOURCE_DIR}/config-examples/solverdummy/run --build ${CMAKE_BINARY_DIR} ${flag}
                   --timeout 60)
  set_tests_properties(integration.solverdummy-case-${mode} PROPERTIES LABELS integration TIMEOUT 90
                       RESOURCE_LOCK solverdummy-case ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endforeach()
# The cases through their ./run scripts, --quick: couplet-fluid and couplet-solid as two
# processes (turek-hron-csm3, turek-hron-cfd3: one solver alone), the last values compared with the case's
# stored trace (reference/). Each writes
# into its case folder (git-ignored outputs), hence a lock per folder.
foreach(case perpendicular-flap turek-hron-fsi3 turek-hron-csm3 turek-hron-cfd3)
  add_test(NAME integration.${case}-quick
           COMMAND python3 ${PROJECT_SOURCE_DIR}/config-examples/${case}/run --quick --build ${CMAKE_BINARY_DIR}
                   --timeout 280)
  set_tests_properties(integration.${case}-quick PROPERTIES LABELS integration TIMEOUT 300
                       RESOURCE_LOCK ${case}-case ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endforeach()
add_subdirectory(mapping)
add_subdirectory(solid)
add_subdirectory(fluid)
# `couplet check` on every coupling configuration shipped in config-examples/ (the issue's
# "couplet check must pass on every shipped config"); a new case is covered by the glob.
file(GLOB_RECURSE shipped_configs ${PROJECT_SOURCE_DIR}/config-examples/*couplet-config*.xml)
list(FILTER shipped_configs EXCLUDE REGEX "\\.(quick|part|accel-[^.]*)\\.xml$")
foreach(config ${shipped_configs})
  file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR}/config-examples ${config})
  string(REGEX REPLACE "[/.]" "-" name "${name}")
  add_test(NAME integration.couplet-check-${name} COMMAND $<TARGET_FILE:couplet-tool> check ${config})
  set_tests_properties(integration.couplet-check-${name} PROPERTIES LABELS integration TIMEOUT 30)
endforeach()
add_subdirectory(adapter)

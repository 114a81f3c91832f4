# SPDX-License-Identifier: LGPL-3.0-or-later
# couplet-fluid and couplet-solid refuse a bad adapter file or coupled command line before
# anything runs: exit code 1, and the message names the file:line of the mistake and the fix
# (expect-error.sh). The inputs are the perpendicular flap's; the adapter files are its own
# with one key misspelt.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect-error.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(flap ${PROJECT_SOURCE_DIR}/config-examples/perpendicular-flap)
add_test(NAME integration.adapter-fluid-bad-key
         COMMAND ${expect} ${work}/fluid-bad-key
                 "^couplet-fluid: error: .*/bad-key-fluid\\.yml:12: unknown key 'raed-data' in an interface; did you mean 'read-data'\\?"
                 $<TARGET_FILE:couplet-fluid> ${flap}/fluid/fluid.yml
                 --adapter ${CMAKE_CURRENT_SOURCE_DIR}/bad-key-fluid.yml)
add_test(NAME integration.adapter-solid-bad-key
         COMMAND ${expect} ${work}/solid-bad-key
                 "^couplet-solid: error: .*/bad-key-solid\\.yml:9: unknown key 'write-dta' in an interface; did you mean 'write-data'\\?"
                 $<TARGET_FILE:couplet-solid> ${flap}/solid/flap.inp
                 --adapter ${CMAKE_CURRENT_SOURCE_DIR}/bad-key-solid.yml)
add_test(NAME integration.adapter-fluid-config-without-adapter
         COMMAND ${expect} ${work}/fluid-config-without-adapter "^couplet-fluid: error: --config .* needs --adapter"
                 $<TARGET_FILE:couplet-fluid> ${flap}/fluid/fluid.yml --config ${flap}/couplet-config.xml)
add_test(NAME integration.adapter-solid-adapter-without-file
         COMMAND ${expect} ${work}/solid-adapter-without-file "^couplet-solid: error: --adapter needs a file"
                 $<TARGET_FILE:couplet-solid> ${flap}/solid/flap.inp --adapter)
# The fluid starts later than t = 0 from a restart file only (the structure can: --start-time).
add_test(NAME integration.adapter-fluid-start-time
         COMMAND ${expect} ${work}/fluid-start-time
                 "^couplet-fluid: error: --start-time: couplet-fluid starts later than t = 0 from a restart file only; .*--end-time T.*--restart"
                 $<TARGET_FILE:couplet-fluid> ${flap}/fluid/fluid.yml --adapter ${flap}/fluid/adapter.yml --start-time 1)
set_tests_properties(integration.adapter-fluid-bad-key integration.adapter-solid-bad-key integration.adapter-fluid-start-time
                     integration.adapter-fluid-config-without-adapter integration.adapter-solid-adapter-without-file
                     PROPERTIES LABELS integration TIMEOUT 30)
# A coupled run in two parts (run --max-time, then run --restart) equals the run through:
# both solvers' restart files and the library's start time (Participant::setStartTime).
add_test(NAME integration.adapter-coupled-restart
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check-coupled-restart.py ${CMAKE_BINARY_DIR})
set_tests_properties(integration.adapter-coupled-restart PROPERTIES LABELS integration TIMEOUT 900
                     RESOURCE_LOCK perpendicular-flap-case ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

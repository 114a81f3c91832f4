# SPDX-License-Identifier: LGPL-3.0-or-later
include(GoogleTest)

# couplet_add_unit_test(NAME <name> SOURCES <files...> [LIBRARY <target>] [TIMEOUT s])
# One executable per module; every test case becomes its own CTest entry labelled
# "unit" with a timeout (STYLE.md 15). LIBRARY is what the tests link (couplet_core).
function(couplet_add_unit_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT;LIBRARY" "SOURCES" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  if(NOT ARG_LIBRARY)
    set(ARG_LIBRARY couplet_core)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBRARY} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${ARG_NAME} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${ARG_NAME}."
                       PROPERTIES LABELS unit TIMEOUT ${ARG_TIMEOUT})
endfunction()

# couplet_add_solid_test(NAME <name> SOURCES <files...>): unit tests of the structure
# solver, linked against couplet_solid only (the solver knows nothing of coupling).
function(couplet_add_solid_test)
  couplet_add_unit_test(${ARGN} LIBRARY couplet_solid)
endfunction()

# couplet_add_fluid_test(NAME <name> SOURCES <files...>): unit tests of the fluid solver,
# linked against couplet_fluid only; COUPLET_FLUID_TEST_DATA is tests/unit/fluid/data.
function(couplet_add_fluid_test)
  couplet_add_unit_test(${ARGN} LIBRARY couplet_fluid)
  cmake_parse_arguments(ARG "" "NAME" "" ${ARGN})
  target_compile_definitions(${ARG_NAME} PRIVATE
                             COUPLET_FLUID_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/unit/fluid/data")
endfunction()

file(GLOB unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${unit_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
foreach(sub integration consumer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

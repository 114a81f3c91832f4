# SPDX-License-Identifier: LGPL-3.0-or-later
# couplet_solid: the finite-element structure solver as a library (no dependency on the
# coupling library). The executable couplet-solid (`couplet-solid JOB.inp`, like `ccx JOB`, or
# coupled with --adapter) is built in adapters/solid: it runs job::standalone without --adapter.
# Each module folder under src/ lists its sources in sources.cmake.
set(COUPLET_SOLID_SOURCES "")
file(GLOB solid_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
foreach(module ${solid_modules})
  if(EXISTS ${module}/sources.cmake)
    include(${module}/sources.cmake)
  endif()
endforeach()
add_library(couplet_solid STATIC ${COUPLET_SOLID_SOURCES})
target_include_directories(couplet_solid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# SuiteSparse 5 (Debian 12) ships no CMake package: find CHOLMOD directly.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
target_include_directories(couplet_solid SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(couplet_solid PUBLIC couplet_solver_common Eigen3::Eigen ${CHOLMOD_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY})
set_target_properties(couplet_solid PROPERTIES POSITION_INDEPENDENT_CODE ON)

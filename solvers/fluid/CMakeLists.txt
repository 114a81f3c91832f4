# SPDX-License-Identifier: LGPL-3.0-or-later
# couplet_fluid: the finite-volume fluid solver as a library (no dependency on the coupling
# library). Each module folder under src/ lists its sources in sources.cmake; the layers,
# bottom to top: util, mesh (polyhedral face-addressed mesh, its geometry and readers),
# linalg (LDU matrices, Krylov solvers, AMG), config (the YAML case file, read with yaml-cpp;
# couplet-fluid-case-doc prints its reference), field, fv (finite-volume operators), motion
# (mesh motion), flow (PIMPLE), output (VTU/PVD results through couplet_solver_common, force
# histories), run (the case and its time loop).
set(COUPLET_FLUID_SOURCES "")
file(GLOB fluid_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
foreach(module ${fluid_modules})
  if(EXISTS ${module}/sources.cmake)
    include(${module}/sources.cmake)
  endif()
endforeach()
add_library(couplet_fluid STATIC ${COUPLET_FLUID_SOURCES})
target_include_directories(couplet_fluid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# yaml-cpp 0.7 (Debian libyaml-cpp-dev) ships the target `yaml-cpp` without namespace.
find_package(yaml-cpp 0.6 REQUIRED)
target_link_libraries(couplet_fluid PUBLIC couplet_solver_common Eigen3::Eigen PRIVATE yaml-cpp nanoflann::nanoflann)
set_target_properties(couplet_fluid PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The executable couplet-fluid (standalone, or coupled with --adapter) is built in
# adapters/fluid: it calls run::standalone without --adapter.
add_executable(couplet-fluid-case-doc src/config/CaseDocMain.cpp)
target_link_libraries(couplet-fluid-case-doc PRIVATE couplet_fluid)

# SPDX-License-Identifier: LGPL-3.0-or-later
# The adapters: the only place where the coupling library and the solvers meet.
#   common/  couplet_adapter_common: the adapter file (YAML), the coupling loop, the
#            interface meshes (2D and 3D); knows the coupling library, no solver
#   fluid/   couplet-fluid (standalone, or --adapter): FluidAdapter on the fluid's hooks
#   solid/   couplet-solid (standalone, or --adapter): SolidAdapter on the structure's hooks
#   dummy/   couplet-solverdummy
find_package(yaml-cpp 0.6 REQUIRED)
add_library(couplet_adapter_common STATIC
  common/src/adapter/AdapterConfig.cpp
  common/src/adapter/CommandLine.cpp
  common/src/adapter/CouplingLoop.cpp
  common/src/adapter/InterfaceMesh.cpp)
target_include_directories(couplet_adapter_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/src)
target_link_libraries(couplet_adapter_common PUBLIC couplet::couplet couplet_solver_common Eigen3::Eigen
                      PRIVATE yaml-cpp)

add_executable(couplet-fluid fluid/main.cpp fluid/FluidAdapter.cpp)
target_link_libraries(couplet-fluid PRIVATE couplet_adapter_common couplet_fluid)
add_executable(couplet-solid solid/main.cpp solid/SolidAdapter.cpp)
target_link_libraries(couplet-solid PRIVATE couplet_adapter_common couplet_solid)
install(TARGETS couplet-fluid couplet-solid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_subdirectory(dummy)

# SPDX-License-Identifier: LGPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(Couplet VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Partitioned multiphysics coupling library and solvers")

option(COUPLET_BUILD_TESTS "Build the unit, integration and consumer tests" ON)
option(COUPLET_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(COUPLET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

if(COUPLET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(LibXml2 REQUIRED)
find_package(nanoflann REQUIRED)

add_subdirectory(coupling-library)
add_subdirectory(solvers)
add_subdirectory(adapters)

if(COUPLET_BUILD_TESTS OR COUPLET_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)
endif()
if(COUPLET_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(COUPLET_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

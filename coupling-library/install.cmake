# SPDX-License-Identifier: LGPL-3.0-or-later
# Installs libcouplet.so, the public headers (an explicit list), CMake package files
# (find_package(Couplet) -> couplet::couplet) and a pkg-config file.
include(CMakePackageConfigHelpers)

set(COUPLET_PUBLIC_HEADERS
  include/couplet/Error.hpp
  include/couplet/Export.hpp
  include/couplet/Participant.hpp
  include/couplet/TimeBreakdown.hpp
  include/couplet/couplet.h
  include/couplet/span.hpp)
install(FILES ${COUPLET_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/couplet)
install(FILES include/precice/precice.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/precice)

install(TARGETS couplet EXPORT CoupletTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(COUPLET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Couplet)
install(EXPORT CoupletTargets NAMESPACE couplet:: DESTINATION ${COUPLET_CMAKE_DIR})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/CoupletConfig.cmake.in
     "@PACKAGE_INIT@\ninclude(\"\${CMAKE_CURRENT_LIST_DIR}/CoupletTargets.cmake\")\ncheck_required_components(Couplet)\n")
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/CoupletConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/CoupletConfig.cmake
                              INSTALL_DESTINATION ${COUPLET_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CoupletConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CoupletConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/CoupletConfigVersion.cmake
        DESTINATION ${COUPLET_CMAKE_DIR})

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/couplet.pc.in
"prefix=\${pcfiledir}/../..
libdir=\${prefix}/@CMAKE_INSTALL_LIBDIR@
includedir=\${prefix}/@CMAKE_INSTALL_INCLUDEDIR@

Name: couplet
Description: Partitioned multiphysics coupling library (preCICE v3 API shape)
Version: @PROJECT_VERSION@
Libs: -L\${libdir} -lcouplet
Cflags: -I\${includedir}
")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/couplet.pc.in ${CMAKE_CURRENT_BINARY_DIR}/couplet.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/couplet.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

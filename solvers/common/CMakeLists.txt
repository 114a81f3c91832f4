# SPDX-License-Identifier: LGPL-3.0-or-later
# couplet_solver_common: what the fluid and the structure solver share for their result
# files (VTK XML unstructured grids with polyhedra, ParaView .pvd series, files written
# whole or not at all). It includes neither solver and knows nothing of coupling; both
# solvers link it and include its headers as "common/...".
add_library(couplet_solver_common STATIC
  src/common/AtomicFile.cpp
  src/common/Base64.cpp
  src/common/BinaryReader.cpp
  src/common/BinaryWriter.cpp
  src/common/IoError.cpp
  src/common/PvdSeries.cpp
  src/common/RestartTime.cpp
  src/common/RunGuarded.cpp
  src/common/Suggest.cpp
  src/common/VtuGrid.cpp
  src/common/VtuWriter.cpp
  src/common/XmlText.cpp)
target_include_directories(couplet_solver_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(couplet_solver_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

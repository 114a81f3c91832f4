list(APPEND COUPLET_SOLID_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/CouplingLoads.cpp
  ${CMAKE_CURRENT_LIST_DIR}/FrequencyAnalysis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/InterfaceSurface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShiftInvertLanczos.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShiftInvertOperator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/StepRunner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/StructuralSystem.cpp
  ${CMAKE_CURRENT_LIST_DIR}/StructureSolver.cpp)

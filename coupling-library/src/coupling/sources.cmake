list(APPEND COUPLET_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/ConvergenceMeasure.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CouplingScheme.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CouplingSchemeState.cpp
  ${CMAKE_CURRENT_LIST_DIR}/IterationLogs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/WindowExtrapolation.cpp)

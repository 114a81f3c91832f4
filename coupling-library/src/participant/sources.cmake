list(APPEND COUPLET_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/AccelerationFactory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CApi.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CouplingStateFile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MappingFactory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MeshExchange.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Participant.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ParticipantOutput.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ParticipantImpl.cpp)

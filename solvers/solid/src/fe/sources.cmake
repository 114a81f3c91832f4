list(APPEND COUPLET_SOLID_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/ActiveConditions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DofMap.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ElementLoads.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ElementMass.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ElementStiffness.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ElementStress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LinearElasticMaterial.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SolidElement.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SparseSystem.cpp)

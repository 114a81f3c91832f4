# SPDX-License-Identifier: LGPL-3.0-or-later
couplet_add_fluid_test(NAME test-fluid-mesh SOURCES PolyMeshTest.cpp PolyMeshErrorTest.cpp FoamPolyMeshReaderTest.cpp)
couplet_add_fluid_test(NAME test-fluid-gmsh SOURCES GmshMeshReaderTest.cpp GmshErrorTest.cpp)
couplet_add_fluid_test(NAME test-fluid-flow SOURCES PimpleSolverTest.cpp CavityTest.cpp TIMEOUT 300)
couplet_add_fluid_test(NAME test-fluid-motion SOURCES LaplacianMotionTest.cpp)
couplet_add_fluid_test(NAME test-fluid-config SOURCES CaseReaderTest.cpp CaseErrorTest.cpp CaseMeshCheckTest.cpp
                       MeshLoaderTest.cpp CaseReferenceTest.cpp)
target_compile_definitions(test-fluid-config PRIVATE
  COUPLET_FLUID_CASE_REFERENCE="${PROJECT_SOURCE_DIR}/docs/fluid-case-reference.md")
# docs/fluid-case-reference.md is printed by couplet-fluid-case-doc; this test fails when the
# committed page differs from what the declarations give (so it cannot rot).
add_test(NAME fluid-case-reference-up-to-date
         COMMAND ${CMAKE_COMMAND} -DDOC=$<TARGET_FILE:couplet-fluid-case-doc>
                 -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/fluid-case-reference.md
                 -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/fluid-case-reference.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCaseReference.cmake)
set_tests_properties(fluid-case-reference-up-to-date PROPERTIES LABELS unit TIMEOUT 30)
couplet_add_fluid_test(NAME test-fluid-linalg SOURCES LduMatrixTest.cpp LinearSolverTest.cpp CholeskyPreconditionerTest.cpp
                       SolverControlTest.cpp LinearSolverErrorTest.cpp AmgTest.cpp NoAllocationTest.cpp
                       MeshLaplacianTest.cpp)
couplet_add_fluid_test(NAME test-fluid-output SOURCES FluidVtuWriterTest.cpp FluidResultSeriesTest.cpp ForcesCsvWriterTest.cpp
                       FlowStateFileTest.cpp)
target_link_libraries(test-fluid-output PRIVATE couplet_vtu_test_reader)
couplet_add_fluid_test(NAME test-fluid-fv SOURCES FvOperatorTest.cpp)

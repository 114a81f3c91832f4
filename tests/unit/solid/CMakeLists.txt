# SPDX-License-Identifier: LGPL-3.0-or-later
couplet_add_solid_test(NAME test-solid-util SOURCES SolidErrorTest.cpp)
couplet_add_solid_test(NAME test-solid-inp SOURCES InpModelTest.cpp)
couplet_add_solid_test(NAME test-solid-element SOURCES ElementShapeTest.cpp ElementQuadratureTest.cpp ElementFaceTest.cpp ElementGeometryTest.cpp)
couplet_add_solid_test(NAME test-solid-static SOURCES LinearStaticTest.cpp)
couplet_add_solid_test(NAME test-solid-nonlinear SOURCES NonlinearTest.cpp)
couplet_add_solid_test(NAME test-solid-stress SOURCES ElementStressTest.cpp)
couplet_add_solid_test(NAME test-solid-output SOURCES OutputTest.cpp)
couplet_add_solid_test(NAME test-solid-frequency SOURCES FrequencyAnalysisTest.cpp)

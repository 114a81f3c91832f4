# SPDX-License-Identifier: LGPL-3.0-or-later
couplet_add_unit_test(NAME test-acceleration SOURCES
  QRFactorizationTest.cpp
  BlockPreconditionerTest.cpp
  ConvergenceTest.cpp
  FilterAndDropTest.cpp
  HistoryTest.cpp
  InPlaceTest.cpp
  RestartTest.cpp
  SettingsTest.cpp)

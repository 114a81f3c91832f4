# SPDX-License-Identifier: LGPL-3.0-or-later
# The adapter layer (adapters/common): the adapter file in both layouts and its errors, the
# coupled command line, and the interface meshes on a real couplet::Participant (vertex
# merging on 2D meshes; write and read through a coupling of two participants in threads).
couplet_add_unit_test(NAME test-adapter LIBRARY couplet_adapter_common SOURCES
  AdapterConfigTest.cpp
  CommandLineTest.cpp
  InterfaceMeshTest.cpp)

// SPDX-License-Identifier: LGPL-3.0-or-later
// Paths of the stored Gmsh meshes (data/gmsh, written by data/gmsh/generate.sh) and the
// message of an expected FluidError.
#pragma once
#include "meshio/GmshMeshReader.hpp"
#include "util/FluidError.hpp"

#include <gtest/gtest.h>

#include <string>

namespace couplet::fluid::meshio::testing {

inline std::string gmshData(const std::string &name)
{
  return std::string(COUPLET_FLUID_TEST_DATA) + "/gmsh/" + name;
}

/// The FluidError message of reading @p name; fails the test when nothing is thrown.
inline std::string gmshError(const std::string &name,
                             const std::map<std::string, mesh::PatchType> &types = {})
{
  try {
    readGmshMesh(gmshData(name), types);
  } catch (const FluidError &e) {
    return e.what();
  }
  ADD_FAILURE() << "reading " << name << " did not throw";
  return "";
}

} // namespace couplet::fluid::meshio::testing

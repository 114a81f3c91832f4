// SPDX-License-Identifier: LGPL-3.0-or-later
// Messages of the Gmsh reader: each names the file, the line or byte offset where there is
// one, what is wrong and the fix.
#include "GmshTestSupport.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace couplet::fluid::meshio {
namespace {

using testing::gmshData;
using testing::gmshError;

/// Success when @p message contains @p part; the message is printed otherwise.
::testing::AssertionResult contains(const std::string &message, const std::string &part)
{
  if (message.find(part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' is not in: " << message;
}

/// The line of the first element block of $Elements in a 4.1 ASCII file.
int firstBlockLine(const std::string &name)
{
  std::ifstream in(gmshData(name));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line == "$Elements")
      return n + 2;
  return -1;
}

TEST(GmshReaderError, SecondOrderAscii)
{
  // the first block of the second-order mesh: 6-node triangles of a physical surface
  const std::string m = gmshError("cube_order2.msh");
  EXPECT_TRUE(contains(m, "cube_order2.msh:" + std::to_string(firstBlockLine("cube_order2.msh")) +
                           ": unsupported 6-node second-order triangle (type 9)"));
  EXPECT_TRUE(contains(m, "Mesh.ElementOrder = 1;"));
  EXPECT_TRUE(contains(m, "$Elements"));
}

TEST(GmshReaderError, SecondOrderBinary)
{
  const std::string m = gmshError("cube_order2_22bin.msh");
  EXPECT_TRUE(contains(m, "cube_order2_22bin.msh: byte "));
  EXPECT_TRUE(contains(m, "second-order"));
  EXPECT_TRUE(contains(m, "Mesh.ElementOrder = 1;"));
}

TEST(GmshReaderError, BoundaryFaceWithoutGroup)
{
  const std::string m = gmshError("cube_nogroup.msh");
  EXPECT_TRUE(contains(m, "cube_nogroup.msh: "));
  EXPECT_TRUE(contains(m, " boundary face(s) are in no physical surface, e.g. the face at ("));
  EXPECT_TRUE(contains(m, "Physical Surface(\"walls\", 3) = {1, 2};"));
  // the example face lies on z = 1, the surface left out of the groups
  // (no std::regex: GCC 12 warns inside it in the sanitizer build)
  const std::size_t at = m.find("at (");
  ASSERT_NE(at, std::string::npos) << m;
  std::istringstream point(m.substr(at + 4));
  double x = 0, y = 0, z = 0;
  point >> x >> y >> z;
  EXPECT_TRUE(point && z == 1.0 && point.get() == ')') << m;
}

TEST(GmshReaderError, TruncatedAscii)
{
  const std::string m = gmshError("cube_truncated.msh");
  EXPECT_TRUE(contains(m, "cube_truncated.msh:701: the file ends where"));
  EXPECT_TRUE(contains(m, "truncated"));
  EXPECT_TRUE(contains(m, "(in $Elements)"));
}

TEST(GmshReaderError, TruncatedBinary)
{
  const std::string m = gmshError("cube_truncated_bin.msh");
  EXPECT_TRUE(contains(m, "cube_truncated_bin.msh: byte "));
  EXPECT_TRUE(contains(m, "truncated"));
  EXPECT_TRUE(contains(m, "(in $Nodes)"));
}

TEST(GmshReaderError, BoundaryElementMatchingNoFace)
{
  const std::string m = gmshError("hex_unmatched_22.msh");
  EXPECT_TRUE(contains(m, "hex_unmatched_22.msh: 1 boundary element(s) in physical surfaces "
                          "match no face of a 3D cell, e.g. "));
  EXPECT_TRUE(contains(m, "hex_unmatched_22.msh:36 (element 10 of 'rest')"));
}

TEST(GmshReaderError, FaceInTwoGroups)
{
  const std::string m = gmshError("hex_twogroups_22.msh");
  EXPECT_TRUE(contains(m, "hex_twogroups_22.msh:36: the face (0 1 0) (0 0 0) (0 0 1) (0 1 1) "
                          "is in two physical surfaces, 'rest' and 'base'"));
}

TEST(GmshReaderError, UnnamedGroup)
{
  const std::string m = gmshError("hex_unnamed_22.msh");
  EXPECT_TRUE(contains(m, "hex_unnamed_22.msh:36: physical surface 8 has no name"));
  EXPECT_TRUE(contains(m, "Physical Surface(\"inlet\", 8) = {...};"));
}

TEST(GmshReaderError, GroupOnAnInternalFace)
{
  const std::string m = gmshError("two_hex_baffle_22.msh");
  EXPECT_TRUE(contains(m, "two_hex_baffle_22.msh:43: element 13 of 'baffle' lies between two "
                          "cells, at (1 0 0) (1 1 0) (1 1 1) (1 0 1)"));
  EXPECT_TRUE(contains(m, "remove the surface from the physical group"));
}

TEST(GmshReaderError, UnknownPatchInTypes)
{
  const std::string m = gmshError("channel_41.msh", {{"wall", mesh::PatchType::Wall}});
  EXPECT_TRUE(contains(m, "patch 'wall'"));
  EXPECT_TRUE(contains(m, "inlet, outlet, walls, frontAndBack"));
}

TEST(GmshReaderError, MissingFile)
{
  const std::string m = gmshError("no_such.msh");
  EXPECT_TRUE(contains(m, "cannot open the Gmsh mesh"));
  EXPECT_TRUE(contains(m, "no_such.msh"));
}

} // namespace
} // namespace couplet::fluid::meshio

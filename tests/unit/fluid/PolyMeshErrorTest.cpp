// SPDX-License-Identifier: LGPL-3.0-or-later
// Every PolyMesh invariant broken on purpose: the FluidError names the mesh, the face,
// cell or patch, and what is wrong.
#include "PolyMeshTestSupport.hpp"

#include "mesh/PolyMesh.hpp"
#include "util/FluidError.hpp"

#include <gtest/gtest.h>

#include <string>

namespace couplet::fluid::mesh {
namespace {

using testing::block;
using testing::fromCells;
using testing::hexFaces;
using testing::MeshArrays;
using testing::unitCubePoints;

/// Whether @p text contains @p part, showing both when not.
::testing::AssertionResult contains(const std::string &text, const std::string &part)
{
  if (text.find(part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

std::string errorOf(const MeshArrays &m)
{
  try {
    m.build();
  } catch (const FluidError &e) {
    return e.what();
  }
  return "(no error)";
}

MeshArrays cube() { return fromCells(unitCubePoints(), {hexFaces({0, 1, 2, 3, 4, 5, 6, 7})}); }

TEST(PolyMeshError, FaceWithTwoPoints)
{
  MeshArrays m = cube();
  m.facePoints.erase(m.facePoints.begin() + 2, m.facePoints.begin() + 4);
  for (std::size_t f = 1; f < m.faceOffsets.size(); ++f)
    m.faceOffsets[f] -= 2;
  EXPECT_EQ(errorOf(m), "test mesh: face 0 has 2 points; a face needs at least 3 (remove collapsed faces)");
}

TEST(PolyMeshError, PointIndexOutOfRange)
{
  MeshArrays m = cube();
  m.facePoints[5] = 8;
  EXPECT_TRUE(contains(errorOf(m), "test mesh: face 1 ("));
  EXPECT_TRUE(contains(errorOf(m), "point index 8 is out of range 0..7 (the mesh has 8 points)"));
}

TEST(PolyMeshError, OffsetsAndOwnerSizes)
{
  MeshArrays m = cube();
  m.faceOffsets.back() += 1;
  EXPECT_TRUE(contains(errorOf(m), "the last face offset is 25 but there are 24 face point indices"));
  m = cube();
  m.owner.pop_back();
  EXPECT_EQ(errorOf(m), "test mesh: there are 6 faces but 5 owners; give one owner cell per face");
}

TEST(PolyMeshError, OwnerNotBelowNeighbour)
{
  MeshArrays m = block(2, 1, 1);
  std::swap(m.owner[0], m.neighbour[0]);
  EXPECT_TRUE(contains(errorOf(m), "test mesh: internal face 0: neighbour 0 is not greater than owner 1"));
}

TEST(PolyMeshError, NotUpperTriangular)
{
  MeshArrays m = block(3, 1, 1); // internal faces (0,1), (1,2)
  ASSERT_EQ(m.neighbour.size(), 2u);
  std::swap(m.owner[0], m.owner[1]);
  std::swap(m.neighbour[0], m.neighbour[1]);
  EXPECT_TRUE(contains(errorOf(m), "internal face 1 (owner 0, neighbour 1) comes after internal face 0 "
                                    "(owner 1, neighbour 2): internal faces must be in upper-triangular order"));
}

TEST(PolyMeshError, CellNumberingGap)
{
  MeshArrays m = cube();
  for (int &o : m.owner)
    o = 1;
  EXPECT_TRUE(contains(errorOf(m), "test mesh: cell 0 has no faces, but cells up to 1 are named"));
}

TEST(PolyMeshError, CellWithThreeFaces)
{
  MeshArrays m = fromCells({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{{0, 1, 2}, {0, 1, 3}, {1, 2, 3}}});
  EXPECT_EQ(errorOf(m), "test mesh: cell 0 has 3 faces; a closed cell needs at least 4");
}

TEST(PolyMeshError, PatchesNotContiguousOrNotCovering)
{
  MeshArrays m = block(2, 1, 1); // 1 internal face, 10 boundary faces
  m.patches = {{"left", PatchType::Wall, 1, 4}, {"right", PatchType::Patch, 6, 6}};
  EXPECT_TRUE(contains(errorOf(m), "test mesh: patch 1 'right': starts at face 6, expected 5 (right after the "
                                    "previous patch)"));
  m.patches = {{"left", PatchType::Wall, 1, 4}, {"right", PatchType::Patch, 5, 5}};
  EXPECT_TRUE(contains(errorOf(m), "the patches cover faces 1..9 but the boundary faces are 1..10"));
  m.patches = {{"left", PatchType::Wall, 0, 5}, {"right", PatchType::Patch, 5, 6}};
  EXPECT_TRUE(contains(errorOf(m), "patch 0 'left': starts at face 0, expected 1 (the first boundary face"));
  m.patches = {{"side", PatchType::Wall, 1, 5}, {"side", PatchType::Patch, 6, 5}};
  EXPECT_TRUE(contains(errorOf(m), "patch 1 'side': the name is used by an earlier patch"));
}

TEST(PolyMeshError, InvertedCell)
{
  MeshArrays m = cube();
  std::reverse(m.facePoints.begin(), m.facePoints.end()); // every loop turned inwards
  std::reverse(m.faceOffsets.begin(), m.faceOffsets.end());
  for (int &o : m.faceOffsets)
    o = 24 - o;
  EXPECT_TRUE(contains(errorOf(m), "test mesh: cell 0 (near 0.5 0.5 0.5) has volume -1; a cell's volume must be positive"));
}

TEST(PolyMeshError, ZeroAreaFace)
{
  // The cube's top face collapsed to a point: a pyramid whose "top" has no area.
  std::vector<Eigen::Vector3d> points = unitCubePoints();
  for (int p = 4; p < 8; ++p)
    points[p] = Eigen::Vector3d(0.5, 0.5, 1.0);
  MeshArrays m = fromCells(unitCubePoints(), {hexFaces({0, 1, 2, 3, 4, 5, 6, 7})});
  m.points = points;
  EXPECT_TRUE(contains(errorOf(m), "test mesh: face 5 (4 5 6 7) has zero area"));
}

TEST(PolyMeshError, MovePointsThatInvertLeaveTheMeshUnchanged)
{
  PolyMesh mesh = cube().build();
  std::vector<Eigen::Vector3d> mirrored = mesh.points();
  for (Eigen::Vector3d &p : mirrored)
    p.x() = -p.x();
  EXPECT_THROW(mesh.movePoints(mirrored), FluidError);
  EXPECT_NEAR(mesh.cellVolumes()[0], 1.0, 1e-15);
  EXPECT_EQ(mesh.points()[1].x(), 1.0);
  EXPECT_THROW(mesh.movePoints({}), FluidError);
}

TEST(PolyMeshError, UnknownPatchListsTheNames)
{
  MeshArrays m = block(2, 1, 1);
  m.patches = {{"inlet", PatchType::Patch, 1, 5}, {"walls", PatchType::Wall, 6, 5}};
  const PolyMesh mesh = m.build();
  try {
    mesh.patch("outlet");
    FAIL() << "no error";
  } catch (const FluidError &e) {
    EXPECT_EQ(std::string(e.what()), "test mesh: no patch 'outlet'; the patches are: inlet, walls");
  }
}

} // namespace
} // namespace couplet::fluid::mesh

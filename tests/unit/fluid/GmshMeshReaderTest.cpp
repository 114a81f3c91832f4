// SPDX-License-Identifier: LGPL-3.0-or-later
// The Gmsh reader on stored meshes: a unit cube of tetrahedra, a 2D channel extruded one
// cell thick (hexahedra and prisms) and a mixed cube (hexahedra, pyramids, tetrahedra),
// each in format 2.2 ASCII, 4.1 ASCII and 4.1 binary; one hand-written hexahedron.
#include "GmshTestSupport.hpp"
#include "PolyMeshTestSupport.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace couplet::fluid::meshio {
namespace {

using mesh::PatchType;
using mesh::PolyMesh;
using testing::gmshData;

struct Expected {
  std::string name;
  int cells;
  int faceSlots;    ///< sum over cells of their face count (4 tet, 6 hex, 5 prism/pyramid)
  int boundaryFaces; ///< triangles + quadrangles in the file's physical surfaces
  double volume;
  std::vector<std::string> patches; ///< in physical tag order
};

const std::vector<Expected> cases{
    {"cube", 387, 4 * 387, 264, 1.0, {"inlet", "outlet", "walls"}},
    {"channel", 116, 6 * 32 + 5 * 84, 272, 0.1, {"inlet", "outlet", "walls", "frontAndBack"}},
    {"mixed", 197, 6 * 18 + 5 * 9 + 4 * 170, 115, 1.0, {"left", "right", "sides"}},
};

class GmshCase : public ::testing::TestWithParam<Expected> {};

PolyMesh read(const std::string &name, const std::string &format)
{
  return readGmshMesh(gmshData(name + "_" + format + ".msh"));
}

void expectSameMesh(const PolyMesh &a, const PolyMesh &b)
{
  ASSERT_EQ(a.pointCount(), b.pointCount());
  for (int p = 0; p < a.pointCount(); ++p)
    EXPECT_LE((a.points()[p] - b.points()[p]).norm(), 1e-15) << "point " << p;
  EXPECT_EQ(a.faceOffsets(), b.faceOffsets());
  EXPECT_EQ(a.facePoints(), b.facePoints());
  EXPECT_EQ(a.owner(), b.owner());
  EXPECT_EQ(a.neighbour(), b.neighbour());
  ASSERT_EQ(a.patches().size(), b.patches().size());
  for (std::size_t i = 0; i < a.patches().size(); ++i) {
    EXPECT_EQ(a.patches()[i].name, b.patches()[i].name);
    EXPECT_EQ(a.patches()[i].start, b.patches()[i].start);
    EXPECT_EQ(a.patches()[i].size, b.patches()[i].size);
  }
}

TEST_P(GmshCase, CountsAndPatches)
{
  const Expected &x = GetParam();
  const PolyMesh m = read(x.name, "41");
  EXPECT_EQ(m.cellCount(), x.cells);
  EXPECT_EQ(m.faceCount() - m.internalFaceCount(), x.boundaryFaces);
  EXPECT_EQ(2 * m.internalFaceCount() + x.boundaryFaces, x.faceSlots);
  ASSERT_EQ(m.patches().size(), x.patches.size());
  int start = m.internalFaceCount();
  for (std::size_t i = 0; i < x.patches.size(); ++i) {
    EXPECT_EQ(m.patches()[i].name, x.patches[i]);
    EXPECT_EQ(m.patches()[i].type, PatchType::Patch);
    EXPECT_EQ(m.patches()[i].start, start);
    start += m.patches()[i].size;
  }
  EXPECT_EQ(start, m.faceCount());
}

TEST_P(GmshCase, AllFormatsGiveTheSameMesh)
{
  const PolyMesh reference = read(GetParam().name, "41");
  expectSameMesh(reference, read(GetParam().name, "22"));
  expectSameMesh(reference, read(GetParam().name, "41bin"));
}

TEST_P(GmshCase, UpperTriangularOrder)
{
  const PolyMesh m = read(GetParam().name, "41bin");
  for (int f = 0; f < m.internalFaceCount(); ++f) {
    EXPECT_LT(m.owner()[f], m.neighbour()[f]);
    if (f > 0) {
      const bool ordered = m.owner()[f - 1] < m.owner()[f] ||
                           (m.owner()[f - 1] == m.owner()[f] &&
                            m.neighbour()[f - 1] < m.neighbour()[f]);
      EXPECT_TRUE(ordered) << "internal face " << f;
    }
  }
}

TEST_P(GmshCase, ClosedCellsAndVolume)
{
  const Expected &x = GetParam();
  const PolyMesh m = read(x.name, "22");
  double volume = 0;
  for (int c = 0; c < m.cellCount(); ++c) {
    EXPECT_GT(m.cellVolumes()[c], 0) << "cell " << c;
    volume += m.cellVolumes()[c];
  }
  EXPECT_LT(mesh::testing::largestClosureError(m), 1e-14);
  EXPECT_NEAR(volume, x.volume, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Meshes, GmshCase, ::testing::ValuesIn(cases),
                         [](const auto &info) { return info.param.name; });

/// Sum of the area vectors of a patch (outward) and of their magnitudes.
std::pair<Eigen::Vector3d, double> patchArea(const PolyMesh &m, const std::string &name)
{
  const mesh::Patch &p = m.patch(name);
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  double a = 0;
  for (int f = p.start; f < p.start + p.size; ++f) {
    s += m.faceAreas()[f];
    a += m.faceAreas()[f].norm();
  }
  return {s, a};
}

TEST(GmshReader, ChannelPatchesOutward)
{
  const PolyMesh m = read("channel", "41");
  EXPECT_EQ(m.patch("inlet").size, 4);
  EXPECT_EQ(m.patch("outlet").size, 4);
  EXPECT_EQ(m.patch("walls").size, 32);
  EXPECT_EQ(m.patch("frontAndBack").size, 2 * (32 + 84));
  EXPECT_LT((patchArea(m, "inlet").first - Eigen::Vector3d(-0.05, 0, 0)).norm(), 1e-14);
  EXPECT_LT((patchArea(m, "outlet").first - Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-14);
  EXPECT_LT(patchArea(m, "walls").first.norm(), 1e-14); // top and bottom cancel
  EXPECT_NEAR(patchArea(m, "walls").second, 2 * 2 * 0.1, 1e-13);
  EXPECT_LT(patchArea(m, "frontAndBack").first.norm(), 1e-14);
  EXPECT_NEAR(patchArea(m, "frontAndBack").second, 2 * 2 * 0.5, 1e-13);
}

TEST(GmshReader, CubePatchesOutward)
{
  const PolyMesh m = read("cube", "41bin");
  EXPECT_LT((patchArea(m, "inlet").first - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-14);
  EXPECT_LT((patchArea(m, "outlet").first - Eigen::Vector3d(1, 0, 0)).norm(), 1e-14);
  EXPECT_NEAR(patchArea(m, "walls").second, 4, 1e-13);
  const PolyMesh mixed = read("mixed", "41");
  EXPECT_EQ(mixed.patch("left").size, 9);
  EXPECT_LT((patchArea(mixed, "right").first - Eigen::Vector3d(1, 0, 0)).norm(), 1e-14);
}

TEST(GmshReader, PatchTypesFromTheCaller)
{
  const PolyMesh m = readGmshMesh(gmshData("channel_41.msh"),
                                  {{"frontAndBack", PatchType::Empty}, {"walls", PatchType::Wall}});
  EXPECT_EQ(m.patch("frontAndBack").type, PatchType::Empty);
  EXPECT_EQ(m.patch("walls").type, PatchType::Wall);
  EXPECT_EQ(m.patch("inlet").type, PatchType::Patch);
}

TEST(GmshReader, NodeTagsWithGapsAndUnusedNodes)
{
  // one hexahedron, tags 10..80 out of order plus an unused node 999; "rest" (tag 5)
  // comes before "base" (tag 7); the duplicated element 10 is the same face, once
  const PolyMesh m = readGmshMesh(gmshData("hex_gaps_22.msh"));
  ASSERT_EQ(m.pointCount(), 8);
  EXPECT_EQ(m.points()[0], Eigen::Vector3d(0, 0, 0)); // tag 10
  EXPECT_EQ(m.points()[3], Eigen::Vector3d(0, 1, 0)); // tag 40
  EXPECT_EQ(m.cellCount(), 1);
  EXPECT_EQ(m.internalFaceCount(), 0);
  ASSERT_EQ(m.patches().size(), 2u);
  EXPECT_EQ(m.patches()[0].name, "rest");
  EXPECT_EQ(m.patches()[0].size, 5);
  EXPECT_EQ(m.patches()[1].name, "base");
  EXPECT_EQ(m.patches()[1].size, 1);
  const int base = m.patch("base").start;
  EXPECT_LT((m.faceAreas()[base] - Eigen::Vector3d(0, 0, -2)).norm(), 1e-15);
  EXPECT_NEAR(m.cellVolumes()[0], 2.0, 1e-15);
}

TEST(GmshReader, TwoHexahedraShareOneInternalFace)
{
  // "baffle" is named in $PhysicalNames but has no elements: an empty patch
  const PolyMesh m = readGmshMesh(gmshData("two_hex_22.msh"));
  EXPECT_EQ(m.cellCount(), 2);
  ASSERT_EQ(m.internalFaceCount(), 1);
  EXPECT_EQ(m.owner()[0], 0);
  EXPECT_EQ(m.neighbour()[0], 1);
  EXPECT_LT((m.faceAreas()[0] - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15); // out of cell 0
  ASSERT_EQ(m.patches().size(), 2u);
  EXPECT_EQ(m.patch("walls").size, 10);
  EXPECT_EQ(m.patch("baffle").size, 0);
  EXPECT_EQ(m.patch("baffle").start, 11);
}

} // namespace
} // namespace couplet::fluid::meshio

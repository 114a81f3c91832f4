// SPDX-License-Identifier: LGPL-3.0-or-later
// PolyMesh geometry on hand-built meshes: a cube, a block of cubes, affine and distorted
// hexahedra, a tetrahedron, a prism and a polyhedron, their closure (sum of the outward
// area vectors of a cell = 0), and movePoints.
#include "PolyMeshTestSupport.hpp"

#include "mesh/PolyMesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <numeric>

namespace couplet::fluid::mesh {
namespace {

using testing::block;
using testing::expectClosedCells;
using testing::fromCells;
using testing::hexFaces;
using testing::unitCubePoints;

/// Volume by the divergence theorem, V = 1/3 sum x_f . S_f (exact for the pyramid
/// decomposition of a closed cell, whatever the apex).
std::vector<double> divergenceVolumes(const PolyMesh &mesh)
{
  std::vector<double> v(mesh.cellCount(), 0.0);
  for (int f = 0; f < mesh.faceCount(); ++f)
    v[mesh.owner()[f]] += mesh.faceCentres()[f].dot(mesh.faceAreas()[f]) / 3.0;
  for (int f = 0; f < mesh.internalFaceCount(); ++f)
    v[mesh.neighbour()[f]] -= mesh.faceCentres()[f].dot(mesh.faceAreas()[f]) / 3.0;
  return v;
}

PolyMesh unitCube() { return fromCells(unitCubePoints(), {hexFaces({0, 1, 2, 3, 4, 5, 6, 7})}).build(); }

TEST(PolyMesh, UnitCube)
{
  const PolyMesh mesh = unitCube();
  EXPECT_EQ(mesh.cellCount(), 1);
  EXPECT_EQ(mesh.faceCount(), 6);
  EXPECT_EQ(mesh.internalFaceCount(), 0);
  EXPECT_EQ(mesh.pointCount(), 8);
  EXPECT_NEAR(mesh.cellVolumes()[0], 1.0, 1e-15);
  EXPECT_LT((mesh.cellCentres()[0] - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 1e-15);
  for (int f = 0; f < 6; ++f) {
    EXPECT_NEAR(mesh.faceAreas()[f].norm(), 1.0, 1e-15);
    // Outward: the face centre lies on the side the normal points to.
    EXPECT_GT(mesh.faceAreas()[f].dot(mesh.faceCentres()[f] - mesh.cellCentres()[0]), 0.0);
  }
  expectClosedCells(mesh, 1e-15);
  EXPECT_EQ(mesh.patch("walls").size, 6);
  EXPECT_EQ(mesh.patch("walls").type, PatchType::Wall);
}

TEST(PolyMesh, Block2x2x1)
{
  const PolyMesh mesh = block(2, 2, 1).build();
  EXPECT_EQ(mesh.cellCount(), 4);
  EXPECT_EQ(mesh.internalFaceCount(), 4);
  EXPECT_EQ(mesh.faceCount(), 20);
  EXPECT_EQ(mesh.pointCount(), 18);
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(mesh.cellVolumes()[c], 1.0, 1e-14);
  EXPECT_LT((mesh.cellCentres()[3] - Eigen::Vector3d(1.5, 1.5, 0.5)).norm(), 1e-14);
  for (int f = 0; f < mesh.internalFaceCount(); ++f) {
    // Internal normals point from owner to neighbour.
    const Eigen::Vector3d d = mesh.cellCentres()[mesh.neighbour()[f]] - mesh.cellCentres()[mesh.owner()[f]];
    EXPECT_NEAR(mesh.faceAreas()[f].dot(d), 1.0, 1e-14);
  }
  expectClosedCells(mesh, 1e-14);
}

TEST(PolyMesh, AffineHexahedron)
{
  Eigen::Matrix3d A;
  A << 1.3, 0.2, -0.1, 0.1, 0.9, 0.3, -0.2, 0.15, 1.1;
  const Eigen::Vector3d b(2.0, -1.0, 0.5);
  std::vector<Eigen::Vector3d> points = unitCubePoints();
  for (Eigen::Vector3d &p : points)
    p = A * p + b;
  const PolyMesh mesh = fromCells(points, {hexFaces({0, 1, 2, 3, 4, 5, 6, 7})}).build();
  // An affine map keeps the faces planar: volume det A, centre the image of the cube's.
  EXPECT_NEAR(mesh.cellVolumes()[0], A.determinant(), 1e-14);
  EXPECT_LT((mesh.cellCentres()[0] - (A * Eigen::Vector3d(0.5, 0.5, 0.5) + b)).norm(), 1e-14);
  expectClosedCells(mesh, 1e-14);
}

TEST(PolyMesh, DistortedHexahedron)
{
  // Corners moved independently: warped (non-planar) faces.
  std::vector<Eigen::Vector3d> points = unitCubePoints();
  points[6] += Eigen::Vector3d(0.3, 0.2, 0.25);
  points[1] += Eigen::Vector3d(0.1, -0.15, 0.05);
  points[4] += Eigen::Vector3d(-0.1, 0.05, 0.2);
  const PolyMesh mesh = fromCells(points, {hexFaces({0, 1, 2, 3, 4, 5, 6, 7})}).build();
  expectClosedCells(mesh, 1e-14);
  EXPECT_NEAR(mesh.cellVolumes()[0], divergenceVolumes(mesh)[0], 1e-14);
  // Within the bounding box of the moved points.
  EXPECT_GT(mesh.cellVolumes()[0], 0.5);
  EXPECT_LT(mesh.cellVolumes()[0], 1.4 * 1.35 * 1.25);
}

TEST(PolyMesh, Tetrahedron)
{
  const std::vector<Eigen::Vector3d> points{{0.1, 0.2, 0.0}, {2.0, 0.1, 0.3}, {0.4, 1.5, -0.2}, {0.5, 0.6, 1.7}};
  const PolyMesh mesh = fromCells(points, {{{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 2, 3}}}).build();
  Eigen::Matrix3d edges;
  edges << points[1] - points[0], points[2] - points[0], points[3] - points[0];
  EXPECT_NEAR(mesh.cellVolumes()[0], std::abs(edges.determinant()) / 6.0, 1e-15);
  const Eigen::Vector3d centroid = (points[0] + points[1] + points[2] + points[3]) / 4.0;
  EXPECT_LT((mesh.cellCentres()[0] - centroid).norm(), 1e-15);
  // Triangles exactly: centre the vertex average, area half the cross product.
  for (int f = 0; f < 4; ++f) {
    const Eigen::Vector3d &a = points[mesh.facePoint(f, 0)], &b = points[mesh.facePoint(f, 1)],
                          &c = points[mesh.facePoint(f, 2)];
    EXPECT_LT((mesh.faceCentres()[f] - (a + b + c) / 3.0).norm(), 1e-15);
    EXPECT_LT((mesh.faceAreas()[f] - 0.5 * (b - a).cross(c - a)).norm(), 1e-15);
  }
  expectClosedCells(mesh, 1e-15);
}

TEST(PolyMesh, Prism)
{
  // A right prism over the triangle (0,0) (2,0) (0,1), height 3: volume 1 * 3.
  const std::vector<Eigen::Vector3d> points{{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 3}, {2, 0, 3}, {0, 1, 3}};
  const PolyMesh mesh = fromCells(points, {{{0, 1, 2}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}}).build();
  EXPECT_EQ(mesh.faceCount(), 5);
  EXPECT_NEAR(mesh.cellVolumes()[0], 3.0, 1e-14);
  EXPECT_LT((mesh.cellCentres()[0] - Eigen::Vector3d(2.0 / 3.0, 1.0 / 3.0, 1.5)).norm(), 1e-14);
  expectClosedCells(mesh, 1e-14);
}

TEST(PolyMesh, PolyhedronWithSplitFace)
{
  // The unit cube with its top face split into two quads at x = 0.5: 7 faces, two of them
  // pentagons (the sides that carry the new points).
  std::vector<Eigen::Vector3d> points = unitCubePoints();
  points.emplace_back(0.5, 0.0, 1.0); // 8, on edge 4-5
  points.emplace_back(0.5, 1.0, 1.0); // 9, on edge 7-6
  const testing::Cell cell{{0, 3, 2, 1}, {4, 8, 9, 7}, {8, 5, 6, 9}, {0, 1, 5, 8, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 9, 6}, {3, 0, 4, 7}};
  // A neighbouring cube on the side x = 1 makes it a two-cell mesh with one internal face.
  points.emplace_back(2, 0, 0);
  points.emplace_back(2, 1, 0);
  points.emplace_back(2, 0, 1);
  points.emplace_back(2, 1, 1);
  const PolyMesh mesh = fromCells(points, {cell, hexFaces({1, 10, 11, 2, 5, 12, 13, 6})}).build();
  EXPECT_EQ(mesh.cellCount(), 2);
  EXPECT_EQ(mesh.internalFaceCount(), 1);
  EXPECT_EQ(mesh.faceCount(), 7 + 6 - 1);
  EXPECT_NEAR(mesh.cellVolumes()[0], 1.0, 1e-15);
  EXPECT_NEAR(mesh.cellVolumes()[1], 1.0, 1e-15);
  EXPECT_LT((mesh.cellCentres()[0] - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 1e-15);
  EXPECT_LT((mesh.cellCentres()[1] - Eigen::Vector3d(1.5, 0.5, 0.5)).norm(), 1e-15);
  EXPECT_LT((mesh.faceAreas()[0] - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
  expectClosedCells(mesh, 1e-15);
}

TEST(PolyMesh, MovePointsTranslationAndScaling)
{
  PolyMesh mesh = block(3, 2, 2).build();
  // Warp it first so that the test is not only about cubes.
  std::vector<Eigen::Vector3d> points = mesh.points();
  for (Eigen::Vector3d &p : points)
    p += Eigen::Vector3d(0.1 * std::sin(p.y() + 2 * p.z()), 0.08 * std::cos(p.x()), 0.05 * p.x() * p.y());
  mesh.movePoints(points);
  const std::vector<double> volumes = mesh.cellVolumes();
  const std::vector<Eigen::Vector3d> centres = mesh.cellCentres();
  expectClosedCells(mesh, 1e-13);

  const Eigen::Vector3d shift(10.0, -3.0, 7.5);
  std::vector<Eigen::Vector3d> moved = points;
  for (Eigen::Vector3d &p : moved)
    p += shift;
  mesh.movePoints(moved);
  for (int c = 0; c < mesh.cellCount(); ++c) {
    EXPECT_NEAR(mesh.cellVolumes()[c], volumes[c], 1e-13) << "cell " << c;
    EXPECT_LT((mesh.cellCentres()[c] - centres[c] - shift).norm(), 1e-13) << "cell " << c;
  }

  const double s = 2.5;
  std::vector<Eigen::Vector3d> scaled = points;
  for (Eigen::Vector3d &p : scaled)
    p *= s;
  mesh.movePoints(scaled);
  for (int c = 0; c < mesh.cellCount(); ++c) {
    EXPECT_NEAR(mesh.cellVolumes()[c], s * s * s * volumes[c], 1e-12) << "cell " << c;
    EXPECT_LT((mesh.cellCentres()[c] - s * centres[c]).norm(), 1e-12) << "cell " << c;
  }
  const double total = std::accumulate(mesh.cellVolumes().begin(), mesh.cellVolumes().end(), 0.0);
  EXPECT_NEAR(total, s * s * s * std::accumulate(volumes.begin(), volumes.end(), 0.0), 1e-11);
}

} // namespace
} // namespace couplet::fluid::mesh

// SPDX-License-Identifier: LGPL-3.0-or-later
// Hand-built meshes for the PolyMesh tests: cells given as loops of point indices are
// turned into OpenFOAM's face addressing (shared faces matched, owner the lower cell,
// normals out of the owner, upper-triangular order, one boundary patch).
#pragma once
#include "mesh/PolyMesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <tuple>
#include <vector>

namespace couplet::fluid::mesh::testing {

/// The largest norm over the cells of the sum of their outward area vectors (zero for
/// closed cells, to round-off).
inline double largestClosureError(const PolyMesh &mesh)
{
  std::vector<Eigen::Vector3d> sum(static_cast<std::size_t>(mesh.cellCount()),
                                   Eigen::Vector3d::Zero());
  for (int f = 0; f < mesh.faceCount(); ++f) {
    sum[static_cast<std::size_t>(mesh.owner()[f])] += mesh.faceAreas()[f];
  }
  for (int f = 0; f < mesh.internalFaceCount(); ++f) {
    sum[static_cast<std::size_t>(mesh.neighbour()[f])] -= mesh.faceAreas()[f];
  }
  double worst = 0.0;
  for (const Eigen::Vector3d &s : sum) {
    worst = std::max(worst, s.norm());
  }
  return worst;
}

/// Every cell closed: its outward area vectors sum to zero within @p tolerance.
inline void expectClosedCells(const PolyMesh &mesh, double tolerance)
{
  EXPECT_LT(largestClosureError(mesh), tolerance) << mesh.source();
}

using Loop = std::vector<int>;
using Cell = std::vector<Loop>;

/// The arrays PolyMesh takes, to build one or to break one on purpose.
struct MeshArrays {
  std::vector<Eigen::Vector3d> points;
  std::vector<int> faceOffsets{0};
  std::vector<int> facePoints;
  std::vector<int> owner;
  std::vector<int> neighbour;
  std::vector<Patch> patches;

  void addFace(const Loop &loop)
  {
    facePoints.insert(facePoints.end(), loop.begin(), loop.end());
    faceOffsets.push_back(static_cast<int>(facePoints.size()));
  }
  PolyMesh build() const
  {
    return PolyMesh(points, faceOffsets, facePoints, owner, neighbour, patches, "test mesh");
  }
};

/// Area vector of a loop by the fan around its point average (orientation test only).
inline Eigen::Vector3d loopNormal(const std::vector<Eigen::Vector3d> &points, const Loop &loop)
{
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  for (int p : loop)
    mid += points[p];
  mid /= static_cast<double>(loop.size());
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i)
    n += (points[loop[(i + 1) % loop.size()]] - points[loop[i]]).cross(mid - points[loop[i]]);
  return n;
}

/// Face addressing from convex cells whose loops may run either way: each loop is turned
/// to point out of its cell (away from the cell's point average).
inline MeshArrays fromCells(const std::vector<Eigen::Vector3d> &points, std::vector<Cell> cells)
{
  for (Cell &cell : cells) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int n = 0;
    for (const Loop &loop : cell)
      for (int p : loop) {
        centre += points[p];
        ++n;
      }
    centre /= n;
    for (Loop &loop : cell) {
      Eigen::Vector3d mid = Eigen::Vector3d::Zero();
      for (int p : loop)
        mid += points[p];
      mid /= static_cast<double>(loop.size());
      if (loopNormal(points, loop).dot(mid - centre) < 0.0)
        std::reverse(loop.begin(), loop.end());
    }
  }
  // Match faces by their sorted point sets.
  std::map<std::vector<int>, std::vector<std::pair<int, Loop>>> byKey;
  for (int c = 0; c < static_cast<int>(cells.size()); ++c)
    for (const Loop &loop : cells[c]) {
      std::vector<int> key = loop;
      std::sort(key.begin(), key.end());
      byKey[key].push_back({c, loop});
    }
  std::vector<std::tuple<int, int, Loop>> internal; // owner, neighbour, loop
  std::vector<std::pair<int, Loop>> boundary;
  for (auto &[key, users] : byKey) {
    if (users.size() == 2) {
      auto [a, b] = std::minmax(users[0], users[1]);
      internal.emplace_back(a.first, b.first, a.second);
    } else {
      boundary.push_back(users[0]);
    }
  }
  std::sort(internal.begin(), internal.end(), [](const auto &x, const auto &y) {
    return std::tie(std::get<0>(x), std::get<1>(x)) < std::tie(std::get<0>(y), std::get<1>(y));
  });
  std::sort(boundary.begin(), boundary.end());
  MeshArrays m;
  m.points = points;
  for (const auto &[o, n, loop] : internal) {
    m.addFace(loop);
    m.owner.push_back(o);
    m.neighbour.push_back(n);
  }
  for (const auto &[o, loop] : boundary) {
    m.addFace(loop);
    m.owner.push_back(o);
  }
  m.patches.push_back({"walls", PatchType::Wall, static_cast<int>(internal.size()),
                       static_cast<int>(boundary.size())});
  return m;
}

/// The six faces of a hexahedron with points p[0..3] at the bottom and p[4..7] above them.
inline Cell hexFaces(const std::vector<int> &p)
{
  return {{p[0], p[3], p[2], p[1]}, {p[4], p[5], p[6], p[7]}, {p[0], p[1], p[5], p[4]},
          {p[1], p[2], p[6], p[5]}, {p[2], p[3], p[7], p[6]}, {p[3], p[0], p[4], p[7]}};
}

/// The unit cube's eight corners, in hexFaces order.
inline std::vector<Eigen::Vector3d> unitCubePoints()
{
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}

/// nx x ny x nz hexahedra filling [0, nx] x [0, ny] x [0, nz].
inline MeshArrays block(int nx, int ny, int nz)
{
  std::vector<Eigen::Vector3d> points;
  auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        points.emplace_back(i, j, k);
  std::vector<Cell> cells;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        cells.push_back(hexFaces({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                  id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                  id(i, j + 1, k + 1)}));
  return fromCells(points, cells);
}

} // namespace couplet::fluid::mesh::testing

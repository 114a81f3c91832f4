// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "mesh/PolyMesh.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace couplet::fluid::mesh {

/// The always-on checks of PolyMesh's invariants, one function per group, each throwing
/// FluidError "<source>: <face/cell/patch>: <what is wrong>; <how to fix it>".
class PolyMeshChecks final {
public:
  /// Sizes, point indices, faces of >= 3 points; @p pointCount points exist.
  static void faces(int pointCount, const std::vector<int> &faceOffsets,
                    const std::vector<int> &facePoints, const std::string &source);

  /// owner/neighbour sizes and ranges, owner < neighbour, upper-triangular order, cells
  /// numbered 0 .. n-1 without gaps, each with >= 4 faces. @return the number of cells.
  static int cells(int faceCount, const std::vector<int> &owner, const std::vector<int> &neighbour,
                   const std::string &source);

  /// Patches with distinct non-empty names, contiguous, covering exactly the boundary
  /// faces internalFaceCount .. faceCount - 1 in order.
  static void patches(int faceCount, int internalFaceCount, const std::vector<Patch> &patches,
                      const std::string &source);

  /// No face of zero area, no cell of non-positive volume.
  static void geometry(const std::vector<int> &faceOffsets, const std::vector<int> &facePoints,
                       const std::vector<Eigen::Vector3d> &faceAreas,
                       const std::vector<Eigen::Vector3d> &cellCentres,
                       const std::vector<double> &cellVolumes, const std::string &source);
};

} // namespace couplet::fluid::mesh

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

namespace couplet::fluid::mesh {

/// Face and cell geometry of a face-addressed polyhedral mesh, computed as OpenFOAM's
/// primitiveMesh does, so that a mesh read from OpenFOAM has the same volumes and centres:
/// - a face is split into a fan of triangles around the average of its points; its area
///   vector is the sum of the triangles' area vectors and its centre the area-weighted
///   mean of the triangles' centroids (a triangle is taken as it is);
/// - a cell is split into pyramids, one per face, with the apex at the average of the
///   cell's face centres; its volume is the sum of the pyramid volumes, signed by the
///   face's outward normal, and its centre the volume-weighted mean of the pyramid
///   centroids (3/4 of the way from the apex to the face centre).
/// The topology is taken as valid (PolyMesh checks it first).
class PolyMeshGeometry final {
public:
  /// Centre and area vector of each face (pointing along the right-hand rule).
  /// @param faceOffsets, facePoints the faces in compressed rows (see PolyMesh)
  static void faces(const std::vector<Eigen::Vector3d> &points, const std::vector<int> &faceOffsets,
                    const std::vector<int> &facePoints, std::vector<Eigen::Vector3d> &centres,
                    std::vector<Eigen::Vector3d> &areas);

  /// Centre and volume of each of @p cellCount cells from the face geometry; S_f points
  /// out of owner[f] and into neighbour[f] (internal faces only).
  static void cells(int cellCount, const std::vector<int> &owner, const std::vector<int> &neighbour,
                    const std::vector<Eigen::Vector3d> &faceCentres,
                    const std::vector<Eigen::Vector3d> &faceAreas,
                    std::vector<Eigen::Vector3d> &centres, std::vector<double> &volumes);
};

} // namespace couplet::fluid::mesh

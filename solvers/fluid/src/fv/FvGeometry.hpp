// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "linalg/LduAddressing.hpp"
#include "mesh/PolyMesh.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace couplet::fluid::fv {

/// The finite-volume quantities of a PolyMesh that every operator needs, computed as
/// OpenFOAM's surfaceInterpolation does (so that the same mesh gives the same
/// discretisation):
/// - linear interpolation weights w_f = |S.(C_N - C_f)| / (|S.(C_f - C_P)| + |S.(C_N - C_f)|)
///   (the owner's share; 1 on boundary faces);
/// - non-orthogonal delta coefficients 1 / max(n.d, 0.05 |d|) with d = C_N - C_P, and on
///   boundary faces 1 / (n.(C_f - C_P));
/// - correction vectors k = n - d / max(n.d, 0.05 |d|) for the explicit non-orthogonal
///   part of face-normal gradients (zero on boundary faces).
/// `update()` recomputes everything after the mesh moved.
class FvGeometry final {
public:
  explicit FvGeometry(const mesh::PolyMesh &mesh);
  void update();

  /// The values update() computes, to go back to without recomputing.
  struct Snapshot {
    std::vector<double> magSf, weights, deltaCoeffs;
    std::vector<Eigen::Vector3d> normals, correction;
    bool orthogonal = false;
  };
  Snapshot snapshot() const;
  /// Back to @p s, which snapshot() took of this mesh's geometry as it is now.
  void restore(const Snapshot &s);

  const mesh::PolyMesh &mesh() const { return _mesh; }
  /// The matrix addressing of the mesh (owner/neighbour of the internal faces).
  const std::shared_ptr<const linalg::LduAddressing> &addressing() const { return _addressing; }
  int cellCount() const { return _mesh.cellCount(); }
  int faceCount() const { return _mesh.faceCount(); }
  int internalFaceCount() const { return _mesh.internalFaceCount(); }

  const std::vector<double> &magSf() const { return _v.magSf; }
  const std::vector<Eigen::Vector3d> &unitNormals() const { return _v.normals; }
  const std::vector<double> &weights() const { return _v.weights; }
  const std::vector<double> &deltaCoeffs() const { return _v.deltaCoeffs; }
  const std::vector<Eigen::Vector3d> &correctionVectors() const { return _v.correction; }
  /// True when every internal face is orthogonal to the line between its cell centres (all
  /// correction vectors zero to round-off): non-orthogonal corrections can be skipped.
  bool orthogonal() const { return _v.orthogonal; }

  /// The patch of each boundary face (index f - internalFaceCount()).
  int patchOfBoundaryFace(int b) const { return _patchOfFace[static_cast<std::size_t>(b)]; }
  /// False for faces of `empty` patches, which carry no flux in a 2D case.
  bool isActivePatch(int patch) const { return _activePatch[static_cast<std::size_t>(patch)]; }
  /// 1 for each Cartesian direction the solution varies in; 0 for the direction normal to
  /// the empty patches of a 2D case.
  const Eigen::Vector3i &solvedDirections() const { return _solved; }
  /// The thickness of a 2D mesh in its empty direction (0 for a 3D mesh), of the mesh as
  /// constructed (in-plane motion keeps it).
  double depth() const { return _depth; }

private:
  const mesh::PolyMesh &_mesh;
  std::shared_ptr<const linalg::LduAddressing> _addressing;
  Snapshot _v; ///< magSf, normals, weights, deltaCoeffs, correction vectors, orthogonal
  std::vector<int> _patchOfFace;
  std::vector<bool> _activePatch;
  Eigen::Vector3i _solved = Eigen::Vector3i::Ones();
  double _depth = 0.0;
};

} // namespace couplet::fluid::fv

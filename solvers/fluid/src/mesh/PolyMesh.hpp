// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

namespace couplet::fluid::mesh {

/// The boundary condition family a patch allows, as OpenFOAM's polyBoundaryMesh types.
enum class PatchType {
  Patch,    ///< generic (inlet, outlet, ...)
  Wall,     ///< walls (no-slip, moving walls, force integration)
  Empty,    ///< the front and back of a one-cell-thick 2D mesh
  Symmetry  ///< symmetryPlane / symmetry
};

/// A named, contiguous range of boundary faces.
struct Patch {
  std::string name;
  PatchType type = PatchType::Patch;
  int start = 0; ///< index of its first face in the mesh's face list
  int size = 0;  ///< number of faces
};

/// A polyhedral, face-addressed finite-volume mesh in OpenFOAM's convention, the layer
/// every fluid module (and the later compressible solver) builds on:
/// - points: coordinates;
/// - faces: each an ordered loop of point indices (any number >= 3), compressed row
///   storage; the face normal (right-hand rule) points out of the owner cell;
/// - internal faces first (0 .. internalFaceCount() - 1), each with owner < neighbour,
///   in upper-triangular order (sorted by owner, then by neighbour); then the boundary
///   faces, grouped patch by patch in the order of patches(); patches have distinct
///   names, are contiguous and cover exactly the boundary faces;
/// - every cell is the set of faces that name it as owner or neighbour; cells are numbered
///   0 .. cellCount() - 1 without gaps and each has at least 4 faces.
///
/// The constructor checks these invariants and throws FluidError naming the broken one.
/// Geometry (face centres and area vectors, cell centres and volumes) is computed from the
/// points at construction and again after movePoints().
class PolyMesh {
public:
  /// @param faceOffsets size faceCount + 1, faceOffsets[0] = 0; face f has the points
  ///        facePoints[faceOffsets[f] .. faceOffsets[f + 1] - 1]
  /// @param owner one cell per face; @param neighbour one cell per internal face
  /// @param source names the mesh in messages ("constant/polyMesh", "case.msh")
  /// @throws FluidError for a broken invariant (see above) or a degenerate face or cell
  ///         (zero area, non-positive volume), naming the face or cell.
  PolyMesh(std::vector<Eigen::Vector3d> points, std::vector<int> faceOffsets,
           std::vector<int> facePoints, std::vector<int> owner, std::vector<int> neighbour,
           std::vector<Patch> patches, std::string source);

  int pointCount() const { return static_cast<int>(_points.size()); }
  int faceCount() const { return static_cast<int>(_owner.size()); }
  int internalFaceCount() const { return static_cast<int>(_neighbour.size()); }
  int cellCount() const { return _cellCount; }
  const std::string &source() const { return _source; }

  const std::vector<Eigen::Vector3d> &points() const { return _points; }
  /// Number of points of face f and its i-th point index.
  int facePointCount(int f) const { return _faceOffsets[f + 1] - _faceOffsets[f]; }
  int facePoint(int f, int i) const { return _facePoints[_faceOffsets[f] + i]; }
  const std::vector<int> &faceOffsets() const { return _faceOffsets; }
  const std::vector<int> &facePoints() const { return _facePoints; }
  const std::vector<int> &owner() const { return _owner; }
  const std::vector<int> &neighbour() const { return _neighbour; }
  const std::vector<Patch> &patches() const { return _patches; }
  /// @throws FluidError listing the patch names when there is no patch @p name.
  const Patch &patch(const std::string &name) const;

  /// Geometry, as OpenFOAM computes it (see PolyMeshGeometry for the decomposition).
  const std::vector<Eigen::Vector3d> &faceCentres() const { return _faceCentres; }
  /// Area vectors S_f: normal to the face, pointing out of the owner, |S_f| = area.
  const std::vector<Eigen::Vector3d> &faceAreas() const { return _faceAreas; }
  const std::vector<Eigen::Vector3d> &cellCentres() const { return _cellCentres; }
  const std::vector<double> &cellVolumes() const { return _cellVolumes; }

  /// New point coordinates (same topology, same number of points); the geometry is
  /// recomputed.
  /// @throws FluidError when the count differs, or a cell turns inside out (non-positive
  ///         volume) or a face collapses, naming it; the mesh is then left unchanged.
  void movePoints(std::vector<Eigen::Vector3d> points);

  /// The points and the geometry computed from them, to go back to without recomputing.
  struct Snapshot {
    std::vector<Eigen::Vector3d> points, faceCentres, faceAreas, cellCentres;
    std::vector<double> cellVolumes;
  };
  Snapshot snapshot() const;
  /// Back to the points and geometry of @p s, which snapshot() of this mesh took.
  /// @throws FluidError when its sizes are not this mesh's.
  void restore(const Snapshot &s);

private:
  void computeGeometry();

  std::vector<Eigen::Vector3d> _points;
  std::vector<int> _faceOffsets;
  std::vector<int> _facePoints;
  std::vector<int> _owner;
  std::vector<int> _neighbour;
  std::vector<Patch> _patches;
  std::string _source;
  int _cellCount = 0;
  std::vector<Eigen::Vector3d> _faceCentres;
  std::vector<Eigen::Vector3d> _faceAreas;
  std::vector<Eigen::Vector3d> _cellCentres;
  std::vector<double> _cellVolumes;
};

} // namespace couplet::fluid::mesh

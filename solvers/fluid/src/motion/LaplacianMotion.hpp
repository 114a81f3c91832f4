// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "config/CaseConfig.hpp"
#include "field/VolField.hpp"
#include "fv/FvGeometry.hpp"
#include "linalg/LinearSolver.hpp"
#include "mesh/PolyMesh.hpp"

#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace couplet::fluid::motion {

/// Mesh motion as OpenFOAM's displacementLaplacian, the solver of the seed study:
/// the cell displacement solves laplacian(gamma, d) = 0 on the current mesh (or, with
/// `matrix: initial-mesh`, on the initial mesh: one constant matrix), with
/// gamma = 1 (uniform), 1/r or 1/r^2 (inverse-distance, quadratic inverse-distance; r the
/// distance of the face centre from the nearest face of the distance patches, taken on the
/// initial mesh), the patch face values of d interpolated from the prescribed point
/// displacements; the point displacement is then the inverse-distance average of the
/// surrounding cell values, overridden on prescribed patches and made tangential on slip
/// patches. Displacements are from the initial points; in 2D the empty-direction component
/// is zero. Prescribed patches: fixed (zero), coupled (set by setPatchDisplacement),
/// oscillating (a function of time).
class LaplacianMotion final {
public:
  /// @param mesh the initial mesh (the reference of all displacements)
  /// @throws FluidError for a slip patch that is not planar, naming it
  LaplacianMotion(const mesh::PolyMesh &mesh, const fv::FvGeometry &geometry, const config::MotionConfig &config);
  ~LaplacianMotion();

  /// The points of @p patch (mesh point indices, ascending): the order setPatchDisplacement
  /// expects.
  const std::vector<int> &patchPoints(const std::string &patch) const;
  /// Sets the displacement (from the initial position) of the points of a `coupled` patch.
  /// @throws FluidError for a patch that is not coupled or a count that does not match
  void setPatchDisplacement(const std::string &patch, const std::vector<Eigen::Vector3d> &displacement);

  /// Solves for the displacement at time @p t on the current mesh; returns the new points.
  std::vector<Eigen::Vector3d> solve(const fv::FvGeometry &current, double t);
  /// True when solve() at @p t would leave every point where it started: all prescribed
  /// displacements (fixed, coupled, oscillating) are zero and so is the displacement field
  /// (e.g. a coupled patch run alone, its flow computed with the structure held).
  bool atRest(double t) const;

  const std::vector<Eigen::Vector3d> &pointDisplacement() const { return _pointDisplacement; }
  const std::vector<Eigen::Vector3d> &initialPoints() const { return _points0; }

  /// Everything solve() depends on besides the mesh, for save/restore.
  struct State {
    std::vector<Eigen::Vector3d> cellDisplacement, pointDisplacement;
    std::map<std::string, std::vector<Eigen::Vector3d>> coupled;
  };
  State saveState() const;
  void restoreState(const State &state);

private:
  void prescribed(double t, std::vector<Eigen::Vector3d> &fixedPoint, std::vector<char> &isFixed) const;

  std::vector<Eigen::Vector3d> _points0;
  /// `matrix: initial-mesh`: the initial mesh and its geometry, which solve() discretises on.
  std::unique_ptr<mesh::PolyMesh> _mesh0;
  std::unique_ptr<fv::FvGeometry> _geometry0;
  config::MotionConfig _config;
  std::vector<config::MotionBc> _bc;        ///< per patch (Empty for empty patches)
  std::vector<std::string> _patchNames;
  std::map<std::string, std::vector<int>> _patchPoints;
  std::map<std::string, std::vector<Eigen::Vector3d>> _coupled;
  std::vector<Eigen::Vector3d> _slipNormal; ///< per patch (slip patches only)
  std::vector<double> _diffusivity;         ///< per face
  std::vector<int> _pointRank;              ///< per point: > 1 prescribed, 1 slip, 0 free
  std::vector<int> _slipPatchOfPoint;       ///< per point: a slip patch it lies on, or -1
  field::VolVectorField _cellDisplacement;
  std::vector<Eigen::Vector3d> _pointDisplacement;
  // Point -> surrounding cells / boundary faces with inverse-distance weights (initial mesh).
  std::vector<int> _pointCellOffsets, _pointCells;
  std::unique_ptr<linalg::LinearSolver> _solver;
};

} // namespace couplet::fluid::motion

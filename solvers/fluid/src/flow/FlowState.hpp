// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "fv/FvGeometry.hpp"
#include "fv/Gradient.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/LaplacianMotion.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace couplet::fluid::flow {

/// The geometry of a moved mesh at its points: restoreState() copies it back instead of
/// computing it again (a checkpoint restore, every coupling iteration of a moving mesh).
struct MovedGeometry {
  mesh::PolyMesh::Snapshot mesh;
  fv::FvGeometry::Snapshot fv;
  fv::GradientScheme::Snapshot gradient;
};

/// Everything a time step of the incompressible solver depends on, for saveState /
/// restoreState (implicit coupling repeats a time window from here) and restarts: the
/// fields, their old-time levels, the face fluxes and velocities, and the mesh (points and
/// the volumes and swept volumes of the old levels).
struct FlowState {
  double time = 0.0;
  double dt = 0.0;
  double dt0 = 0.0;
  int timeIndex = 0;
  double baseTime = 0.0; ///< time = baseTime + (timeIndex - baseIndex) dt while dt is unchanged
  int baseIndex = 0;
  std::vector<Eigen::Vector3d> u, uBoundary, u0, u00;
  std::vector<double> p, pBoundary;
  std::vector<double> phi;                ///< absolute face flux
  std::vector<Eigen::Vector3d> uf, uf0, uf00; ///< face velocities
  std::vector<Eigen::Vector3d> points, points0;
  std::vector<double> v0, v00;            ///< cell volumes of the old levels
  std::vector<double> swept, swept0;      ///< face swept volumes of this and the last step
  std::vector<double> meshPhi;
  bool moving = false;                    ///< the mesh has moved since the start
  motion::LaplacianMotion::State motion; ///< the mesh-motion solver's state (if any)
  /// saveState() of a moved mesh: its geometry at `points` (shared by copies; not in restart
  /// files, which recompute it).
  std::shared_ptr<const MovedGeometry> geometry;
};

/// Residuals and numbers of one time step, for the progress line.
struct StepReport {
  int timeIndex = 0;
  double baseTime = 0.0; ///< time = baseTime + (timeIndex - baseIndex) dt while dt is unchanged
  int baseIndex = 0;
  double time = 0.0;
  double dt = 0.0;
  double courantMean = 0.0, courantMax = 0.0;
  double velocityResidual[3] = {0.0, 0.0, 0.0}; ///< initial residual of the first solve
  int velocityIterations = 0;
  double pressureResidual = 0.0;                ///< initial residual of the first solve
  int pressureIterations = 0;                   ///< over all pressure solves
  double continuityError = 0.0;                 ///< sum |div phi| dt / total volume
  int outerIterations = 0;
  double wallSeconds = 0.0;
  double motionSeconds = 0.0;
};

} // namespace couplet::fluid::flow

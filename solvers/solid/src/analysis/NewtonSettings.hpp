// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

namespace couplet::solid::analysis {

/// Convergence control of the Newton iterations of one increment. An increment has
/// converged when the largest residual force at a free dof is at most residualTolerance
/// times the force scale (the largest entry of f_ext, f_int and, in dynamics, the
/// inertia forces) and the largest displacement correction is at most
/// correctionTolerance times the largest displacement change of the increment. Newton
/// converges quadratically, so after a correction of 1e-3 the error left is of the order of
/// 1e-6 of the change: the defaults keep the iteration error far below the discretisation
/// error without a wasted last iteration.
struct NewtonSettings {
  int maxIterations = 16;
  double residualTolerance = 1.0e-6;
  double correctionTolerance = 1.0e-3;
};

} // namespace couplet::solid::analysis

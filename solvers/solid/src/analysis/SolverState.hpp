// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

namespace couplet::solid::analysis {

/// Everything the time integration carries from one increment to the next, over all dofs
/// (DofMap order). A copy restores the solver exactly (StructureSolver::restoreState).
struct SolverState {
  double stepTime = 0.0;  ///< time within the current *STEP
  double totalTime = 0.0; ///< time since the start of the analysis (ccx's output time)
  int increment = 0;      ///< accepted increments of the step
  Eigen::VectorXd displacement;
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
  Eigen::VectorXd internalForce; ///< f_int(displacement) (HHT needs the previous one)
  Eigen::VectorXd externalForce; ///< f_ext at stepTime, incl. coupling loads
  bool hasAcceleration = false;  ///< false until a dynamic step computed one
};

} // namespace couplet::solid::analysis

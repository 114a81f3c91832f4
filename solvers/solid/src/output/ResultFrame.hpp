// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

namespace couplet::solid::output {

/// The nodal results of one converged increment, handed by an analysis to
/// OutputManager::write(). Vectors are in DofMap order (3 * node index + component) and
/// are not owned: they must stay valid during the write() call only.
struct ResultFrame {
  /// Total time: the periods of all earlier steps plus the time reached in this step (ccx's
  /// "time" in the .dat; for a linear *STATIC step the end of its period).
  double time = 0.0;
  /// 1-based increment number within the step (FREQUENCY=N writes increments N, 2N, ...
  /// and the last).
  int increment = 1;
  /// Required.
  const Eigen::VectorXd *displacement = nullptr;
  /// Required when the step's requests ask for V (only *DYNAMIC steps may).
  const Eigen::VectorXd *velocity = nullptr;
  /// Required when the step's requests ask for RF.
  const Eigen::VectorXd *reaction = nullptr;
};

} // namespace couplet::solid::output

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

namespace couplet::solid::output {

/// One eigenmode of a *FREQUENCY step, handed to OutputManager::writeModes(). Vectors in
/// DofMap order, not owned (valid during the call).
struct ModeShape {
  /// 1-based mode number.
  int number = 1;
  /// omega^2 in (rad/time)^2.
  double eigenvalue = 0.0;
  /// Required: the mode shape (ccx normalises it to unit modal mass, phi^T M phi = 1).
  const Eigen::VectorXd *shape = nullptr;
  /// Required when the step's requests ask for RF: the nodal forces K phi (ccx prints
  /// these for RF in a *FREQUENCY step).
  const Eigen::VectorXd *reaction = nullptr;
};

} // namespace couplet::solid::output

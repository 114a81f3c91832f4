// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include <deque>

namespace couplet::coupling {

/// The first guess of a time window's coupling data, extrapolated from the converged
/// values at the ends of the last windows (<extrapolation-order value="1|2"/>, as in
/// preCICE v2, whose v3 dropped it; a Couplet extension):
///  - order 1 (linear):    x_{n+1} = 2 x_n - x_{n-1}               (error O(dt^2))
///  - order 2 (quadratic): x_{n+1} = 3 x_n - 3 x_{n-1} + x_{n-2}   (error O(dt^3))
/// (preCICE v2's second order, 5/2 x_n - 2 x_{n-1} + 1/2 x_{n-2}, was second-order accurate
/// like the linear one, with half its error constant.) The higher order also amplifies the
/// noise of the converged values more: |coefficients| 2.2 (linear), 4.4 (quadratic).
/// The order falls back while fewer windows are known: the first window after the start
/// (or a restart) uses the last values as they are, the second is at most linear.
class WindowExtrapolation {
public:
  explicit WindowExtrapolation(int order);

  int order() const { return _order; }
  /// Records the converged values at the end of a window.
  void record(const Eigen::VectorXd &windowEnd);
  /// The order usable with the windows recorded so far (0: not yet).
  int usableOrder() const;
  /// The guess for the next window's end; needs usableOrder() >= 1.
  Eigen::VectorXd predict() const;
  /// The recorded window ends, newest first (for the coupling state of a restart).
  const std::deque<Eigen::VectorXd> &ends() const { return _ends; }
  /// A restart continues with the ends of the earlier run (the newest order() + 1 kept).
  void restore(std::deque<Eigen::VectorXd> ends);

private:
  int _order;
  std::deque<Eigen::VectorXd> _ends;  ///< newest first, at most order + 1
};

} // namespace couplet::coupling

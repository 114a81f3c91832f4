// SPDX-License-Identifier: LGPL-3.0-or-later
#include "coupling/WindowExtrapolation.hpp"

#include "util/Check.hpp"

#include <algorithm>
#include <utility>

namespace couplet::coupling {

WindowExtrapolation::WindowExtrapolation(int order) : _order(order) {
  COUPLET_ASSERT(order >= 1 && order <= 2);
}

void WindowExtrapolation::record(const Eigen::VectorXd &windowEnd) {
  COUPLET_ASSERT(_ends.empty() || _ends.front().size() == windowEnd.size());
  if (_ends.size() == static_cast<std::size_t>(_order) + 1) {
    Eigen::VectorXd reused = std::move(_ends.back());  // no allocation per window
    _ends.pop_back();
    reused = windowEnd;
    _ends.push_front(std::move(reused));
  } else {
    _ends.push_front(windowEnd);
  }
}

void WindowExtrapolation::restore(std::deque<Eigen::VectorXd> ends) {
  while (ends.size() > static_cast<std::size_t>(_order) + 1) ends.pop_back();
  _ends = std::move(ends);
}

int WindowExtrapolation::usableOrder() const {
  return std::max(0, std::min(_order, static_cast<int>(_ends.size()) - 1));
}

Eigen::VectorXd WindowExtrapolation::predict() const {
  const int order = usableOrder();
  COUPLET_ASSERT(order >= 1);
  if (order == 1) return 2.0 * _ends[0] - _ends[1];
  return 3.0 * (_ends[0] - _ends[1]) + _ends[2];
}

} // namespace couplet::coupling

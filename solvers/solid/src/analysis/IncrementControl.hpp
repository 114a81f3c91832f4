// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

namespace couplet::solid::analysis {

/// Where StepRunner's automatic incrementation stands within a step, so that a restarted
/// step takes the increments the uninterrupted one would have taken.
struct IncrementControl {
  double next = 0.0; ///< the size of the next increment (0: the step's initial increment)
  int quick = 0;     ///< increments in a row that converged in at most 4 iterations
};

} // namespace couplet::solid::analysis

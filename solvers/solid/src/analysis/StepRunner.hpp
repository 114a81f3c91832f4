// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/IncrementControl.hpp"
#include "analysis/StructureSolver.hpp"

#include <functional>
#include <iosfwd>

namespace couplet::solid::analysis {

/// The standalone time loop of one *STATIC or *DYNAMIC step, written against the
/// StructureSolver hooks only (preSolve / solve / postSolve), as a coupling adapter's loop
/// is. Incrementation as in ccx: the first increment is *STATIC / *DYNAMIC field 1; with
/// DIRECT every increment has that size and a failed increment ends the analysis;
/// otherwise a failed increment is retried with a quarter of the size (down to field 3,
/// the minimum), and after two increments that converged in at most 4 iterations the
/// size grows by 1.5 (up to field 4, the maximum). INC= on *STEP bounds the number of
/// increments.
class StepRunner final {
public:
  /// Called after every accepted increment; @p last is true for the step's final one.
  using Observer = std::function<void(const StructureSolver &solver, bool last)>;

  /// Runs @p solver to the end of its step.
  /// @param control when given, the incrementation starts from it (a restarted step; its
  ///        `next` 0: from the step's initial increment) and is kept up to date: it holds
  ///        the size and count of the next increment when @p observer is called.
  /// @throws SolidError naming the *STEP line when an increment fails under DIRECT, the
  ///         increment size falls below the minimum, or INC= increments do not reach the
  ///         end of the step.
  static void run(StructureSolver &solver, std::ostream *progress, const Observer &observer,
                  IncrementControl *control = nullptr);
};

} // namespace couplet::solid::analysis

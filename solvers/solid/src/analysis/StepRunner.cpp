// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/StepRunner.hpp"

#include "analysis/NewtonFailure.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace couplet::solid::analysis {

void StepRunner::run(StructureSolver &solver, std::ostream *progress, const Observer &observer,
                     IncrementControl *control)
{
  const model::Step &step = solver.step();
  const model::Incrementation &inc = step.incrementation;
  double dt = control != nullptr && control->next > 0.0 ? control->next : std::min(inc.initial, inc.period);
  int quick = control != nullptr && control->next > 0.0 ? control->quick : 0;
  while (!solver.finished()) {
    if (solver.state().increment >= step.maxIncrements) {
      std::ostringstream s;
      s << "the step reached INC=" << step.maxIncrements << " increments at time "
        << solver.stepTime() << " of " << inc.period
        << " without finishing; raise INC= on the *STEP line (e.g. *STEP, INC="
        << 4 * step.maxIncrements << ") or the initial increment";
      throw SolidError(step.where, s.str());
    }
    solver.preSolve(dt);
    try {
      solver.solve();
    } catch (const NewtonFailure &failure) {
      if (inc.direct) {
        throw SolidError(std::string(failure.what()) +
                         "\n(the step is DIRECT: fixed increments, no cut-back; remove DIRECT "
                         "to let the increment size adapt)");
      }
      const double smaller = 0.25 * dt;
      if (smaller < inc.minimum * (1.0 - 1e-12)) {
        std::ostringstream s;
        s << failure.what() << "\nthe increment cannot be cut below the minimum "
          << inc.minimum << " (field 3 of the data line); lower it or refine the loading";
        throw SolidError(s.str());
      }
      if (progress != nullptr) {
        *progress << "  increment did not converge; cutting dt from " << dt << " to " << smaller
                  << "\n";
      }
      dt = smaller;
      quick = 0;
      continue;
    }
    solver.postSolve();
    if (!inc.direct) {
      quick = solver.lastIterations() <= 4 ? quick + 1 : 0;
      if (quick >= 2) {
        dt = std::min(1.5 * dt, inc.maximum);
        quick = 0;
      }
    }
    if (control != nullptr) {
      *control = IncrementControl{dt, quick};
    }
    observer(solver, solver.finished());
  }
}

} // namespace couplet::solid::analysis

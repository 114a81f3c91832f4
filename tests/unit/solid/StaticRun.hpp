// SPDX-License-Identifier: LGPL-3.0-or-later
// Linear static steps for the element tests, run the way couplet-solid runs them:
// StructureSolver driven by StepRunner, each step from the state the previous one ended in.
#pragma once
#include "analysis/StepRunner.hpp"
#include "analysis/StructureSolver.hpp"
#include "fe/DofMap.hpp"
#include "model/Model.hpp"

#include <Eigen/Core>

namespace couplet::solid::testing {

struct StaticSolution {
  Eigen::VectorXd displacement;
  Eigen::VectorXd reaction; ///< at the prescribed dofs, 0 elsewhere
};

class StaticRun {
public:
  explicit StaticRun(const model::Model &model) : _model(model), _dofs(model) {}

  const fe::DofMap &dofs() const { return _dofs; }

  /// Runs steps 0..@p step and returns the state at the end of @p step.
  StaticSolution solve(std::size_t step) const
  {
    analysis::SolverState state;
    StaticSolution out;
    for (std::size_t s = 0; s <= step; ++s) {
      analysis::StructureSolver solver(_model, s, s > 0 ? &state : nullptr, nullptr);
      analysis::StepRunner::run(solver, nullptr, [](const analysis::StructureSolver &, bool) {});
      state = solver.saveState();
      if (s == step) {
        out.displacement = state.displacement;
        out.reaction = solver.reactions();
      }
    }
    return out;
  }

private:
  const model::Model &_model;
  fe::DofMap _dofs;
};

} // namespace couplet::solid::testing

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/IncrementControl.hpp"
#include "analysis/SolverState.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace couplet::solid::restart {

/// Everything a `couplet-solid` job needs to continue a *STATIC or *DYNAMIC step where an
/// earlier run wrote its restart file (RestartFile), bit for bit.
struct RestartData {
  std::size_t step = 0;                  ///< 0-based index into Model::steps
  analysis::SolverState state;           ///< after the last accepted increment
  Eigen::VectorXd stepStartDisplacement; ///< StructureSolver::stepStartDisplacement()
  /// The step as the earlier run solved it, checked against the deck on a restart:
  bool dynamic = false;   ///< *DYNAMIC (else *STATIC)
  bool nonlinear = false; ///< NLGEOM in force (this or an earlier step)
  double alpha = 0.0;     ///< HHT alpha of a *DYNAMIC step
  analysis::IncrementControl increments; ///< the standalone incrementation
  int stepIterations = 0;                ///< Newton iterations of the step so far (summary)
  /// The text outputs (file name next to the deck, bytes) when the file was written:
  /// JOB.dat, the CSV files. A restart cuts them back to these sizes.
  std::vector<std::pair<std::string, std::uint64_t>> outputs;
};

} // namespace couplet::solid::restart

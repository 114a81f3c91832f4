// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/SolverState.hpp"
#include "analysis/StructureSolver.hpp"
#include "model/Model.hpp"
#include "output/OutputManager.hpp"

#include <chrono>
#include <iosfwd>
#include <memory>
#include <string>

namespace couplet::solid::job {

/// A `couplet-solid` job: the deck read and checked, its output requests opened, and its
/// steps run in order, each starting from the state the previous one ended in.
///
/// run() is the standalone analysis (`couplet-solid JOB.inp`): *STATIC and *DYNAMIC steps
/// through StepRunner, *FREQUENCY through FrequencyAnalysis. A coupling adapter runs the
/// time steps itself through the same pieces:
///
///     auto solver = job.beginTimeStep(s);            // header line, output.beginStep
///     ... solver->preSolve(dt); solve(); postSolve(); job.writeIncrement(*solver, last);
///     job.endTimeStep(*solver);                      // keeps the state, summary line
class SolidJob final {
public:
  /// Reads JOB.inp (".inp" is appended to @p deck when missing) and checks every step's
  /// output requests. Outputs go next to the deck, named after the job.
  /// @throws SolidError naming the file and line of bad input.
  SolidJob(const std::string &deck, std::ostream &log);
  ~SolidJob();

  const model::Model &model() const { return _model; }
  const std::string &job() const { return _job; }

  /// Runs every step standalone.
  void run();

  /// A *FREQUENCY step: the lowest modes of the undeformed structure (no state change).
  void runFrequencyStep(std::size_t step);
  /// Starts the *STATIC or *DYNAMIC step @p step from the current state.
  std::unique_ptr<analysis::StructureSolver> beginTimeStep(std::size_t step);
  /// Writes the output requests of the last accepted increment of @p solver.
  void writeIncrement(const analysis::StructureSolver &solver, bool lastOfStep);
  /// Ends the step: its final state becomes the start of the next step.
  void endTimeStep(const analysis::StructureSolver &solver);

private:
  std::ostream &_log;
  std::string _job;
  model::Model _model;
  std::unique_ptr<output::OutputManager> _output;
  analysis::SolverState _state;
  bool _hasState = false;
  std::chrono::steady_clock::time_point _stepStart;
  int _stepIterations = 0;
};

} // namespace couplet::solid::job

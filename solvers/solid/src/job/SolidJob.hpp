// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/IncrementControl.hpp"
#include "analysis/SolverState.hpp"
#include "analysis/StructureSolver.hpp"
#include "model/Model.hpp"
#include "output/OutputManager.hpp"
#include "restart/ModelFingerprint.hpp"
#include "restart/RestartData.hpp"

#include <chrono>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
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
///
/// Restarts: a step with *RESTART, WRITE, FREQUENCY=N gets its state written to
/// restartPath() (restart::RestartFile) by writeIncrement() every N increments of the
/// step and at its last one. Constructed with a restart file, the job continues from it:
/// firstStep() is the step to begin with (the saved one, or the next when the file was
/// written at the end of its step), beginTimeStep(firstStep()) continues that step at the
/// saved step time and increment, and the outputs (JOB.dat, the CSV files, JOB.pvd) keep
/// what the earlier run wrote up to the restart time. An adapter loops as before, from
/// firstStep() instead of 0.
class SolidJob final {
public:
  /// Reads JOB.inp (".inp" is appended to @p deck when missing) and checks every step's
  /// output requests. Outputs go next to the deck, named after the job.
  /// @param restart continue from this restart file (an empty string: restartPath())
  /// @throws SolidError naming the file and line of bad input, or the restart file when
  ///         it cannot be read, belongs to another model or step, or is at the end of the
  ///         deck's last step.
  SolidJob(const std::string &deck, std::ostream &log, std::optional<std::string> restart = std::nullopt);
  ~SolidJob();

  const model::Model &model() const { return _model; }
  const std::string &job() const { return _job; }
  /// `<job>.restart` next to the deck: where restart files are written (and read by
  /// default).
  const std::filesystem::path &restartPath() const { return _restartPath; }
  /// How many restart files this job has written (an adapter writes its coupling state with each).
  int restartsWritten() const { return _restartsWritten; }
  /// The restart file the job continued from (empty without a restart).
  const std::filesystem::path &restartSource() const { return _restartSource; }
  /// The first step to run: 0, or where a restart continues.
  std::size_t firstStep() const { return _firstStep; }
  /// The state at the end of the last step ended (endTimeStep), or that of a restart
  /// file written at the end of its step; zero-size vectors before any.
  const analysis::SolverState &state() const { return _state; }
  /// The total time the job restarted at (nothing without a restart).
  std::optional<double> restartTime() const { return _restartTime; }
  /// Starts the analysis at total time @p t from the deck's initial conditions (at rest
  /// unless the deck says otherwise) instead of at 0: for a coupled run whose peer restarts
  /// at t, e.g. a flow computed alone up to t with the structure held. Before any step.
  /// @throws SolidError after a restart, for t < 0, or once a step has begun.
  void startAt(double t);
  /// The total time the job starts at after startAt() (nothing without).
  std::optional<double> startTime() const { return _startTime; }

  /// Runs every step standalone (from firstStep()).
  void run();

  /// A *FREQUENCY step: the lowest modes of the undeformed structure (no state change).
  void runFrequencyStep(std::size_t step);
  /// Starts the *STATIC or *DYNAMIC step @p step from the current state; after a restart,
  /// step firstStep() continues from the restart file's state mid-step.
  /// @throws SolidError when a restart is pending and @p step is not firstStep().
  std::unique_ptr<analysis::StructureSolver> beginTimeStep(std::size_t step);
  /// Writes the output requests of the last accepted increment of @p solver, and the
  /// restart file when the step's *RESTART, WRITE is due (every FREQUENCY=N increments of
  /// the step and at its last one).
  void writeIncrement(const analysis::StructureSolver &solver, bool lastOfStep);
  /// Writes the state of @p solver (its last accepted increment) to restartPath() now,
  /// with the sizes of the outputs written so far; removes the coupling history
  /// `<restartPath()>.coupling` an adapter wrote next to the file replaced.
  void writeRestart(const analysis::StructureSolver &solver);
  /// Ends the step: its final state becomes the start of the next step.
  void endTimeStep(const analysis::StructureSolver &solver);

private:
  void readRestart(const std::filesystem::path &file);

  std::ostream &_log;
  std::string _job;
  model::Model _model;
  std::unique_ptr<output::OutputManager> _output;
  analysis::SolverState _state;
  bool _hasState = false;
  std::chrono::steady_clock::time_point _stepStart;
  int _stepIterations = 0;
  restart::ModelFingerprint _fingerprint;
  std::filesystem::path _restartPath;
  std::size_t _firstStep = 0;
  std::optional<double> _restartTime;
  std::optional<double> _startTime;
  bool _begun = false; ///< a step has begun (startAt() is too late)
  std::optional<restart::RestartData> _resume; ///< until beginTimeStep(firstStep())
  analysis::IncrementControl _increments;     ///< run(): StepRunner's incrementation
  std::optional<std::string> _lastRestart;     ///< "t = ..., step K, increment I" of the last file
  int _restartsWritten = 0;
  std::filesystem::path _restartSource;
};

} // namespace couplet::solid::job

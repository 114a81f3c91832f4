// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "config/CaseConfig.hpp"
#include "flow/PimpleSolver.hpp"
#include "output/FluidResultSeries.hpp"
#include "output/ForcesCsvWriter.hpp"

#include "mesh/MeshFingerprint.hpp"

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace couplet::fluid::run {

/// A `couplet-fluid` case: the solver built from the case file, its outputs (forces per
/// group every step, VTU/PVD at the case's interval and at the end) and the progress log.
/// step() is one time step through the solver's hooks plus output; run() the whole time
/// loop from the case's start to its end. A coupling adapter drives the solver's hooks
/// itself and calls writeOutput() after each completed window.
///
/// Restarts: the whole state goes to restartPath() (`<output directory>/<case>.restart`,
/// output::FlowStateFile) every `output.restart-interval` simulated seconds and at the end
/// of run(). Constructed with a restart file, the run continues from its state: the force
/// histories and the VTU series of the earlier run are kept up to the restart time, and
/// the case file may change what does not change the mesh (end time, step, schemes,
/// solvers, output; the same mesh file is required).
class FluidRun final {
public:
  /// Reads the case file and its mesh, checks them against each other, builds the solver
  /// and opens the outputs. @p log gets the progress lines. @p restart: continue from this
  /// restart file (an empty string: from restartPath()).
  /// @throws FluidError naming the file, line and key of bad input, or the restart file
  ///         and what is wrong with it.
  FluidRun(const std::string &caseFile, std::ostream &log, std::optional<std::string> restart = std::nullopt);
  ~FluidRun();

  flow::PimpleSolver &solver() { return *_solver; }
  const config::CaseConfig &config() const { return _config; }

  /// Runs from the start time to the end time; returns the number of steps.
  int run();
  /// Ends run() at @p t instead of the case's time.end (`--end-time`), e.g. to compute a
  /// flow alone up to t and couple from its restart file there.
  /// @throws FluidError unless the current time < t <= time.end.
  void setEndTime(double t);
  /// The time run() ends at: time.end, or setEndTime()'s.
  double endTime() const { return _end; }
  /// One time step of size dt (solver hooks, then writeOutput and the progress line).
  /// @p output false: only the hooks and the progress line (a coupling adapter writes
  /// the output and the restart files once a window is accepted).
  void step(double dt, bool output = true);
  /// Forces of every group at the current time (once per time); the VTU frame when its
  /// interval is due, or when @p final (the end of the run) and not yet written.
  void writeOutput(bool final = false);
  /// The summary of the run so far (steps, wall time, time per step).
  void printSummary();
  /// Writes the solver's state to restartPath() (replacing the last one, and removing the
  /// coupling history `<restartPath()>.coupling` that an adapter wrote next to that one).
  void writeRestart();
  /// writeRestart() when `output.restart-interval` says one is due at the current time.
  void writeRestartIfDue();
  /// The time of the last restart file written (or read), or -1e300 before any.
  double lastRestartTime() const { return _lastRestartTime; }
  /// How many restart files this run has written (an adapter writes its coupling state with each).
  int restartsWritten() const { return _restartsWritten; }
  /// The restart file the run continued from (empty without a restart).
  const std::filesystem::path &restartSource() const { return _restartSource; }
  /// True when the run continues from a restart file.
  bool restarted() const { return _restarted; }
  /// `<output directory>/<case>.restart`
  const std::filesystem::path &restartPath() const { return _restartPath; }

private:
  void progress();

  config::CaseConfig _config;
  std::ostream &_log;
  std::unique_ptr<flow::PimpleSolver> _solver;
  std::unique_ptr<output::FluidResultSeries> _series;
  std::vector<std::pair<std::vector<std::string>, std::unique_ptr<output::ForcesCsvWriter>>> _forces;
  mesh::MeshFingerprint _fingerprint;
  std::filesystem::path _restartPath;
  double _nextVtu = 0.0, _nextRestart = 0.0;
  double _lastRestartTime = -1e300;
  int _restartsWritten = 0;
  std::filesystem::path _restartSource;
  bool _restarted = false;
  double _end = 0.0;
  double _lastForceTime = -1e300, _lastVtuTime = -1e300;
  int _steps = 0;
  double _wallSeconds = 0.0, _motionSeconds = 0.0;
  int _pressureIterations = 0;
};

} // namespace couplet::fluid::run

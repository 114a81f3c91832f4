// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <couplet/Participant.hpp>

#include <string>

namespace couplet::adapter {

/// What the coupling loop (CouplingLoop) needs of a solver: the thin part of an adapter,
/// written once per solver against its hooks.
class CoupledSolver {
public:
  virtual ~CoupledSolver() = default;
  /// The solver's own time step; the loop takes min(this, what the coupling allows).
  virtual double timeStep() const = 0;
  /// The solver's current time (for messages, and the start of a restarted run).
  virtual double time() const = 0;
  /// True when the solver continues an earlier run from its restart state: the coupling
  /// then starts at time() (Participant::setStartTime).
  virtual bool restarted() const = 0;
  /// True when the solver starts from its initial conditions later than t = 0 (--start-time):
  /// the coupling starts at time() too. Solvers without it refuse --start-time.
  virtual bool startsLater() const { return false; }
  /// Where the solver writes its restart files (empty: it has none). The loop writes the
  /// coupling history next to it, as `<file>.coupling` (Participant::writeCouplingState),
  /// whenever restartsWritten() grows.
  virtual std::string restartFile() const { return {}; }
  /// How many restart files the solver has written so far.
  virtual int restartsWritten() const { return 0; }
  /// The restart file a restarted solver continued from: the loop continues the coupling
  /// history of `<file>.coupling` when it is there (Participant::readCouplingState).
  virtual std::string restartSource() const { return {}; }
  /// Registers the interface meshes (before initialize()).
  virtual void defineMeshes(Participant &participant) = 0;
  /// Writes the write-data of the current state (after a step, or as initial data).
  virtual void writeData(Participant &participant) = 0;
  /// Reads the read-data at @p relativeTime into the solver (before the step).
  virtual void readData(const Participant &participant, double relativeTime) = 0;
  virtual void saveCheckpoint() = 0;
  virtual void restoreCheckpoint() = 0;
  /// One solver step of size @p dt through its hooks.
  virtual void step(double dt) = 0;
  /// The window converged: write the solver's output of the current state.
  virtual void windowComplete() = 0;
  /// The coupling ended: final output and the solver's summary.
  virtual void finish() = 0;
};

} // namespace couplet::adapter

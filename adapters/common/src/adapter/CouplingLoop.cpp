// SPDX-License-Identifier: LGPL-3.0-or-later
#include "adapter/CouplingLoop.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>

namespace couplet::adapter {

namespace {

using Clock = std::chrono::steady_clock;

/// Adds the wall time of a scope to a total.
class Stopwatch {
public:
  explicit Stopwatch(double &total) : _total(total), _start(Clock::now()) {}
  ~Stopwatch() { _total += std::chrono::duration<double>(Clock::now() - _start).count(); }
  Stopwatch(const Stopwatch &) = delete;
  Stopwatch &operator=(const Stopwatch &) = delete;

private:
  double &_total;
  Clock::time_point _start;
};

/// Writes the coupling history next to each restart file the solver wrote since the last call.
void writeCouplingStateIfDue(const CoupledSolver &solver, const Participant &participant, int &written)
{
  if (solver.restartsWritten() == written || solver.restartFile().empty())
    return;
  participant.writeCouplingState(solver.restartFile() + ".coupling");
  written = solver.restartsWritten();
}

std::string line(const char *fmt, double a, double b = 0.0, double c = 0.0)
{
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

} // namespace

int CouplingLoop::run(const AdapterConfig &config, CoupledSolver &solver, std::ostream &log)
{
  const auto start = Clock::now();
  double solve = 0.0, data = 0.0, coupling = 0.0;
  log << "adapter: participant " << config.participant << ", coupling configuration " << config.couplingConfig
      << "\n";
  Participant participant(config.participant, config.couplingConfig, 0, 1);
  if (solver.restarted() || solver.startsLater()) {
    participant.setStartTime(solver.time());
    log << "adapter: the coupling " << (solver.restarted() ? "continues" : "starts") << " at t = " << solver.time()
        << (solver.restarted() ? " (restart)\n" : " (from the initial conditions, --start-time)\n");
  }
  if (solver.restarted() && !solver.restartSource().empty()) {
    const std::string history = solver.restartSource() + ".coupling";
    if (std::filesystem::exists(history)) {
      participant.readCouplingState(history);
      log << "adapter: the coupling history continues from " << history << "\n";
    } else {
      log << "adapter: no coupling history " << history << " (a restart file of an older Couplet): the first "
          << "window starts from the restart state as it is, the acceleration without columns\n";
    }
  }
  int statesWritten = solver.restartsWritten();
  {
    Stopwatch w(data);
    solver.defineMeshes(participant);
    if (participant.requiresInitialData())
      solver.writeData(participant);
  }
  {
    Stopwatch w(coupling);
    participant.initialize();
  }
  int windows = 0, iterations = 0, steps = 0, totalIterations = 0, maxIterations = 0;
  double windowStart = std::chrono::duration<double>(Clock::now() - start).count();
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) {
      Stopwatch w(data);
      solver.saveCheckpoint();
    }
    const double dt = std::min(solver.timeStep(), participant.getMaxTimeStepSize());
    {
      Stopwatch w(data);
      solver.readData(participant, dt);
    }
    {
      Stopwatch w(solve);
      solver.step(dt);
      ++steps;
    }
    {
      Stopwatch w(data);
      solver.writeData(participant);
    }
    {
      Stopwatch w(coupling);
      participant.advance(dt);
    }
    const bool repeat = participant.requiresReadingCheckpoint();
    const bool complete = participant.isTimeWindowComplete();
    if (repeat || complete)
      ++iterations; // the window's end was reached once more
    if (repeat) {
      Stopwatch w(data);
      solver.restoreCheckpoint();
      continue;
    }
    if (!complete)
      continue;
    ++windows;
    totalIterations += iterations;
    maxIterations = std::max(maxIterations, iterations);
    {
      Stopwatch w(solve);
      solver.windowComplete();
    }
    {
      Stopwatch w(coupling);
      writeCouplingStateIfDue(solver, participant, statesWritten);
    }
    const double now = std::chrono::duration<double>(Clock::now() - start).count();
    log << "adapter: window " << windows << line("  t %.6g  iterations %.0f  %.3f s", solver.time(), iterations,
                                                 now - windowStart)
        << "\n";
    log.flush();
    windowStart = now;
    iterations = 0;
  }
  {
    Stopwatch w(solve);
    solver.finish();
  }
  {
    Stopwatch w(coupling);
    writeCouplingStateIfDue(solver, participant, statesWritten);
    participant.finalize();
  }
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  log << "adapter: " << windows << " windows, " << steps << " solver steps"
      << line(", %.2f iterations per window on average (max %.0f)", windows ? double(totalIterations) / windows : 0.0,
              maxIterations)
      << "\n";
  const TimeBreakdown library = participant.timeBreakdown();
  const double other = std::max(0.0, coupling - library.mapping - library.communication - library.acceleration);
  auto row = [&](const char *name, double seconds, const char *note = "") {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "  %-30s %10.2f  %5.1f %%%s\n", name, seconds, 100.0 * seconds / total, note);
    log << buffer;
  };
  log << "time breakdown (" << config.participant << ", wall seconds)\n";
  row("solver", solve);
  row("adapter data", data, "  (interface values, checkpoints)");
  row("mapping", library.mapping);
  row("communication", library.communication, "  (including waiting for the other participant)");
  row("convergence and acceleration", library.acceleration);
  row("coupling library, other", other);
  row("total", total);
  return windows;
}

} // namespace couplet::adapter

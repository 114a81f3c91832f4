// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "acceleration/Acceleration.hpp"
#include "coupling/ConvergenceMeasure.hpp"
#include "util/TableWriter.hpp"

#include <memory>
#include <string>
#include <vector>

namespace couplet::coupling {

/// couplet-<participant>-iterations.log (both participants of an implicit scheme) and
/// couplet-<participant>-convergence.log (the participant that measures convergence),
/// with preCICE's columns.
class IterationLogs {
public:
  /// @param measures     empty on the participant that does not measure convergence
  /// @param firstWindow  the first window of this run: after a restart (> 1) the logs of
  ///                     the earlier run keep their rows of the windows before it
  IterationLogs(const std::string &directory, const std::string &participant,
                const std::vector<const ConvergenceMeasure *> &measures, bool withAcceleration, int firstWindow = 1);

  /// The total iterations up to the first window, as the earlier run's log has it (0
  /// without a restart or a log).
  int totalIterationsBefore() const;

  void writeIteration(int window, int iteration);
  void writeWindow(int window, int totalIterations, int iterations, bool converged,
                   const acceleration::Statistics &statistics);

private:
  std::vector<const ConvergenceMeasure *> _measures;
  bool _withAcceleration;
  std::unique_ptr<util::TableWriter> _iterations;
  std::unique_ptr<util::TableWriter> _convergence;
};

} // namespace couplet::coupling

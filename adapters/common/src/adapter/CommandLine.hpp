// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace couplet::adapter {

/// `SOLVER INPUT --adapter ADAPTER.yml [--config COUPLING.xml] [--restart [FILE] | --start-time T]`:
/// the coupled form of a solver's command line. --restart continues a coupled run from the
/// solver's restart file (FILE, or the solver's default one); --start-time starts the
/// solver from its initial conditions at time T (for a peer that restarts at T, e.g. a
/// flow computed alone up to T), where the solver supports it.
struct CommandLine {
  std::string input;
  std::string adapterFile;
  std::optional<std::string> couplingConfig;
  /// --restart: the restart file, empty for the solver's default one.
  std::optional<std::string> restart;
  /// --start-time T: start from the initial conditions at time T (>= 0).
  std::optional<double> startTime;

  /// The coupled command line in @p args (without the program name), or nothing when
  /// @p args has no --adapter (the solver runs standalone).
  /// @throws AdapterError for --adapter or --config without a file, --restart or
  ///         --start-time twice, both of them, --start-time without a time >= 0, or
  ///         anything else after them.
  static std::optional<CommandLine> parse(const std::vector<std::string> &args);
};

} // namespace couplet::adapter

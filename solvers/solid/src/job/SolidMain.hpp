// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace couplet::solid::job {

/// The help text of couplet-solid.
const char *usage();
/// Runs @p body; a SolidError or another exception becomes "couplet-solid: error: ..." on
/// stderr and exit code 1 (0 when the body returns).
int runGuarded(const std::function<void()> &body);
/// Takes `--restart [FILE]` out of @p args (the command line without the program name)
/// and returns FILE, an empty string for a bare `--restart` (the job's <job>.restart), or
/// nothing when @p args has no --restart. FILE is the argument after --restart unless
/// that starts with "--". For the standalone and the coupled command line alike
/// (SolidJob's restart parameter takes the result).
/// @throws SolidError when --restart is given twice.
std::optional<std::string> takeRestartOption(std::vector<std::string> &args);
/// `couplet-solid JOB[.inp] [--restart [FILE]]`: every step of the deck, standalone (from
/// the restart file's state with --restart). @p args without the program name; a wrong
/// command line prints the usage on stderr. Returns the exit code.
int standalone(const std::vector<std::string> &args);

} // namespace couplet::solid::job

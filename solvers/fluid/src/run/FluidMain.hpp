// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace couplet::fluid::run {

/// The help text of couplet-fluid.
const char *usage();
/// Runs @p body; a FluidError or another exception becomes "couplet-fluid: error: ..." on
/// stderr and exit code 1 (0 when the body returns).
int runGuarded(const std::function<void()> &body);
/// `couplet-fluid CASE.yml [--restart [FILE]]`, standalone: @p args without the program
/// name. Returns the exit code (usage errors: 1, with the usage on stderr).
int standalone(const std::vector<std::string> &args);

} // namespace couplet::fluid::run

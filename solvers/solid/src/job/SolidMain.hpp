// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <functional>
#include <string>

namespace couplet::solid::job {

/// The help text of couplet-solid.
const char *usage();
/// Runs @p body; a SolidError or another exception becomes "couplet-solid: error: ..." on
/// stderr and exit code 1 (0 when the body returns).
int runGuarded(const std::function<void()> &body);
/// `couplet-solid JOB.inp`: every step of the deck, standalone. Returns the exit code.
int standalone(const std::string &deck);

} // namespace couplet::solid::job

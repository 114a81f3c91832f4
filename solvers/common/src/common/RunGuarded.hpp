// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <functional>

namespace couplet::common {

/// The exit code of a solver's command line around @p body: 0 when it returns; when it
/// throws, "<program>: error: <what>" on stderr (after flushing stdout, so the message
/// comes after the progress it ends) and 1. Every solver error type is a std::exception
/// whose message names the input and the fix.
int runGuarded(const char *program, const std::function<void()> &body);

} // namespace couplet::common

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <stdexcept>
#include <string>

namespace couplet::adapter {

/// Bad adapter input or a mismatch between the adapter file, the solver's input and the
/// coupling configuration. The message names the file (and line) and says how to fix it.
class AdapterError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace couplet::adapter

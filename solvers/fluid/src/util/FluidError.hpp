// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <stdexcept>
#include <string>

namespace couplet::fluid {

/// Where a piece of input came from, for messages: "case.yml:12" or "polyMesh/faces:40".
struct SourceLine {
  std::string file;
  int line = 0;
  std::string str() const { return file + ":" + std::to_string(line); }
};

/// The one exception type of the fluid solver for user-facing errors (bad input, a mesh
/// that is not valid, a solver that diverges). The message names the input (file:line
/// and key where there is one) and how to fix it.
class FluidError : public std::runtime_error {
public:
  explicit FluidError(const std::string &message) : std::runtime_error(message) {}
  /// "file:line: message"
  FluidError(const SourceLine &where, const std::string &message)
      : std::runtime_error(where.str() + ": " + message)
  {
  }
};

} // namespace couplet::fluid

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <optional>
#include <string>

namespace couplet::solid::output {

/// The nodal output variables of *NODE PRINT and *NODE FILE.
enum class NodalVariable {
  U, ///< displacement
  V, ///< velocity (*DYNAMIC steps only)
  RF ///< reaction force
};

/// "U", "V", "RF".
std::string nodalVariableName(NodalVariable variable);
/// The variable called @p upperName, or std::nullopt.
std::optional<NodalVariable> parseNodalVariable(const std::string &upperName);

} // namespace couplet::solid::output

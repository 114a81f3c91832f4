// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/NodalVariable.hpp"

namespace couplet::solid::output {

std::string nodalVariableName(NodalVariable variable)
{
  switch (variable) {
  case NodalVariable::U: return "U";
  case NodalVariable::V: return "V";
  case NodalVariable::RF: return "RF";
  }
  return "?";
}

std::optional<NodalVariable> parseNodalVariable(const std::string &upperName)
{
  if (upperName == "U") return NodalVariable::U;
  if (upperName == "V") return NodalVariable::V;
  if (upperName == "RF") return NodalVariable::RF;
  return std::nullopt;
}

} // namespace couplet::solid::output

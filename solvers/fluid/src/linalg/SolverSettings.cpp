// SPDX-License-Identifier: LGPL-3.0-or-later
#include "linalg/SolverSettings.hpp"

namespace couplet::fluid::linalg {

std::string methodName(SolverSettings::Method method)
{
  switch (method) {
  case SolverSettings::Method::Pcg:
    return "pcg";
  case SolverSettings::Method::BiCgStab:
    return "bicgstab";
  }
  return "unknown";
}

std::string preconditionerName(SolverSettings::Preconditioner preconditioner)
{
  switch (preconditioner) {
  case SolverSettings::Preconditioner::None:
    return "none";
  case SolverSettings::Preconditioner::Jacobi:
    return "jacobi";
  case SolverSettings::Preconditioner::Dic:
    return "dic";
  case SolverSettings::Preconditioner::Dilu:
    return "dilu";
  case SolverSettings::Preconditioner::Amg:
    return "amg";
  case SolverSettings::Preconditioner::Cholesky:
    return "cholesky";
  }
  return "unknown";
}

} // namespace couplet::fluid::linalg

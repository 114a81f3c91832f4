// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fv/SolverFactory.hpp"

namespace couplet::fluid::fv {

std::unique_ptr<linalg::LinearSolver> makeSolver(const config::LinearSolverConfig &config, const std::string &name)
{
  using M = config::LinearSolverConfig::Method;
  using P = config::LinearSolverConfig::Preconditioner;
  linalg::SolverSettings s;
  s.method = config.method == M::Pcg ? linalg::SolverSettings::Method::Pcg : linalg::SolverSettings::Method::BiCgStab;
  switch (config.preconditioner) {
  case P::None:
    s.preconditioner = linalg::SolverSettings::Preconditioner::None;
    break;
  case P::Jacobi:
    s.preconditioner = linalg::SolverSettings::Preconditioner::Jacobi;
    break;
  case P::Dic:
    s.preconditioner = linalg::SolverSettings::Preconditioner::Dic;
    break;
  case P::Dilu:
    s.preconditioner = linalg::SolverSettings::Preconditioner::Dilu;
    break;
  case P::Amg:
    s.preconditioner = linalg::SolverSettings::Preconditioner::Amg;
    break;
  case P::Cholesky:
    s.preconditioner = linalg::SolverSettings::Preconditioner::Cholesky;
    break;
  }
  s.tolerance = config.tolerance;
  s.relativeTolerance = config.relativeTolerance;
  s.maxIterations = config.maxIterations;
  return linalg::makeLinearSolver(s, name);
}

} // namespace couplet::fluid::fv

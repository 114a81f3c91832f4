// SPDX-License-Identifier: LGPL-3.0-or-later
#include "linalg/LinearSolver.hpp"

#include "linalg/AmgPreconditioner.hpp"
#include "linalg/BiCgStabSolver.hpp"
#include "linalg/CholeskyPreconditioner.hpp"
#include "linalg/DicPreconditioner.hpp"
#include "linalg/DiluPreconditioner.hpp"
#include "linalg/JacobiPreconditioner.hpp"
#include "linalg/NoPreconditioner.hpp"
#include "linalg/PcgSolver.hpp"
#include "util/FluidError.hpp"

#include <cmath>

namespace couplet::fluid::linalg {

namespace {

void checkSettings(const SolverSettings &s, const std::string &field)
{
  const std::string where = "field " + field + ": ";
  if (!(s.tolerance >= 0.0) || !std::isfinite(s.tolerance)) {
    throw FluidError(where + "tolerance " + std::to_string(s.tolerance) +
                     " must be a number >= 0 (OpenFOAM-normalised residual, e.g. 1e-6)");
  }
  if (!(s.relativeTolerance >= 0.0 && s.relativeTolerance < 1.0)) {
    throw FluidError(where + "relative tolerance " + std::to_string(s.relativeTolerance) +
                     " must be in [0, 1) (0 switches it off; e.g. 0.01)");
  }
  if (s.maxIterations < 0 || s.minIterations < 0 || s.minIterations > s.maxIterations) {
    throw FluidError(where + "minIterations " + std::to_string(s.minIterations) +
                     " and maxIterations " + std::to_string(s.maxIterations) +
                     " must satisfy 0 <= minIterations <= maxIterations (e.g. 0 and 1000)");
  }
}

std::unique_ptr<Preconditioner> makePreconditioner(const SolverSettings &s,
                                                   const std::string &field)
{
  using P = SolverSettings::Preconditioner;
  switch (s.preconditioner) {
  case P::None:
    return std::make_unique<NoPreconditioner>();
  case P::Jacobi:
    return std::make_unique<JacobiPreconditioner>(field);
  case P::Dic:
    return std::make_unique<DicPreconditioner>(field);
  case P::Dilu:
    if (s.method == SolverSettings::Method::Pcg) {
      throw FluidError("field " + field +
                       ": PCG takes preconditioner none, jacobi, dic or amg (DILU is for "
                       "asymmetric matrices); use preconditioner dic, or method bicgstab");
    }
    return std::make_unique<DiluPreconditioner>(field);
  case P::Amg:
    return std::make_unique<AmgPreconditioner>(field, s.amg);
  case P::Cholesky:
    if (s.method != SolverSettings::Method::Pcg)
      throw FluidError("field " + field + ": the cholesky preconditioner goes with method pcg (symmetric "
                                          "matrices); use preconditioner dilu or amg with bicgstab");
    return std::make_unique<CholeskyPreconditioner>(field);
  }
  throw FluidError("field " + field + ": unknown preconditioner; use none, jacobi, dic, "
                                      "dilu or amg");
}

} // namespace

std::unique_ptr<LinearSolver> makeLinearSolver(const SolverSettings &settings,
                                               const std::string &fieldName)
{
  checkSettings(settings, fieldName);
  std::unique_ptr<Preconditioner> preconditioner = makePreconditioner(settings, fieldName);
  switch (settings.method) {
  case SolverSettings::Method::Pcg:
    return std::make_unique<PcgSolver>(settings, fieldName, std::move(preconditioner));
  case SolverSettings::Method::BiCgStab:
    return std::make_unique<BiCgStabSolver>(settings, fieldName, std::move(preconditioner));
  }
  throw FluidError("field " + fieldName + ": unknown method; use pcg or bicgstab");
}

} // namespace couplet::fluid::linalg

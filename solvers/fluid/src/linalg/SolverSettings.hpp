// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "linalg/AmgSettings.hpp"

#include <string>

namespace couplet::fluid::linalg {

/// How one field's linear systems are solved, with the meaning of OpenFOAM's fvSolution
/// entries (tolerance, relTol, maxIter, minIter; residuals normalised as OpenFOAM does).
struct SolverSettings {
  enum class Method {
    Pcg,     ///< preconditioned conjugate gradients (symmetric matrices only)
    BiCgStab ///< preconditioned bi-conjugate gradients stabilised (any matrix)
  };
  enum class Preconditioner {
    None,   ///< identity
    Jacobi, ///< diagonal
    Dic,    ///< diagonal incomplete Cholesky (symmetric matrices)
    Dilu,   ///< diagonal incomplete LU (BiCGStab)
    Amg,    ///< one aggregation-AMG cycle (AmgPreconditioner)
    Cholesky ///< exact sparse LDL^T (CholeskyPreconditioner): PCG in one iteration
  };
  Method method = Method::Pcg;
  Preconditioner preconditioner = Preconditioner::Dic;
  /// Converged when the normalised residual is below this ...
  double tolerance = 1e-6;
  /// ... or below relativeTolerance times the initial residual (0: off).
  double relativeTolerance = 0.0;
  int maxIterations = 1000;
  int minIterations = 0;
  /// Used with Preconditioner::Amg only.
  AmgSettings amg;
};

/// What a solve did; residuals are OpenFOAM-normalised (see LinearSolver).
struct SolverPerformance {
  double initialResidual = 0;
  double finalResidual = 0;
  int iterations = 0;
  bool converged = false;
};

/// "pcg", "bicgstab": the names used in messages (and in case files).
std::string methodName(SolverSettings::Method method);
/// "none", "jacobi", "dic", "dilu", "amg", "cholesky".
std::string preconditionerName(SolverSettings::Preconditioner preconditioner);

} // namespace couplet::fluid::linalg

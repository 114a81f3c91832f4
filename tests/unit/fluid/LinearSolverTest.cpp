// SPDX-License-Identifier: LGPL-3.0-or-later
// Every method / preconditioner combination against an Eigen sparse direct solution, on a
// 3D grid Laplacian, a random SPD matrix and (BiCGStab) an asymmetric convection-diffusion
// matrix; the reported residual checked against an independent computation.
#include "LinalgTestSupport.hpp"

#include "linalg/LinearSolver.hpp"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <cmath>
#include <tuple>

namespace couplet::fluid::linalg {
namespace {

using Method = SolverSettings::Method;
using Prec = SolverSettings::Preconditioner;

enum class Problem { Laplacian3d, RandomSpd, ConvectionDiffusion };

std::string problemName(Problem p)
{
  switch (p) {
  case Problem::Laplacian3d:
    return "Laplacian3d";
  case Problem::RandomSpd:
    return "RandomSpd";
  case Problem::ConvectionDiffusion:
    return "ConvectionDiffusion";
  }
  return "?";
}

LduMatrix makeProblem(Problem p)
{
  switch (p) {
  case Problem::Laplacian3d:
    return testing::gridLaplacian(14, 12, 10);
  case Problem::RandomSpd:
    return testing::randomSpd(600, 8, 11);
  case Problem::ConvectionDiffusion:
    return testing::convectionDiffusion(40, 35, 200.0);
  }
  return testing::gridLaplacian(2, 2);
}

/// The reference solution by Eigen's sparse LU.
Eigen::VectorXd directSolution(const LduMatrix &A, const std::vector<double> &b)
{
  const Eigen::SparseMatrix<double> S = testing::toEigen(A);
  const Eigen::Map<const Eigen::VectorXd> bv(b.data(), A.size());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(S);
  return lu.solve(bv);
}

/// OpenFOAM's normalised residual computed from scratch with dense Eigen arithmetic.
double referenceResidual(const LduMatrix &A, const std::vector<double> &x0,
                         const std::vector<double> &x, const std::vector<double> &b)
{
  const Eigen::SparseMatrix<double> S = testing::toEigen(A);
  const int n = A.size();
  const Eigen::Map<const Eigen::VectorXd> x0v(x0.data(), n), xv(x.data(), n), bv(b.data(), n);
  const Eigen::VectorXd pA = S * Eigen::VectorXd::Constant(n, x0v.mean());
  const double normFactor =
      (S * x0v - pA).cwiseAbs().sum() + (bv - pA).cwiseAbs().sum() + 1e-20;
  return (bv - S * xv).cwiseAbs().sum() / normFactor;
}

using Combination = std::tuple<Method, Prec, Problem>;

class EveryCombination : public ::testing::TestWithParam<Combination> {};

TEST_P(EveryCombination, MatchesTheDirectSolution)
{
  const auto [method, prec, problem] = GetParam();
  const LduMatrix A = makeProblem(problem);
  const std::vector<double> b = testing::testSource(A.size());
  SolverSettings settings;
  settings.method = method;
  settings.preconditioner = prec;
  settings.tolerance = 1e-10;
  settings.maxIterations = 5000;
  std::unique_ptr<LinearSolver> solver = makeLinearSolver(settings, "T");
  solver->setMatrix(A);
  const std::vector<double> x0(static_cast<std::size_t>(A.size()), 0.25);
  std::vector<double> x = x0;
  const SolverPerformance perf = solver->solve(x, b);
  EXPECT_TRUE(perf.converged);
  EXPECT_GT(perf.iterations, 0);
  EXPECT_LT(perf.finalResidual, settings.tolerance);
  EXPECT_NEAR(perf.initialResidual, referenceResidual(A, x0, x0, b),
              1e-12 * perf.initialResidual);
  // The reported residual is the true one (not just the recurrence), to round-off.
  EXPECT_NEAR(perf.finalResidual, referenceResidual(A, x0, x, b), 1e-11);
  const Eigen::VectorXd exact = directSolution(A, b);
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), A.size());
  EXPECT_LT((xv - exact).cwiseAbs().maxCoeff(), 1e-7 * exact.cwiseAbs().maxCoeff())
      << "iterations " << perf.iterations;
}

std::string combinationName(const ::testing::TestParamInfo<Combination> &info)
{
  const auto [method, prec, problem] = info.param;
  return methodName(method) + "_" + preconditionerName(prec) + "_" + problemName(problem);
}

INSTANTIATE_TEST_SUITE_P(
    Pcg, EveryCombination,
    ::testing::Combine(::testing::Values(Method::Pcg),
                       ::testing::Values(Prec::None, Prec::Jacobi, Prec::Dic, Prec::Amg, Prec::Cholesky),
                       ::testing::Values(Problem::Laplacian3d, Problem::RandomSpd)),
    combinationName);

INSTANTIATE_TEST_SUITE_P(
    BiCgStabSymmetric, EveryCombination,
    ::testing::Combine(::testing::Values(Method::BiCgStab),
                       ::testing::Values(Prec::None, Prec::Jacobi, Prec::Dic, Prec::Dilu,
                                         Prec::Amg),
                       ::testing::Values(Problem::Laplacian3d, Problem::RandomSpd)),
    combinationName);

INSTANTIATE_TEST_SUITE_P(
    BiCgStabAsymmetric, EveryCombination,
    ::testing::Combine(::testing::Values(Method::BiCgStab),
                       ::testing::Values(Prec::None, Prec::Jacobi, Prec::Dilu, Prec::Amg),
                       ::testing::Values(Problem::ConvectionDiffusion)),
    combinationName);

} // namespace
} // namespace couplet::fluid::linalg

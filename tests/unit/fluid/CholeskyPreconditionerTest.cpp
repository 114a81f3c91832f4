// SPDX-License-Identifier: LGPL-3.0-or-later
// The cholesky preconditioner: exact (PCG in one iteration), factorised again only when the
// matrix values change, and refused where it cannot work (asymmetric or indefinite
// matrices, BiCGStab).
#include "LinalgTestSupport.hpp"

#include "linalg/CholeskyPreconditioner.hpp"
#include "linalg/LinearSolver.hpp"
#include "util/FluidError.hpp"

#include <gtest/gtest.h>

namespace couplet::fluid::linalg {
namespace {

SolverSettings pcgCholesky()
{
  SolverSettings s;
  s.method = SolverSettings::Method::Pcg;
  s.preconditioner = SolverSettings::Preconditioner::Cholesky;
  s.tolerance = 1e-12;
  return s;
}

TEST(CholeskyPreconditioner, PcgConvergesInOneIteration)
{
  const LduMatrix A = testing::gridLaplacian(14, 12, 10);
  auto solver = makeLinearSolver(pcgCholesky(), "cellDisplacement");
  solver->setMatrix(A);
  std::vector<double> b(static_cast<std::size_t>(A.size())), x(b.size(), 0.0);
  for (std::size_t i = 0; i < b.size(); ++i)
    b[i] = std::sin(0.1 * static_cast<double>(i));
  const SolverPerformance perf = solver->solve(x, b);
  EXPECT_TRUE(perf.converged);
  EXPECT_LE(perf.iterations, 1);
  EXPECT_LT(perf.finalResidual, 1e-12);
}

TEST(CholeskyPreconditioner, EqualValuesAreNotFactorisedAgain)
{
  LduMatrix A = testing::gridLaplacian(6, 5, 4);
  CholeskyPreconditioner c("p");
  c.setMatrix(A);
  c.setMatrix(A);
  EXPECT_EQ(c.factorisations(), 1);
  const LduMatrix copy = A; // same addressing, same values
  c.setMatrix(copy);
  EXPECT_EQ(c.factorisations(), 1);
  A.diag()[3] *= 1.5;
  c.setMatrix(A);
  EXPECT_EQ(c.factorisations(), 2);
  // The new factor is that of the new values: z = A^-1 r, so A z = r.
  std::vector<double> r(static_cast<std::size_t>(A.size()), 1.0), z(r.size()), Az(r.size());
  c.precondition(r, z);
  A.multiply(z, Az);
  for (std::size_t i = 0; i < r.size(); ++i)
    EXPECT_NEAR(Az[i], r[i], 1e-10);
}

TEST(CholeskyPreconditioner, RefusesAnAsymmetricMatrix)
{
  const LduMatrix A = testing::convectionDiffusion(10, 8, 50.0);
  CholeskyPreconditioner c("U");
  try {
    c.setMatrix(A);
    FAIL() << "an asymmetric matrix was accepted";
  } catch (const FluidError &e) {
    EXPECT_NE(std::string(e.what()).find("symmetric matrix for field U"), std::string::npos) << e.what();
  }
}

TEST(CholeskyPreconditioner, RefusesAnIndefiniteMatrix)
{
  LduMatrix A = testing::gridLaplacian(5, 4, 3);
  for (double &d : A.diag())
    d = -d;
  CholeskyPreconditioner c("p");
  try {
    c.setMatrix(A);
    FAIL() << "an indefinite matrix was accepted";
  } catch (const FluidError &e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
}

TEST(CholeskyPreconditioner, GoesWithPcgOnly)
{
  SolverSettings s = pcgCholesky();
  s.method = SolverSettings::Method::BiCgStab;
  EXPECT_THROW(makeLinearSolver(s, "U"), FluidError);
}

} // namespace
} // namespace couplet::fluid::linalg

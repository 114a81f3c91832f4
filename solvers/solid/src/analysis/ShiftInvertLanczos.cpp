// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/ShiftInvertLanczos.hpp"

#include "analysis/MassOperator.hpp"
#include "analysis/ShiftInvertOperator.hpp"

#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>

namespace couplet::solid::analysis {
namespace {

constexpr double kTolerance = 1.0e-10; // Spectra's relative tolerance on the Ritz values
constexpr int kMaxRestarts = 1000;     // as ccx (mxiter = 1000)
constexpr double kShift = 1.0e-6;      // sigma = -kShift s for a singular K
constexpr double kZero = 1.0e-10;      // |lambda| < kZero s is round-off: a singular K
constexpr double kRegularisation = 1.0e-12;

/// s = min_i K_ii / M_ii over the dofs with both positive: the Rayleigh quotient of a unit
/// vector, an upper bound of the lowest eigenvalue on the scale of the mesh.
double diagonalScale(const fe::SparseSystem &K, const fe::SparseSystem &M)
{
  const Eigen::VectorXd k = K.matrix().diagonal();
  const Eigen::VectorXd m = M.matrix().diagonal();
  double scale = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < k.size(); ++i) {
    if (k(i) > 0.0 && m(i) > 0.0) {
      scale = std::min(scale, k(i) / m(i));
    }
  }
  return std::isfinite(scale) ? scale : 1.0;
}

/// K - sigma M (+ epsilon diag(K)), in a fresh matrix (SparseSystem keeps to LDL^T once
/// its Cholesky has failed), and whether it could be factorised.
struct Shifted {
  std::unique_ptr<fe::SparseSystem> matrix;
  bool factorised = false;
};

Shifted factorise(const StructuralSystem &system, const std::vector<bool> &free,
                  const fe::SparseSystem &K, const fe::SparseSystem &M, double sigma,
                  double epsilon)
{
  Shifted shifted{system.makeMatrix(free), false};
  shifted.matrix->addScaled(K, 1.0);
  if (sigma != 0.0) {
    shifted.matrix->addScaled(M, -sigma);
  }
  if (epsilon > 0.0) {
    const Eigen::VectorXd diagonal = K.matrix().diagonal();
    for (std::size_t i = 0; i < K.freeDofs().size(); ++i) {
      const Eigen::Matrix<double, 1, 1> entry(epsilon *
                                              std::abs(diagonal(static_cast<Eigen::Index>(i))));
      shifted.matrix->add({K.freeDofs()[i]}, entry);
    }
  }
  shifted.factorised = shifted.matrix->factorize();
  return shifted;
}

Eigenpairs lanczos(const fe::SparseSystem &shifted, const fe::SparseSystem &M, double sigma,
                   int modes)
{
  const Eigen::Index n = M.size();
  const Eigen::Index nev = modes;
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * nev + 1, 20));
  ShiftInvertOperator op(shifted, sigma);
  MassOperator bop(M);
  Spectra::SymGEigsShiftSolver<ShiftInvertOperator, MassOperator, Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, nev, ncv, sigma);
  solver.init();
  Eigenpairs pairs;
  pairs.converged = solver.compute(Spectra::SortRule::LargestMagn, kMaxRestarts, kTolerance,
                                   Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful) {
    pairs.converged = std::min<Eigen::Index>(pairs.converged, nev - 1);
  }
  pairs.sigma = sigma;
  pairs.factorisation = shifted.solverName();
  pairs.restarts = solver.num_iterations();
  pairs.solves = solver.num_operations();
  const Eigen::VectorXd values = solver.eigenvalues();
  const Eigen::MatrixXd vectors = solver.eigenvectors();
  // Ascending, whatever order Spectra left them in.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(values.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return values(a) < values(b); });
  pairs.values.resize(values.size());
  pairs.vectors.resize(vectors.rows(), vectors.cols());
  for (std::size_t i = 0; i < order.size(); ++i) {
    pairs.values(static_cast<Eigen::Index>(i)) = values(order[i]);
    pairs.vectors.col(static_cast<Eigen::Index>(i)) = vectors.col(order[i]);
  }
  return pairs;
}

} // namespace

Eigenpairs ShiftInvertLanczos::lowest(const StructuralSystem &system, const std::vector<bool> &free,
                                      const fe::SparseSystem &K, const fe::SparseSystem &M,
                                      int modes, const SourceLine &where)
{
  const double scale = diagonalScale(K, M);
  {
    const Shifted shifted = factorise(system, free, K, M, 0.0, 0.0);
    // SparseSystem falls back to (and then names) an LDL^T when its Cholesky fails: K is
    // not positive definite.
    if (shifted.factorised && shifted.matrix->solverName().find("LDL^T") == std::string::npos) {
      Eigenpairs pairs = lanczos(*shifted.matrix, M, 0.0, modes);
      pairs.roundOff = kZero * scale;
      if (pairs.converged == modes && pairs.values.cwiseAbs().minCoeff() > kZero * scale) {
        return pairs;
      }
      // Not converged, or a Cholesky of a singular K got through by round-off: shift.
    }
  }
  const double sigma = -kShift * scale;
  Shifted shifted = factorise(system, free, K, M, sigma, 0.0);
  double epsilon = 0.0;
  if (!shifted.factorised) {
    // A deformation with neither stiffness nor mass (see the class comment).
    epsilon = kRegularisation;
    shifted = factorise(system, free, K, M, sigma, epsilon);
  }
  if (!shifted.factorised) {
    const int dof = shifted.matrix->breakdownDof();
    std::ostringstream s;
    s.precision(7);
    s << "*FREQUENCY: K - sigma M with sigma = " << sigma << " is singular"
      << (dof >= 0 ? " at " + system.dofs().describe(dof) : std::string())
      << ": a deformation there has neither stiffness nor mass; check the *ELASTIC and "
         "*DENSITY constants of the materials there";
    throw SolidError(where, s.str());
  }
  Eigenpairs pairs = lanczos(*shifted.matrix, M, sigma, modes);
  pairs.regularisation = epsilon;
  pairs.roundOff = kZero * scale;
  return pairs;
}

} // namespace couplet::solid::analysis

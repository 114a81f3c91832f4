// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/FrequencyAnalysis.hpp"

#include "analysis/MassOperator.hpp"
#include "analysis/ShiftInvertOperator.hpp"
#include "util/SolidError.hpp"

#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <ostream>
#include <sstream>
#include <string>

namespace couplet::solid::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance = 1.0e-10; // Spectra's relative tolerance on the Ritz values
constexpr int kMaxRestarts = 1000;     // as ccx (mxiter = 1000)
/// The largest relative residual ||K phi - lambda M phi|| / (||K phi|| + |lambda| ||M phi||)
/// accepted after convergence; a larger one means the factorisation was too inaccurate.
constexpr double kMaxResidual = 1.0e-6;

std::string number(double value)
{
  std::ostringstream s;
  s.precision(7);
  s << value;
  return s.str();
}

double hertz(double lambda) { return lambda > 0.0 ? std::sqrt(lambda) / (2.0 * kPi) : 0.0; }

/// The *FREQUENCY data line as the user would write it, for the fixes in messages.
std::string frequencyLine(int modes, const model::FrequencyRequest &f)
{
  std::string line = "*FREQUENCY\n" + std::to_string(modes);
  if (f.lower || f.upper) {
    line += ", " + (f.lower ? number(*f.lower) : std::string());
  }
  if (f.upper) {
    line += ", " + number(*f.upper);
  }
  return line;
}

void checkRange(const model::Step &step)
{
  const model::FrequencyRequest &f = step.frequency;
  if (f.lower && !(*f.lower >= 0.0)) {
    throw SolidError(step.where, "*FREQUENCY: the lower frequency " + number(*f.lower) +
                                     " (field 2, cycles/time) is negative; use 0 or leave the "
                                     "field empty, e.g.\n" +
                                     frequencyLine(f.modes, {f.modes, std::nullopt, f.upper}));
  }
  if (f.upper && !(*f.upper > 0.0 && (!f.lower || *f.upper >= *f.lower))) {
    throw SolidError(step.where, "*FREQUENCY: the upper frequency " + number(*f.upper) +
                                     " (field 3, cycles/time) is below the lower frequency " +
                                     number(f.lower.value_or(0.0)) +
                                     "; give lower <= upper or leave field 3 empty, e.g.\n" +
                                     frequencyLine(f.modes, {f.modes, f.lower, std::nullopt}));
  }
}

/// Free: used by an element and not prescribed.
std::vector<bool> freeDofs(const StructuralSystem &system, const fe::ActiveConditions &conditions)
{
  std::vector<bool> free(static_cast<std::size_t>(system.dofCount()), false);
  for (const std::vector<int> &dofs : system.elementDofs()) {
    for (int d : dofs) {
      free[static_cast<std::size_t>(d)] = true;
    }
  }
  for (const auto &entry : conditions.prescribed) {
    free[static_cast<std::size_t>(entry.first)] = false;
  }
  return free;
}

/// min_i K_ii / M_ii over the dofs with both positive: an upper bound of the lowest
/// eigenvalue (Rayleigh quotient of a unit vector) on the scale of the mesh.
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

/// K - sigma M factorised, with sigma = 0 when K is positive definite (see the header).
struct ShiftedMatrix {
  std::unique_ptr<fe::SparseSystem> matrix;
  double sigma = 0.0;
};

ShiftedMatrix factoriseShifted(const StructuralSystem &system, const std::vector<bool> &free,
                               const fe::SparseSystem &K, const fe::SparseSystem &M,
                               const model::Step &step)
{
  ShiftedMatrix shifted{system.makeMatrix(free), 0.0};
  shifted.matrix->addScaled(K, 1.0);
  // SparseSystem documents this name for a successful Cholesky (positive definite).
  if (shifted.matrix->factorize() &&
      shifted.matrix->solverName() == "CHOLMOD supernodal Cholesky") {
    return shifted;
  }
  // Singular or indefinite K: shift below zero. A fresh matrix, since SparseSystem keeps
  // to LDL^T once Cholesky has failed.
  shifted = ShiftedMatrix{system.makeMatrix(free), -1.0e-6 * diagonalScale(K, M)};
  shifted.matrix->addScaled(K, 1.0);
  shifted.matrix->addScaled(M, -shifted.sigma);
  if (!shifted.matrix->factorize()) {
    const int dof = shifted.matrix->breakdownDof();
    throw SolidError(step.where,
                     "*FREQUENCY: K - sigma M with sigma = " + number(shifted.sigma) +
                         " is singular" +
                         (dof >= 0 ? " at " + system.dofs().describe(dof) : std::string()) +
                         "; check the *DENSITY and *ELASTIC constants of the materials");
  }
  return shifted;
}

/// Eigenvalues (ascending) and M-orthonormal eigenvectors over the free dofs.
struct Eigenpairs {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  Eigen::Index restarts = 0;
  Eigen::Index solves = 0;
};

Eigenpairs lanczos(const ShiftedMatrix &shifted, const fe::SparseSystem &M, int modes,
                   const model::Step &step)
{
  const Eigen::Index n = M.size();
  const Eigen::Index nev = modes;
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * nev + 1, 20));
  ShiftInvertOperator op(*shifted.matrix, shifted.sigma);
  MassOperator bop(M);
  Spectra::SymGEigsShiftSolver<ShiftInvertOperator, MassOperator, Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, nev, ncv, shifted.sigma);
  solver.init();
  const Eigen::Index converged = solver.compute(Spectra::SortRule::LargestMagn, kMaxRestarts,
                                                kTolerance, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful || converged < nev) {
    throw SolidError(step.where,
                     "*FREQUENCY: the shift-invert Lanczos iteration (Spectra) converged for " +
                         std::to_string(converged) + " of " + std::to_string(modes) +
                         " modes after " + std::to_string(kMaxRestarts) +
                         " restarts; ask for fewer modes, e.g.\n" +
                         frequencyLine(std::max(1, static_cast<int>(converged)), step.frequency));
  }
  Eigenpairs pairs{solver.eigenvalues(), solver.eigenvectors(), solver.num_iterations(),
                   solver.num_operations()};
  // Ascending, whatever order Spectra left them in.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(pairs.values.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return pairs.values(a) < pairs.values(b); });
  Eigenpairs sorted{Eigen::VectorXd(pairs.values.size()),
                    Eigen::MatrixXd(pairs.vectors.rows(), pairs.vectors.cols()), pairs.restarts,
                    pairs.solves};
  for (std::size_t i = 0; i < order.size(); ++i) {
    sorted.values(static_cast<Eigen::Index>(i)) = pairs.values(order[i]);
    sorted.vectors.col(static_cast<Eigen::Index>(i)) = pairs.vectors.col(order[i]);
  }
  return sorted;
}

/// Mass-normalises @p phi with a fixed sign and returns the relative residual.
double normalise(Eigen::Ref<Eigen::VectorXd> phi, double lambda, const fe::SparseSystem &K,
                 const fe::SparseSystem &M)
{
  Eigen::VectorXd Mphi = M.multiply(phi);
  const double norm = std::sqrt(phi.dot(Mphi));
  Eigen::Index largest = 0;
  phi.cwiseAbs().maxCoeff(&largest);
  const double factor = (phi(largest) < 0.0 ? -1.0 : 1.0) / norm;
  phi *= factor;
  Mphi *= factor;
  const Eigen::VectorXd Kphi = K.multiply(phi);
  const double scale = Kphi.norm() + std::abs(lambda) * Mphi.norm();
  return scale > 0.0 ? (Kphi - lambda * Mphi).norm() / scale : 0.0;
}

} // namespace

FrequencyResult FrequencyAnalysis::run(const StructuralSystem &system, const model::Step &step,
                                       const fe::ActiveConditions &conditions,
                                       const Eigen::VectorXd &u0, std::ostream *progress)
{
  checkRange(step);
  const model::FrequencyRequest &request = step.frequency;
  const std::vector<bool> free = freeDofs(system, conditions);
  const int n = static_cast<int>(std::count(free.begin(), free.end(), true));
  if (request.modes >= n) {
    // Lanczos (as ARPACK in ccx) needs more vectors than modes, at most n of them.
    throw SolidError(step.where,
                     "*FREQUENCY asks for " + std::to_string(request.modes) +
                         " modes, but the model has " + std::to_string(n) +
                         " free degrees of freedom, so at most " + std::to_string(std::max(0, n - 1)) +
                         " modes can be computed" +
                         (n > 1 ? "; ask for fewer, e.g.\n" + frequencyLine(n - 1, request)
                                : std::string("; remove *BOUNDARY conditions or refine the mesh")));
  }

  std::unique_ptr<fe::SparseSystem> K = system.makeMatrix(free);
  Eigen::VectorXd fint;
  system.internalForce(u0, fint, K.get());
  std::unique_ptr<fe::SparseSystem> M = system.makeMatrix(free);
  system.assembleMass(*M); // throws for a material without *DENSITY

  const ShiftedMatrix shifted = factoriseShifted(system, free, *K, *M, step);
  Eigenpairs pairs = lanczos(shifted, *M, request.modes, step);

  FrequencyResult result;
  result.shift = shifted.sigma;
  const double lowest = request.lower ? std::pow(2.0 * kPi * *request.lower, 2)
                                     : -std::numeric_limits<double>::infinity();
  const double highest = request.upper ? std::pow(2.0 * kPi * *request.upper, 2)
                                      : std::numeric_limits<double>::infinity();
  double worstResidual = 0.0;
  for (Eigen::Index i = 0; i < pairs.values.size(); ++i) {
    const double lambda = pairs.values(i);
    const double residual = normalise(pairs.vectors.col(i), lambda, *K, *M);
    worstResidual = std::max(worstResidual, residual);
    if (!(residual <= kMaxResidual)) {
      throw SolidError(step.where, "*FREQUENCY: mode " + std::to_string(i + 1) + " (" +
                                       number(hertz(lambda)) +
                                       " cycles/time) has the relative residual " +
                                       number(residual) + " > " + number(kMaxResidual) +
                                       " after convergence: K - sigma M is too ill-conditioned; "
                                       "check for unconnected parts and extreme material "
                                       "constants");
    }
    if (lambda < lowest || lambda > highest) {
      continue; // ccx: outside the requested range, not reported
    }
    Eigen::VectorXd shape = Eigen::VectorXd::Zero(system.dofCount());
    const std::vector<int> &dofs = K->freeDofs();
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      shape(dofs[k]) = pairs.vectors(static_cast<Eigen::Index>(k), i);
    }
    result.modeNumbers.push_back(static_cast<int>(i) + 1);
    result.eigenvalues.push_back(lambda);
    result.frequenciesHz.push_back(hertz(lambda));
    result.modeShapes.push_back(std::move(shape));
  }
  const double fFirst = hertz(pairs.values(0));
  const double fLast = hertz(pairs.values(pairs.values.size() - 1));
  if (result.eigenvalues.empty()) {
    throw SolidError(step.where,
                     "*FREQUENCY: none of the " + std::to_string(request.modes) +
                         " lowest modes (" + number(fFirst) + " to " + number(fLast) +
                         " cycles/time) lies in the requested range [" +
                         number(request.lower.value_or(0.0)) + ", " +
                         (request.upper ? number(*request.upper) : std::string("inf")) +
                         "]; as ccx, only the requested number of lowest modes is computed: ask "
                         "for more, e.g.\n" +
                         frequencyLine(std::min(4 * request.modes, n - 1), request));
  }

  if (progress != nullptr) {
    std::ostringstream s;
    s.precision(7);
    s << "  frequency: " << request.modes << " modes of " << n << " free dofs, shift "
      << shifted.sigma << " (" << shifted.matrix->solverName() << "), Lanczos converged after "
      << pairs.restarts << " restarts, " << pairs.solves << " solves, largest residual "
      << worstResidual << "\n";
    for (std::size_t m = 0; m < result.eigenvalues.size(); ++m) {
      s << "  mode " << result.modeNumbers[m] << ": " << result.frequenciesHz[m]
        << " cycles/time (eigenvalue " << result.eigenvalues[m] << ")\n";
    }
    if (result.eigenvalues.size() < static_cast<std::size_t>(request.modes)) {
      s << "  note: " << request.modes - static_cast<int>(result.eigenvalues.size())
        << " of the computed modes lie outside the requested frequency range\n";
    }
    if (request.upper && fLast < *request.upper) {
      s << "  note: the highest computed mode (" << fLast << ") is below the upper frequency "
        << *request.upper << ": modes between them may be missing; ask for more modes\n";
    }
    *progress << s.str();
  }
  return result;
}

} // namespace couplet::solid::analysis

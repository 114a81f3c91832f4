// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/FrequencyAnalysis.hpp"

#include "analysis/ShiftInvertLanczos.hpp"
#include "util/SolidError.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>

namespace couplet::solid::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// The largest relative residual (see normalise) accepted after convergence; a larger one
/// means that the factorisation was too inaccurate.
constexpr double kMaxResidual = 1.0e-6;

std::string number(double value)
{
  std::ostringstream s;
  s.precision(7);
  s << value;
  return s.str();
}

double hertz(double lambda)
{
  return lambda > 0.0 ? std::sqrt(lambda) / (2.0 * kPi) : 0.0;
}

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
    throw SolidError(
        step.where,
        "*FREQUENCY: the upper frequency " + number(*f.upper) + " (field 3, cycles/time) is " +
            (*f.upper > 0.0 ? "below the lower frequency " + number(f.lower.value_or(0.0))
                            : std::string("not positive")) +
            "; give 0 <= lower <= upper or leave field 3 empty, e.g.\n" +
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

/// Mass-normalises @p phi with a fixed sign and returns its relative residual
/// ||K phi - lambda M phi|| / ((max K_ii + |lambda| max M_ii) ||phi||): a backward error,
/// meaningful also for lambda ~ 0 (rigid-body modes), where K phi is round-off only.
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
  const double scale = (K.matrix().diagonal().cwiseAbs().maxCoeff() +
                        std::abs(lambda) * M.matrix().diagonal().maxCoeff()) *
                       phi.norm();
  return scale > 0.0 ? (K.multiply(phi) - lambda * Mphi).norm() / scale : 0.0;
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
                         " free degrees of freedom, so at most " +
                         std::to_string(std::max(0, n - 1)) + " modes can be computed" +
                         (n > 1 ? "; ask for fewer, e.g.\n" + frequencyLine(n - 1, request)
                                : std::string("; remove *BOUNDARY conditions or refine the mesh")));
  }

  std::unique_ptr<fe::SparseSystem> K = system.makeMatrix(free);
  Eigen::VectorXd fint;
  system.internalForce(u0, fint, K.get());
  std::unique_ptr<fe::SparseSystem> M = system.makeMatrix(free);
  // ccx integrates the mass with the element's own scheme in *FREQUENCY steps.
  system.assembleMass(*M, fe::MassIntegration::ElementScheme); // throws without *DENSITY

  Eigenpairs pairs = ShiftInvertLanczos::lowest(system, free, *K, *M, request.modes, step.where);
  if (pairs.converged < request.modes) {
    throw SolidError(step.where,
                     "*FREQUENCY: the shift-invert Lanczos iteration (Spectra) converged for " +
                         std::to_string(pairs.converged) + " of " + std::to_string(request.modes) +
                         " modes after " + std::to_string(pairs.restarts) +
                         " restarts; ask for fewer modes, e.g.\n" +
                         frequencyLine(std::max(1, static_cast<int>(pairs.converged)), request));
  }

  FrequencyResult result;
  result.shift = pairs.sigma;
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
      << pairs.sigma;
    if (pairs.regularisation > 0.0) {
      s << " + " << pairs.regularisation << " diag(K)";
    }
    s << " (" << pairs.factorisation << "), Lanczos converged after " << pairs.restarts
      << " restarts, " << pairs.solves << " solves, largest residual " << worstResidual << "\n";
    for (std::size_t m = 0; m < result.eigenvalues.size(); ++m) {
      s << "  mode " << result.modeNumbers[m] << ": " << result.frequenciesHz[m]
        << " cycles/time (eigenvalue " << result.eigenvalues[m] << ")\n";
    }
    const auto zero =
        std::count_if(result.eigenvalues.begin(), result.eigenvalues.end(),
                      [&](double lambda) { return std::abs(lambda) < pairs.roundOff; });
    if (zero > 0) {
      s << "  note: " << zero
        << " mode(s) with frequency ~0: the stiffness is singular, by rigid-body motion (add "
           "*BOUNDARY conditions) or by zero-energy modes (C3D20R with one element through "
           "a thickness: use two, or C3D20)\n";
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

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/StructuralSystem.hpp"
#include "fe/SparseSystem.hpp"
#include "util/SolidError.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace couplet::solid::analysis {

/// The lowest eigenpairs of K phi = lambda M phi over the free dofs, as ShiftInvertLanczos
/// found them.
struct Eigenpairs {
  Eigen::VectorXd values;      ///< ascending
  Eigen::MatrixXd vectors;     ///< columns M-orthonormal (up to the tolerance), free dofs
  Eigen::Index converged = 0;  ///< < the requested count when Lanczos did not converge
  double sigma = 0.0;          ///< the shift of the factorised K - sigma M
  double regularisation = 0.0; ///< epsilon of an epsilon diag(K) added to it, or 0
  std::string factorisation;   ///< SparseSystem::solverName() of K - sigma M
  Eigen::Index restarts = 0;   ///< Spectra's implicit restarts
  Eigen::Index solves = 0;     ///< solves with the factorised matrix
  double roundOff = 0.0;       ///< |lambda| below this is a zero eigenvalue (1e-10 s)
};

/// Spectra's shift-invert Lanczos (SymGEigsShiftSolver, GEigsMode::ShiftInvert) in the M
/// inner product: the Ritz values of (K - sigma M)^-1 M of largest magnitude, i.e. the
/// eigenvalues closest to sigma, with K - sigma M factorised once by a SparseSystem and
/// ncv = min(n, max(2 modes + 1, 20)) Lanczos vectors, tolerance 1e-10, at most 1000
/// restarts (ccx's ARPACK limit).
///
/// The shift: sigma = 0 when CHOLMOD's Cholesky of K succeeds and no eigenvalue comes out
/// round-off small (|lambda| < 1e-10 s, with s = min_i K_ii / M_ii, an upper bound of the
/// lowest eigenvalue on the scale of the mesh). Otherwise K is singular (rigid-body or
/// zero-energy modes; a Cholesky may get through a singular matrix by round-off) or
/// indefinite, and sigma = -1e-6 s, which makes K - sigma M positive definite for a
/// positive semi-definite K and a positive definite M, so that the zero modes come out
/// accurately at lambda ~ 0. Where a deformation has neither stiffness nor mass (C3D20R
/// zero-energy modes with a 2x2x2 mass matrix) K - sigma M is singular for every sigma;
/// then 1e-12 diag(K) is added, which gives such modes an infinite eigenvalue and moves
/// the others by about 1e-12 max_i K_ii / M_ii (ccx's LDL^T of the singular K - 1 M gets
/// through by round-off instead).
class ShiftInvertLanczos final {
public:
  /// The lowest ones, closest to sigma, below sigma = 0 (see above).
  /// @param K stiffness, @param M mass: over the free dofs @p free of @p system
  /// @param modes number of eigenpairs, < K.size()
  /// @param where the *STEP, for messages
  /// @throws SolidError when K - sigma M cannot be factorised even regularised.
  static Eigenpairs lowest(const StructuralSystem &system, const std::vector<bool> &free,
                           const fe::SparseSystem &K, const fe::SparseSystem &M, int modes,
                           const SourceLine &where);
};

} // namespace couplet::solid::analysis

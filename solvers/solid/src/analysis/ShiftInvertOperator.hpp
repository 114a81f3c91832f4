// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "fe/SparseSystem.hpp"

#include <Eigen/Core>

namespace couplet::solid::analysis {

/// The operation y = (K - sigma M)^-1 x of Spectra's shift-invert mode
/// (SymGEigsShiftSolver<..., GEigsMode::ShiftInvert>, the `OpType`), over the free dofs.
///
/// It does not factorise anything itself: it is handed the matrix K - sigma M already
/// factorised once (SparseSystem: CHOLMOD supernodal Cholesky, or LDL^T when the shifted
/// matrix is indefinite) and only runs its triangular solves, one per Lanczos step.
class ShiftInvertOperator final {
public:
  using Scalar = double; ///< required by Spectra

  /// @param shifted K - sigma M
  /// @param sigma the shift the matrix was built with
  /// @pre shifted.factorize() returned true; @p shifted outlives this operator.
  ShiftInvertOperator(const fe::SparseSystem &shifted, double sigma);

  Eigen::Index rows() const { return _shifted.size(); }
  Eigen::Index cols() const { return _shifted.size(); }

  /// Called by Spectra with the shift given to the solver.
  /// @throws std::logic_error when it differs from the shift of the factorised matrix (a
  ///         programming error: the solver and the matrix must use the same sigma).
  void set_shift(double sigma);

  /// y = (K - sigma M)^-1 x; x and y hold rows() values.
  void perform_op(const double *x, double *y) const;

private:
  const fe::SparseSystem &_shifted;
  double _sigma;
};

} // namespace couplet::solid::analysis

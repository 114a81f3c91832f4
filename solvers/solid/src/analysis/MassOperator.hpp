// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "fe/SparseSystem.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace couplet::solid::analysis {

/// The operation y = M x over the free dofs, Spectra's `BOpType` in
/// SymGEigsShiftSolver: the mass matrix defines the inner product in which the Lanczos
/// vectors, and hence the mode shapes, are orthonormal.
class MassOperator final {
public:
  using Scalar = double; ///< required by Spectra

  /// @param mass the mass matrix over the free dofs; it must outlive this operator.
  explicit MassOperator(const fe::SparseSystem &mass) : _mass(mass) {}

  Eigen::Index rows() const { return _mass.size(); }
  Eigen::Index cols() const { return _mass.size(); }

  /// y = M x; x and y hold rows() values.
  void perform_op(const double *x, double *y) const
  {
    // The stored lower triangle read as the full symmetric matrix, without copies.
    Eigen::Map<Eigen::VectorXd>(y, rows()).noalias() =
        _mass.matrix().selfadjointView<Eigen::Lower>() *
        Eigen::Map<const Eigen::VectorXd>(x, rows());
  }

private:
  const fe::SparseSystem &_mass;
};

} // namespace couplet::solid::analysis

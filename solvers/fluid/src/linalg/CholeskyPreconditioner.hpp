// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "linalg/Preconditioner.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <string>
#include <vector>

namespace couplet::fluid::linalg {

/// The exact inverse of a symmetric positive definite matrix through a sparse LDL^T
/// factorisation (Eigen's SimplicialLDLT with AMD ordering), so that PCG converges in one
/// iteration. Meant for the moderate 2D-like systems of the mesh motion (a few 10^4 rows):
/// the factorisation costs a few times an AMG setup and each solve two sweeps over the
/// factor. The ordering is computed once per sparsity pattern; the values are
/// refactorised only when they changed since the last setMatrix, so a matrix assembled
/// anew but equal (a mesh motion on a fixed geometry, a repeated coupling iteration) costs
/// one comparison.
class CholeskyPreconditioner final : public Preconditioner {
public:
  /// @param fieldName names the field in messages
  explicit CholeskyPreconditioner(std::string fieldName) : _fieldName(std::move(fieldName)) {}
  /// @throws FluidError when @p A is asymmetric or not positive definite, naming the field.
  void setMatrix(const LduMatrix &A) override;
  void precondition(const std::vector<double> &r, std::vector<double> &z) override;

  /// Factorisations done so far (tests: equal matrices are not refactorised).
  int factorisations() const { return _factorisations; }

private:
  std::string _fieldName;
  const LduAddressing *_addressing = nullptr;
  std::vector<double> _diag, _upper; ///< the values of the factorised matrix
  Eigen::SparseMatrix<double> _matrix;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> _ldlt;
  Eigen::VectorXd _rhs, _solution;
  int _factorisations = 0;
};

} // namespace couplet::fluid::linalg

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "linalg/CholeskyPreconditioner.hpp"

#include "linalg/LduAddressing.hpp"
#include "linalg/LduMatrix.hpp"
#include "util/FluidError.hpp"

namespace couplet::fluid::linalg {

void CholeskyPreconditioner::setMatrix(const LduMatrix &A)
{
  if (!A.symmetric())
    throw FluidError("the cholesky preconditioner needs a symmetric matrix for field " + _fieldName +
                     "; use it with method pcg on a symmetric equation (pressure, mesh motion)");
  const LduAddressing &a = A.addressing();
  const bool samePattern = _addressing == &a && _matrix.rows() == A.size();
  if (samePattern && A.diag() == _diag && A.upper() == _upper)
    return; // the factor of these values exists
  const int n = A.size();
  if (!samePattern) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(n + a.faceCount()));
    for (int i = 0; i < n; ++i)
      entries.emplace_back(i, i, 1.0);
    for (int f = 0; f < a.faceCount(); ++f) // lower triangle: (upper cell, lower cell)
      entries.emplace_back(a.upper()[static_cast<std::size_t>(f)], a.lower()[static_cast<std::size_t>(f)], 1.0);
    _matrix.resize(n, n);
    _matrix.setFromTriplets(entries.begin(), entries.end());
    _matrix.makeCompressed();
    _ldlt.analyzePattern(_matrix);
    _addressing = &a;
    _rhs.resize(n);
    _solution.resize(n);
  }
  // The values into the compressed lower triangle: diagonal and face coefficients.
  for (int i = 0; i < n; ++i)
    _matrix.coeffRef(i, i) = A.diag()[static_cast<std::size_t>(i)];
  for (int f = 0; f < a.faceCount(); ++f)
    _matrix.coeffRef(a.upper()[static_cast<std::size_t>(f)], a.lower()[static_cast<std::size_t>(f)]) =
        A.upper()[static_cast<std::size_t>(f)];
  _ldlt.factorize(_matrix);
  if (_ldlt.info() != Eigen::Success || (_ldlt.vectorD().array() <= 0.0).any())
    throw FluidError("the cholesky preconditioner of field " + _fieldName +
                     ": the matrix is not positive definite (a cell without a fixed-value boundary in its "
                     "connected region?); use preconditioner amg or dic");
  _diag = A.diag();
  _upper = A.upper();
  ++_factorisations;
}

void CholeskyPreconditioner::precondition(const std::vector<double> &r, std::vector<double> &z)
{
  _rhs = Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
  _solution = _ldlt.solve(_rhs);
  Eigen::Map<Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size())) = _solution;
}

} // namespace couplet::fluid::linalg

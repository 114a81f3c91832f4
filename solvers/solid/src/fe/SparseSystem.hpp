// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "fe/CholmodCholesky.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace couplet::solid::fe {

/// A symmetric sparse matrix over the free dofs of a model and its direct solver.
///
/// The pattern (lower triangle, column-compressed) is built once from the element
/// connectivity; assembly adds element matrices in place, so every Newton iteration and
/// time increment reuses the same storage, and the symbolic factorisation (fill-reducing
/// ordering, supernodes) is computed once, on the first factorize(). The numeric
/// factorisation is SuiteSparse CHOLMOD's Cholesky (supernodal or simplicial, as CHOLMOD
/// chooses from the fill); a matrix that is not
/// positive definite (e.g. past a buckling load) falls back to a sparse LDL^T, whose
/// symbolic analysis is likewise kept.
class SparseSystem final {
public:
  /// @param dofCount all dofs of the model
  /// @param free free[d] is false for dofs with a prescribed value (*BOUNDARY); they are
  ///        left out of the matrix
  /// @param elementDofs global dofs of every element
  SparseSystem(int dofCount, const std::vector<bool> &free,
               const std::vector<std::vector<int>> &elementDofs);
  ~SparseSystem();
  SparseSystem(const SparseSystem &) = delete;
  SparseSystem &operator=(const SparseSystem &) = delete;

  /// Number of free dofs (the matrix dimension).
  int size() const { return static_cast<int>(_freeDofs.size()); }
  /// The global dof of free index i.
  const std::vector<int> &freeDofs() const { return _freeDofs; }
  /// The free index of global dof d, -1 for a prescribed dof.
  int freeIndex(int dof) const { return _freeIndex[static_cast<std::size_t>(dof)]; }

  void setZero();
  /// Adds the symmetric element matrix @p Ke, of which only the lower triangle is read
  /// (dofs @p dofs, the element's global dofs), scaled by @p factor; prescribed dofs are
  /// skipped.
  template <typename Matrix>
  void add(const std::vector<int> &dofs, const Matrix &Ke, double factor = 1.0)
  {
    const std::size_t m = dofs.size();
    for (std::size_t b = 0; b < m; ++b) {
      const int col = freeIndex(dofs[b]);
      if (col < 0) {
        continue;
      }
      for (std::size_t a = 0; a < m; ++a) {
        const int row = freeIndex(dofs[a]);
        if (row >= col) {
          const auto i = static_cast<Eigen::Index>(std::max(a, b));
          const auto j = static_cast<Eigen::Index>(std::min(a, b));
          *position(row, col) += factor * Ke(i, j);
        }
      }
    }
  }
  /// add() for element @p element of the elementDofs given to the constructor, through
  /// value positions precomputed for every element (when they fit in 256 MB; otherwise
  /// each entry is searched in its column).
  template <typename Matrix> void addElement(std::size_t element, const Matrix &Ke)
  {
    if (_scatter.empty()) {
      add(_elementDofs[element], Ke);
      return;
    }
    const std::size_t m = _elementDofs[element].size();
    const int *pos = _scatter.data() + _scatterStart[element];
    double *values = _A.valuePtr();
    for (std::size_t b = 0; b < m; ++b) {
      for (std::size_t a = 0; a < m; ++a, ++pos) {
        if (*pos >= 0) {
          const auto i = static_cast<Eigen::Index>(std::max(a, b));
          const auto j = static_cast<Eigen::Index>(std::min(a, b));
          values[*pos] += Ke(i, j);
        }
      }
    }
  }
  /// this *= factor.
  void scale(double factor);
  /// this += factor * other (same pattern).
  void addScaled(const SparseSystem &other, double factor);
  /// y = A x over the free dofs (the full symmetric matrix).
  Eigen::VectorXd multiply(const Eigen::VectorXd &x) const;

  /// Numeric factorisation of the current values. @return false when the matrix is
  /// singular (a zero or round-off small pivot); the caller names the cause.
  bool factorize();
  /// @pre factorize() returned true. Solves A x = b over the free dofs.
  Eigen::VectorXd solve(const Eigen::VectorXd &b) const;
  /// "CHOLMOD Cholesky ..." or "sparse LDL^T (the matrix is not positive definite)".
  std::string solverName() const;
  /// The global dof at which the last failed factorisation broke down (-1 if unknown).
  int breakdownDof() const { return _breakdownDof; }

  const Eigen::SparseMatrix<double> &matrix() const { return _A; }

private:
  double *position(int row, int col);
  bool ldltFactorize();

  std::vector<std::vector<int>> _elementDofs;
  std::vector<int> _scatter;              ///< per element, m x m value positions (-1: skip)
  std::vector<std::size_t> _scatterStart; ///< offset of each element in _scatter
  std::vector<int> _freeDofs;
  std::vector<int> _freeIndex;
  Eigen::SparseMatrix<double> _A; ///< lower triangle
  std::unique_ptr<CholmodCholesky> _cholesky;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>> _ldlt;
  bool _analysed = false;
  bool _useLdlt = false;
  int _breakdownDof = -1;
};

} // namespace couplet::solid::fe

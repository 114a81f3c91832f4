// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fe/SparseSystem.hpp"

#include <algorithm>
#include <cmath>

namespace couplet::solid::fe {

SparseSystem::SparseSystem(int dofCount, const std::vector<bool> &free,
                           const std::vector<std::vector<int>> &elementDofs)
    : _elementDofs(elementDofs), _freeIndex(static_cast<std::size_t>(dofCount), -1)
{
  for (int d = 0; d < dofCount; ++d) {
    if (free[static_cast<std::size_t>(d)]) {
      _freeIndex[static_cast<std::size_t>(d)] = static_cast<int>(_freeDofs.size());
      _freeDofs.push_back(d);
    }
  }
  // Column lists of the lower triangle: for every free dof the free dofs of the elements
  // it belongs to, at or below the diagonal.
  const std::size_t n = _freeDofs.size();
  std::vector<std::vector<int>> rows(n);
  for (const std::vector<int> &dofs : elementDofs) {
    for (int b : dofs) {
      const int col = _freeIndex[static_cast<std::size_t>(b)];
      if (col < 0) {
        continue;
      }
      for (int a : dofs) {
        const int row = _freeIndex[static_cast<std::size_t>(a)];
        if (row >= col) {
          rows[static_cast<std::size_t>(col)].push_back(row);
        }
      }
    }
  }
  std::size_t nonZeros = 0;
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<int> &r = rows[c];
    r.push_back(static_cast<int>(c)); // the diagonal, also for a dof no element touches
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    nonZeros += r.size();
  }
  _A.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  _A.reserve(static_cast<Eigen::Index>(nonZeros));
  for (std::size_t c = 0; c < n; ++c) {
    _A.startVec(static_cast<Eigen::Index>(c));
    for (int r : rows[c]) {
      _A.insertBackByOuterInner(static_cast<Eigen::Index>(c), r) = 0.0;
    }
  }
  _A.finalize();
  _A.makeCompressed();

  std::size_t scatterSize = 0;
  for (const std::vector<int> &dofs : elementDofs) {
    scatterSize += dofs.size() * dofs.size();
  }
  if (scatterSize * sizeof(int) <= (std::size_t(256) << 20)) {
    _scatter.reserve(scatterSize);
    for (const std::vector<int> &dofs : elementDofs) {
      _scatterStart.push_back(_scatter.size());
      for (int b : dofs) {
        const int col = _freeIndex[static_cast<std::size_t>(b)];
        for (int a : dofs) {
          const int row = _freeIndex[static_cast<std::size_t>(a)];
          _scatter.push_back(col >= 0 && row >= col
                                 ? static_cast<int>(position(row, col) - _A.valuePtr())
                                 : -1);
        }
      }
    }
  }
}

SparseSystem::~SparseSystem() = default;

double *SparseSystem::position(int row, int col)
{
  const int *inner = _A.innerIndexPtr();
  const int begin = _A.outerIndexPtr()[col];
  const int end = _A.outerIndexPtr()[col + 1];
  const int *it = std::lower_bound(inner + begin, inner + end, row);
  return _A.valuePtr() + (it - inner);
}

void SparseSystem::setZero()
{
  std::fill(_A.valuePtr(), _A.valuePtr() + _A.nonZeros(), 0.0);
}

void SparseSystem::scale(double factor)
{
  double *v = _A.valuePtr();
  for (Eigen::Index k = 0; k < _A.nonZeros(); ++k) {
    v[k] *= factor;
  }
}

void SparseSystem::addScaled(const SparseSystem &other, double factor)
{
  const Eigen::Index nnz = _A.nonZeros();
  double *v = _A.valuePtr();
  const double *w = other._A.valuePtr();
  for (Eigen::Index k = 0; k < nnz; ++k) {
    v[k] += factor * w[k];
  }
}

Eigen::VectorXd SparseSystem::multiply(const Eigen::VectorXd &x) const
{
  return _A.selfadjointView<Eigen::Lower>() * x;
}

bool SparseSystem::factorize()
{
  _breakdownDof = -1;
  if (size() == 0) {
    return true;
  }
  if (!_useLdlt) {
    if (!_cholesky) {
      _cholesky = std::make_unique<CholmodCholesky>();
      // CHOLMOD chooses simplicial or supernodal from the fill of the analysed pattern
      // (small 2D-like meshes factorise faster simplicially, large 3D ones supernodally).
      // CHOLMOD's switch (supernodal when flops / nnz(L) >= 40) assumes a tuned BLAS;
      // with Debian's default reference BLAS the simplicial factorisation stays faster up
      // to about 5x that ratio (measured on the Turek-Hron flap: 20 % less time per step).
      _cholesky->setMode(Eigen::CholmodAuto);
      _cholesky->cholmod().supernodal_switch = 200.0;
      _cholesky->cholmod().print = 0; // failures are reported by us, with the dof
    }
    if (!_analysed) {
      _cholesky->analyzePattern(_A);
      _analysed = true;
    }
    _cholesky->factorize(_A);
    // A rigid-body mode factorises with a round-off small pivot: rcond ~ 1e-16 (sound
    // structural matrices, even of thin or distorted meshes: 1e-4 and more).
    if (_cholesky->info() == Eigen::Success && _cholesky->reciprocalCondition() > 1.0e-11) {
      return true;
    }
    if (_cholesky->info() == Eigen::Success) {
      return ldltFactorize(); // find the dof where it breaks down, keep Cholesky for later
    }
    _useLdlt = true; // not positive definite: LDL^T from now on
  }
  return ldltFactorize();
}

bool SparseSystem::ldltFactorize()
{
  if (!_ldlt) {
    _ldlt = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>>();
    _ldlt->analyzePattern(_A);
  }
  _ldlt->factorize(_A);
  const Eigen::VectorXd diag = _A.diagonal();
  if (_ldlt->info() != Eigen::Success) {
    for (Eigen::Index i = 0; i < diag.size(); ++i) {
      if (!(std::abs(diag(i)) > 0.0)) {
        _breakdownDof = _freeDofs[static_cast<std::size_t>(i)];
        break;
      }
    }
    return false;
  }
  // A rigid-body mode shows as a pivot that is round-off small against its diagonal.
  const Eigen::VectorXd D = _ldlt->vectorD();
  const auto &pinv = _ldlt->permutationPinv().indices();
  for (Eigen::Index k = 0; k < D.size(); ++k) {
    const Eigen::Index i = pinv(k);
    if (!(std::abs(D(k)) > 1.0e-11 * std::abs(diag(i)))) {
      _breakdownDof = _freeDofs[static_cast<std::size_t>(i)];
      return false;
    }
  }
  return true;
}

Eigen::VectorXd SparseSystem::solve(const Eigen::VectorXd &b) const
{
  if (size() == 0) {
    return b;
  }
  return _useLdlt ? Eigen::VectorXd(_ldlt->solve(b)) : Eigen::VectorXd(_cholesky->solve(b));
}

std::string SparseSystem::solverName() const
{
  return _useLdlt ? "sparse LDL^T (the matrix is not positive definite)"
                  : "CHOLMOD Cholesky (simplicial or supernodal, as CHOLMOD chooses)";
}

} // namespace couplet::solid::fe

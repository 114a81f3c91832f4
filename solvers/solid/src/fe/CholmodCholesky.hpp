// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

namespace couplet::solid::fe {

/// Eigen's CHOLMOD Cholesky (lower triangle), plus CHOLMOD's estimate of the reciprocal
/// condition number from the factor's diagonal, which Eigen does not expose: a
/// positive semi-definite matrix with a rigid-body mode factorises "successfully" with a
/// round-off small pivot, and this is how SparseSystem notices.
class CholmodCholesky final
    : public Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> {
public:
  /// cholmod_rcond of the current factor: (min / max of the pivots of L), as CHOLMOD
  /// defines it. @pre a successful factorize().
  double reciprocalCondition() { return cholmod_rcond(m_cholmodFactor, &cholmod()); }
};

} // namespace couplet::solid::fe

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/ShiftInvertOperator.hpp"

#include <stdexcept>
#include <string>

namespace couplet::solid::analysis {

ShiftInvertOperator::ShiftInvertOperator(const fe::SparseSystem &shifted, double sigma)
    : _shifted(shifted), _sigma(sigma)
{
}

void ShiftInvertOperator::set_shift(double sigma)
{
  if (sigma != _sigma) {
    throw std::logic_error("ShiftInvertOperator: Spectra asks for shift " + std::to_string(sigma) +
                           " but the matrix was factorised with shift " + std::to_string(_sigma));
  }
}

void ShiftInvertOperator::perform_op(const double *x, double *y) const
{
  const Eigen::Index n = rows();
  Eigen::Map<Eigen::VectorXd>(y, n) = _shifted.solve(Eigen::Map<const Eigen::VectorXd>(x, n));
}

} // namespace couplet::solid::analysis

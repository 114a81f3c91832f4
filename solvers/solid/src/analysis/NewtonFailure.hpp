// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "util/SolidError.hpp"

namespace couplet::solid::analysis {

/// An increment whose Newton iterations did not converge (too many iterations, a
/// diverging or non-finite residual, a singular tangent). The solver state is left at the
/// start of the increment, so the caller may retry with a smaller increment.
class NewtonFailure : public SolidError {
public:
  using SolidError::SolidError;
};

} // namespace couplet::solid::analysis

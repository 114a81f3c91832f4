// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <string>

namespace couplet::solid::output {

/// The Fortran edit descriptors ccx uses in its .dat file, so that couplet-solid's JOB.dat
/// can be compared with ccx's character by character.
class FortranFormat final {
public:
  /// Ew.d: mantissa in [0.1, 1), e.g. exponent(1.0, 14, 7) = " 0.1000000E+01",
  /// exponent(-2.5e-3, 15, 7) = " -0.2500000E-02"; right-justified in @p width.
  static std::string exponent(double value, int width, int digits);

  /// 1P,Ew.d: one digit before the point, e.g. scaled(-1.919521e-3, 13, 6) =
  /// "-1.919521E-03". As in Fortran, a three-digit exponent drops the E ("1.000000-100").
  static std::string scaled(double value, int width, int digits);
};

} // namespace couplet::solid::output

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/FortranFormat.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace couplet::solid::output {
namespace {

/// value = sign * 0.d1d2...dn * 10^exp10 with @p digits rounded significant digits.
struct Decimal {
  bool negative = false;
  std::string digits; ///< exactly n digits
  int exp10 = 0;      ///< exponent for the mantissa 0.d1d2...
};

Decimal decimal(double value, int digits)
{
  Decimal d;
  d.negative = std::signbit(value) && value != 0.0;
  if (value == 0.0) {
    d.digits.assign(static_cast<std::size_t>(digits), '0');
    return d;
  }
  // printf rounds correctly: "d.ddddddE+xx" has the first digit before the point.
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*E", digits - 1, std::abs(value));
  const std::string s = buffer;
  const std::size_t e = s.find('E');
  d.digits = s.substr(0, 1) + (digits > 1 ? s.substr(2, e - 2) : "");
  d.exp10 = std::atoi(s.c_str() + e + 1) + 1;
  return d;
}

std::string exponentField(int exp10)
{
  char buffer[16];
  const int magnitude = std::abs(exp10);
  if (magnitude < 100) {
    std::snprintf(buffer, sizeof buffer, "E%c%02d", exp10 < 0 ? '-' : '+', magnitude);
  } else {
    std::snprintf(buffer, sizeof buffer, "%c%03d", exp10 < 0 ? '-' : '+', magnitude);
  }
  return buffer;
}

std::string rightJustify(const std::string &s, int width)
{
  if (static_cast<int>(s.size()) >= width) {
    return s.size() > static_cast<std::size_t>(width) ? std::string(static_cast<std::size_t>(width), '*')
                                                      : s;
  }
  return std::string(static_cast<std::size_t>(width) - s.size(), ' ') + s;
}

std::string special(double value, int width)
{
  return rightJustify(std::isnan(value) ? "NaN" : (value < 0 ? "-Infinity" : "Infinity"), width);
}

} // namespace

std::string FortranFormat::exponent(double value, int width, int digits)
{
  if (!std::isfinite(value)) {
    return special(value, width);
  }
  const Decimal d = decimal(value, digits);
  return rightJustify(std::string(d.negative ? "-" : "") + "0." + d.digits +
                          exponentField(value == 0.0 ? 0 : d.exp10),
                      width);
}

std::string FortranFormat::scaled(double value, int width, int digits)
{
  if (!std::isfinite(value)) {
    return special(value, width);
  }
  const Decimal d = decimal(value, digits + 1);
  return rightJustify(std::string(d.negative ? "-" : "") + d.digits.substr(0, 1) + "." +
                          d.digits.substr(1) + exponentField(value == 0.0 ? 0 : d.exp10 - 1),
                      width);
}

} // namespace couplet::solid::output

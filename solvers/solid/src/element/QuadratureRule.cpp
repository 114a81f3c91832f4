// SPDX-License-Identifier: LGPL-3.0-or-later
#include "element/QuadratureRule.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace couplet::solid::element {

namespace {

struct Gauss1D {
  std::array<double, 4> x{};
  std::array<double, 4> w{};
};

// Gauss-Legendre points on [-1,1], in ascending order.
Gauss1D gauss1D(int n)
{
  Gauss1D g;
  if (n == 1) {
    g.x[0] = 0.0;
    g.w[0] = 2.0;
  } else if (n == 2) {
    const double a = 1.0 / std::sqrt(3.0);
    g.x = {-a, a, 0.0, 0.0};
    g.w = {1.0, 1.0, 0.0, 0.0};
  } else if (n == 3) {
    const double a = std::sqrt(0.6);
    g.x = {-a, 0.0, a, 0.0};
    g.w = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0, 0.0};
  } else if (n == 4) {
    const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(1.2));
    const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(1.2));
    const double wa = (18.0 + std::sqrt(30.0)) / 36.0;
    const double wb = (18.0 - std::sqrt(30.0)) / 36.0;
    g.x = {-b, -a, a, b};
    g.w = {wb, wa, wa, wb};
  } else {
    // A programming error, not user input: element types choose their rules.
    throw std::invalid_argument("Gauss-Legendre rule with " + std::to_string(n) +
                                " points per direction is not provided (1..4)");
  }
  return g;
}

} // namespace

void QuadratureRule::add(double x, double y, double z, double w)
{
  _points.emplace_back(x, y, z);
  _weights.push_back(w);
}

QuadratureRule QuadratureRule::hexahedron(int n)
{
  const Gauss1D g = gauss1D(n);
  QuadratureRule rule;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        rule.add(g.x[i], g.x[j], g.x[k], g.w[i] * g.w[j] * g.w[k]);
  rule._degree = 2 * n - 1;
  return rule;
}

QuadratureRule QuadratureRule::quadrilateral(int n)
{
  const Gauss1D g = gauss1D(n);
  QuadratureRule rule;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      rule.add(g.x[i], g.x[j], 0.0, g.w[i] * g.w[j]);
  rule._degree = 2 * n - 1;
  return rule;
}

QuadratureRule QuadratureRule::tetrahedron(int points)
{
  QuadratureRule rule;
  if (points == 1) {
    rule.add(0.25, 0.25, 0.25, 1.0 / 6.0);
    rule._degree = 1;
  } else if (points == 4) {
    // a = (5 - sqrt 5)/20, b = (5 + 3 sqrt 5)/20 = 1 - 3a (Hammer-Marlowe-Stroud).
    const double a = (5.0 - std::sqrt(5.0)) / 20.0;
    const double b = 1.0 - 3.0 * a;
    const double w = 1.0 / 24.0;
    rule.add(a, a, a, w);
    rule.add(b, a, a, w);
    rule.add(a, b, a, w);
    rule.add(a, a, b, w);
    rule._degree = 2;
  } else {
    throw std::invalid_argument("tetrahedral rule with " + std::to_string(points) +
                                " points is not provided (1 or 4)");
  }
  return rule;
}

QuadratureRule QuadratureRule::collapsedTetrahedron(int n)
{
  // Duffy map of the unit cube (a, b, c) onto the unit tetrahedron:
  // x = a, y = (1 - a) b, z = (1 - a)(1 - b) c, Jacobian (1 - a)^2 (1 - b).
  const Gauss1D g = gauss1D(n);
  QuadratureRule rule;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double a = 0.5 * (1.0 + g.x[i]);
        const double b = 0.5 * (1.0 + g.x[j]);
        const double c = 0.5 * (1.0 + g.x[k]);
        const double w = 0.125 * g.w[i] * g.w[j] * g.w[k] * (1.0 - a) * (1.0 - a) * (1.0 - b);
        rule.add(a, (1.0 - a) * b, (1.0 - a) * (1.0 - b) * c, w);
      }
  rule._degree = 2 * n - 3;
  return rule;
}

QuadratureRule QuadratureRule::triangle(int points)
{
  QuadratureRule rule;
  if (points == 1) {
    rule.add(1.0 / 3.0, 1.0 / 3.0, 0.0, 0.5);
    rule._degree = 1;
  } else if (points == 3) {
    const double w = 1.0 / 6.0;
    rule.add(1.0 / 6.0, 1.0 / 6.0, 0.0, w);
    rule.add(2.0 / 3.0, 1.0 / 6.0, 0.0, w);
    rule.add(1.0 / 6.0, 2.0 / 3.0, 0.0, w);
    rule._degree = 2;
  } else {
    throw std::invalid_argument("triangle rule with " + std::to_string(points) +
                                " points is not provided (1 or 3)");
  }
  return rule;
}

} // namespace couplet::solid::element

// SPDX-License-Identifier: LGPL-3.0-or-later
// The extrapolated first guess of a time window (<extrapolation-order>).
#include "coupling/WindowExtrapolation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using couplet::coupling::WindowExtrapolation;

TEST(CouplingWindowExtrapolation, NeedsTwoWindowsAndFallsBackToTheOrderTheHistoryAllows) {
  WindowExtrapolation quadratic(2);
  EXPECT_EQ(quadratic.usableOrder(), 0);
  quadratic.record(Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(quadratic.usableOrder(), 0);  // one window: nothing to extrapolate from
  quadratic.record(Eigen::Vector2d(2.0, 1.0));
  ASSERT_EQ(quadratic.usableOrder(), 1);
  EXPECT_TRUE(quadratic.predict().isApprox(Eigen::Vector2d(3.0, 2.0)));
}

TEST(CouplingWindowExtrapolation, LinearIsExactOnLines) {
  WindowExtrapolation linear(1);
  for (int n = 0; n < 5; ++n) linear.record(Eigen::Vector2d(0.5 * n, 3.0 - n));
  EXPECT_EQ(linear.usableOrder(), 1);
  EXPECT_TRUE(linear.predict().isApprox(Eigen::Vector2d(2.5, -2.0)));
}

TEST(CouplingWindowExtrapolation, QuadraticUsesTheLastThreeWindows) {
  // x_{n+1} = 3 x_n - 3 x_{n-1} + x_{n-2}: exact on parabolas.
  WindowExtrapolation quadratic(2);
  for (double t : {0.0, 1.0, 2.0, 3.0}) quadratic.record(Eigen::Vector2d(t * t, 2.0 * t + 1.0));
  ASSERT_EQ(quadratic.usableOrder(), 2);
  EXPECT_TRUE(quadratic.predict().isApprox(Eigen::Vector2d(16.0, 9.0)));
}

TEST(CouplingWindowExtrapolation, ErrorShrinksWithTheWindowAsTheOrderSays) {
  // sin(t) sampled at windows of size h; the error of the next-window guess is O(h^2) for
  // the linear and O(h^3) for the quadratic guess.
  auto error = [](int order, double h) {
    WindowExtrapolation e(order);
    for (int n = 0; n <= 3; ++n) e.record(Eigen::Vector2d(std::sin(1.0 + n * h), 0.0));
    return std::abs(e.predict()[0] - std::sin(1.0 + 4 * h));
  };
  EXPECT_NEAR(error(1, 0.01) / error(1, 0.005), 4.0, 0.1);
  EXPECT_NEAR(error(2, 0.01) / error(2, 0.005), 8.0, 0.3);
  EXPECT_LT(error(2, 0.01), error(1, 0.01));
}

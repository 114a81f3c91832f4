// SPDX-License-Identifier: LGPL-3.0-or-later
#include "coupling/ConvergenceMeasure.hpp"

#include <gtest/gtest.h>

using couplet::coupling::ConvergenceMeasure;
using couplet::coupling::CouplingData;
using Kind = ConvergenceMeasure::Kind;

namespace {
struct Fixture {
  couplet::time::Waveform waveform{1, 2};
  CouplingData data{"Force", "Fluid-Mesh", 1, waveform, true, false};
};
} // namespace

TEST(CouplingConvergenceMeasure, AbsoluteComparesTheResidualNorm) {
  Fixture f;
  ConvergenceMeasure m(Kind::Absolute, f.data, 0.1, 0, 0, false, false);
  m.measure(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.06, 0.08));  // |r| = 0.1: not below the limit
  EXPECT_FALSE(m.converged());
  m.measure(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.03, 0.04));  // |r| = 0.05
  EXPECT_TRUE(m.converged());
  EXPECT_DOUBLE_EQ(m.logValue(), 0.05);
  EXPECT_EQ(m.logHeader(), "ResAbs(Fluid-Mesh:Force)");
}

TEST(CouplingConvergenceMeasure, RelativeDividesByTheNewValues) {
  Fixture f;
  ConvergenceMeasure m(Kind::Relative, f.data, 1e-2, 0, 0, false, false);
  m.measure(Eigen::Vector2d(3, 4), Eigen::Vector2d(3.03, 4.04));  // |r|/|new| = 0.05/5.05
  EXPECT_NEAR(m.logValue(), 0.05 / 5.05, 1e-12);
  EXPECT_TRUE(m.converged());
  m.measure(Eigen::Vector2d(3, 4), Eigen::Vector2d(3.3, 4.4));
  EXPECT_FALSE(m.converged());
  EXPECT_EQ(m.logHeader(), "ResRel(Fluid-Mesh:Force)");
}

TEST(CouplingConvergenceMeasure, ResidualRelativeUsesTheFirstResidualOfTheWindow) {
  Fixture f;
  ConvergenceMeasure m(Kind::ResidualRelative, f.data, 0.1, 0, 0, false, false);
  m.measure(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));  // reference residual 1
  EXPECT_FALSE(m.converged());
  m.measure(Eigen::Vector2d(1, 0), Eigen::Vector2d(1.05, 0));
  EXPECT_TRUE(m.converged());
  m.newWindow();
  m.measure(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.05, 0));  // new reference: not converged against itself
  EXPECT_FALSE(m.converged());
}

TEST(CouplingConvergenceMeasure, AbsoluteOrRelativeAcceptsEither) {
  Fixture f;
  ConvergenceMeasure m(Kind::AbsoluteOrRelative, f.data, 0, 1e-3, 1e-2, false, false);
  m.measure(Eigen::Vector2d(100, 0), Eigen::Vector2d(100.5, 0));  // abs 0.5 fails, rel 0.005 passes
  EXPECT_TRUE(m.converged());
  m.measure(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.0005, 0));  // rel 1 fails, abs 5e-4 passes
  EXPECT_TRUE(m.converged());
  m.measure(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, 0));
  EXPECT_FALSE(m.converged());
}

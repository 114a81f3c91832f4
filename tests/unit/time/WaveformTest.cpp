// SPDX-License-Identifier: LGPL-3.0-or-later
#include "time/Waveform.hpp"

#include <gtest/gtest.h>

#include <limits>

using couplet::time::Waveform;

TEST(TimeWaveform, LinearInterpolatesBetweenSamplesAndIsConstantOutside) {
  Waveform w(1, 2);
  w.setSample(0.0, Eigen::Vector2d(0.0, 10.0));
  w.setSample(1.0, Eigen::Vector2d(2.0, 30.0));
  EXPECT_DOUBLE_EQ(w.sample(0.25)[0], 0.5);
  EXPECT_DOUBLE_EQ(w.sample(0.25)[1], 15.0);
  EXPECT_DOUBLE_EQ(w.sample(-1.0)[0], 0.0);
  EXPECT_DOUBLE_EQ(w.sample(2.0)[1], 30.0);
}

TEST(TimeWaveform, DegreeZeroTakesTheValueOfTheStepThatContainsTheTime) {
  Waveform w(0, 2);
  w.setSample(0.0, Eigen::Vector2d(0.0, 0.0));
  w.setSample(0.5, Eigen::Vector2d(1.0, 1.0));
  w.setSample(1.0, Eigen::Vector2d(2.0, 2.0));
  EXPECT_DOUBLE_EQ(w.sample(0.3)[0], 1.0);
  EXPECT_DOUBLE_EQ(w.sample(0.5)[0], 1.0);
  EXPECT_DOUBLE_EQ(w.sample(0.7)[0], 2.0);
}

TEST(TimeWaveform, SampleEntriesMatchesFullSampling) {
  // 2 vertices x 3 components; read them in reverse order.
  for (int degree : {0, 1}) {
    Waveform w(degree, 6);
    w.setSample(0.0, Eigen::VectorXd::LinSpaced(6, 0.0, 5.0));
    w.setSample(0.4, Eigen::VectorXd::LinSpaced(6, 10.0, 20.0));
    w.setSample(1.0, Eigen::VectorXd::LinSpaced(6, -3.0, 3.0));
    const int reversed[] = {1, 0};
    const int ordered[] = {0, 1};  // consecutive ids take the block path
    for (double t : {-0.5, 0.0, 0.1, 0.4, 0.7, 1.0, 1.5}) {
      double out[6], block[6];
      w.sampleEntries(t, reversed, 2, 3, out);
      w.sampleEntries(t, ordered, 2, 3, block);
      const Eigen::VectorXd full = w.sample(t);
      for (int c = 0; c < 3; ++c) {
        EXPECT_DOUBLE_EQ(out[c], full[3 + c]) << "degree " << degree << " t " << t;
        EXPECT_DOUBLE_EQ(out[3 + c], full[c]) << "degree " << degree << " t " << t;
      }
      for (int k = 0; k < 6; ++k) EXPECT_NEAR(block[k], full[k], 1e-13) << "degree " << degree << " t " << t;
    }
  }
}

TEST(TimeWaveform, TrimAndKeepLastOnlyPrepareRepeatedAndNextWindows) {
  Waveform w(1, 2);
  w.setSample(0.0, Eigen::Vector2d(0.0, 0.0));
  w.setSample(0.5, Eigen::Vector2d(1.0, 1.0));
  w.setSample(1.0, Eigen::Vector2d(2.0, 2.0));
  w.trimAfter(0.5);
  ASSERT_EQ(w.samples().size(), 2u);
  EXPECT_DOUBLE_EQ(w.last()[0], 1.0);
  w.setSample(0.5 + 1e-15, Eigen::Vector2d(5.0, 5.0));  // the same time within tolerance replaces
  ASSERT_EQ(w.samples().size(), 2u);
  EXPECT_DOUBLE_EQ(w.last()[0], 5.0);
  w.keepLastOnly();
  ASSERT_EQ(w.samples().size(), 1u);
  EXPECT_DOUBLE_EQ(w.sample(0.0)[1], 5.0);
}

TEST(TimeWaveform, SameTimeIsRelativeAndNeverMatchesInfinity) {
  EXPECT_TRUE(Waveform::sameTime(1.0, 1.0 + 1e-13));
  EXPECT_FALSE(Waveform::sameTime(1.0, 1.0 + 1e-9));
  EXPECT_TRUE(Waveform::sameTime(1e6, 1e6 + 1e-7));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(Waveform::sameTime(0.0, -inf));
  EXPECT_FALSE(Waveform::sameTime(1e300, inf));
}

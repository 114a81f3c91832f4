// SPDX-License-Identifier: LGPL-3.0-or-later
// writeHistory()/readHistory(): a quasi-Newton acceleration restarted from the history of
// an earlier one iterates as the earlier one would have (restarted coupled runs).
#include "TestProblems.hpp"

#include "com/ByteReader.hpp"
#include "com/ByteWriter.hpp"

#include <couplet/Error.hpp>

#include <gtest/gtest.h>

using namespace couplet::acceleration;
using namespace couplet::acceleration::test;

namespace {
constexpr int n = 30;

Settings ils()
{
  Settings s;
  s.type = Type::IQNILS;
  s.initialRelaxation = 0.1;
  s.filter = Filter::QR2;
  s.filterLimit = 1e-3;
  s.preconditioner = Preconditioner::ResidualSum;
  s.maxUsedIterations = 40;
  s.timeWindowsReused = 4;
  return s;
}

std::vector<Block> twoBlocks() { return {{"Displacement@Solid", 0, n / 2, 1.0}, {"Force@Solid", n / 2, n / 2, 1.0}}; }

/// Windows of a slowly changing linear problem (A and b drift from window to window).
struct Drift {
  Eigen::MatrixXd a0 = linearOperator(n, false, 5), a1 = linearOperator(n, false, 6);
  Eigen::VectorXd b0 = Eigen::VectorXd::Random(n), b1 = Eigen::VectorXd::Random(n);
  Eigen::MatrixXd a(int w) const { return a0 + 0.02 * w * (a1 - a0); }
  Eigen::VectorXd b(int w) const { return b0 + 0.05 * w * b1; }
};

std::vector<std::uint8_t> history(const Acceleration &acc)
{
  couplet::com::ByteWriter out;
  acc.writeHistory(out);
  return out.take();
}
} // namespace

TEST(History, ARestartedQuasiNewtonIteratesAsTheRunThrough)
{
  const Drift problem;
  auto through = createAcceleration(ils(), twoBlocks());
  std::unique_ptr<Acceleration> restarted;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  int withHistory = 0, without = 0;
  for (int w = 0; w < 10; ++w) {
    if (w == 6) { // the earlier run stops after window 6; the restart reads its history
      const std::vector<std::uint8_t> bytes = history(*through);
      restarted = createAcceleration(ils(), twoBlocks());
      couplet::com::ByteReader in(bytes, "test");
      restarted->readHistory(in);
      EXPECT_TRUE(in.atEnd());
      EXPECT_EQ(restarted->statistics().columns, through->statistics().columns);
      EXPECT_GT(restarted->statistics().columns, 0);
    }
    const WindowResult r = runWindow(*through, problem.a(w), problem.b(w), x, 60);
    ASSERT_TRUE(r.converged) << "window " << w;
    if (restarted) {
      const WindowResult again = runWindow(*restarted, problem.a(w), problem.b(w), x, 60);
      EXPECT_EQ(again.iterations, r.iterations) << "window " << w;
      EXPECT_LT((again.x - r.x).norm(), 1e-9 * r.x.norm()) << "window " << w;
      withHistory += again.iterations;
      auto fresh = createAcceleration(ils(), twoBlocks());
      without += runWindow(*fresh, problem.a(w), problem.b(w), x, 60).iterations;
    }
    x = r.x;
  }
  // and the history is worth carrying: without it each window starts from scratch
  EXPECT_LT(withHistory, without);
}

TEST(History, FewerReusedWindowsOrColumnsInTheRestartedRunDropTheOldest)
{
  const Drift problem;
  auto earlier = createAcceleration(ils(), twoBlocks());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int w = 0; w < 6; ++w) x = runWindow(*earlier, problem.a(w), problem.b(w), x, 60).x;
  const std::vector<std::uint8_t> bytes = history(*earlier);
  Settings fewer = ils();
  fewer.maxUsedIterations = 3;
  auto restarted = createAcceleration(fewer, twoBlocks());
  couplet::com::ByteReader in(bytes, "test");
  restarted->readHistory(in);
  EXPECT_EQ(restarted->statistics().columns, 3);
  EXPECT_GT(earlier->statistics().columns, 3);
}

TEST(History, RefusesTheHistoryOfAnotherSizeOrKind)
{
  const Drift problem;
  auto earlier = createAcceleration(ils(), twoBlocks());
  runWindow(*earlier, problem.a(0), problem.b(0), Eigen::VectorXd::Zero(n), 60);
  const std::vector<std::uint8_t> bytes = history(*earlier);
  {
    auto other = createAcceleration(ils(), oneBlock(n / 2));
    couplet::com::ByteReader in(bytes, "test");
    EXPECT_THROW(other->readHistory(in), couplet::Error);
  }
  {
    Settings imvj = ils();
    imvj.type = Type::IQNIMVJ;
    auto other = createAcceleration(imvj, twoBlocks()); // one column field more (J_prev V)
    couplet::com::ByteReader in(bytes, "test");
    EXPECT_THROW(other->readHistory(in), couplet::Error);
  }
  {
    Settings aitken = ils();
    aitken.type = Type::Aitken;
    auto relaxation = createAcceleration(aitken, twoBlocks());
    EXPECT_TRUE(history(*relaxation).empty()); // nothing to carry
    couplet::com::ByteReader in(bytes, "test");
    try {
      relaxation->readHistory(in);
      FAIL() << "a relaxation must refuse a quasi-Newton history";
    } catch (const couplet::Error &e) {
      EXPECT_NE(std::string(e.what()).find("delete the coupling state file"), std::string::npos) << e.what();
    }
  }
}

// SPDX-License-Identifier: LGPL-3.0-or-later
// <acceleration:...> reaches the acceleration module: every attribute the parser reads is in
// the settings participant::accelerationSettings() builds (an attribute dropped there would
// be silently ignored input).
#include "ConfigTestSupport.hpp"

#include "config/ConfigurationReader.hpp"
#include "participant/AccelerationFactory.hpp"

#include <gtest/gtest.h>

using namespace couplet;
using namespace couplet::config::test;

namespace {
acceleration::Settings settingsOf(const std::string &xml)
{
  const config::Configuration c = config::readConfigurationFromString(xml, "case.xml");
  return participant::accelerationSettings(*c.couplingSchemes[0].acceleration);
}
} // namespace

TEST(AccelerationSettings, QuasiNewtonAttributesReachTheSettings)
{
  const std::string xml = replaced(exampleXml(), "<preconditioner type=\"residual-sum\" />",
                                   "<preconditioner type=\"residual-sum\" freeze-after=\"3\" update-on-threshold=\"false\" />");
  const acceleration::Settings s = settingsOf(xml);
  EXPECT_EQ(s.type, acceleration::Type::IQNILS);
  EXPECT_EQ(s.preconditioner, acceleration::Preconditioner::ResidualSum);
  EXPECT_EQ(s.preconditionerFreezeAfter, 3);
  EXPECT_FALSE(s.preconditionerUpdateOnThreshold);
  EXPECT_EQ(s.filter, acceleration::Filter::QR2);
  EXPECT_DOUBLE_EQ(s.filterLimit, 1e-2);
  EXPECT_DOUBLE_EQ(s.initialRelaxation, 0.5);
  EXPECT_EQ(s.maxUsedIterations, 100);
  EXPECT_EQ(s.timeWindowsReused, 15);

  // the default is preCICE 3.2's: new weights only when one changes by a factor 10
  EXPECT_TRUE(settingsOf(exampleXml()).preconditionerUpdateOnThreshold);
}

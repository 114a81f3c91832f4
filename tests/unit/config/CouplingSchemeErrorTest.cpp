// SPDX-License-Identifier: LGPL-3.0-or-later
// Errors in coupling schemes: connection, end of run, time window, iterations,
// convergence measures and acceleration data.
#include "ConfigTestSupport.hpp"

#include <gtest/gtest.h>

using namespace couplet::config::test;

namespace {

std::string schemeLine(const std::string &xml) {
  return "case.xml:" + std::to_string(lineOf(xml, "<coupling-scheme:")) + ":";
}

std::string asParallel(std::string xml) {
  xml = replaced(xml, "<coupling-scheme:serial-implicit>", "<coupling-scheme:parallel-implicit>");
  return replaced(xml, "</coupling-scheme:serial-implicit>", "</coupling-scheme:parallel-implicit>");
}

} // namespace

TEST(ConfigCouplingSchemeError, ParticipantsNeedAnM2n) {
  const std::string xml = replaced(exampleXml(), "<m2n:sockets acceptor=\"Fluid\" connector=\"Solid\" exchange-directory=\"..\" timeout=\"60\" />", "");
  expectContains(errorOf(xml), {"case.xml:" + std::to_string(lineOf(xml, "<participants")) + ":",
                                "couples 'Fluid' and 'Solid', but no m2n connects them",
                                "<m2n:sockets acceptor=\"Fluid\" connector=\"Solid\""});
}

TEST(ConfigCouplingSchemeError, ImplicitSchemesNeedAConvergenceMeasure) {
  std::string xml = replaced(exampleXml(), "<relative-convergence-measure data=\"Displacement\" mesh=\"Solid-Mesh\" limit=\"1e-4\" />", "");
  xml = replaced(xml, "<relative-convergence-measure data=\"Force\" mesh=\"Solid-Mesh\" limit=\"1e-4\" />", "");
  expectContains(errorOf(xml), {schemeLine(xml), "has no convergence measure", "<relative-convergence-measure data="});
}

TEST(ConfigCouplingSchemeError, RunMustEnd) {
  const std::string xml = replaced(exampleXml(), "<max-time value=\"5.0\" />", "");
  expectContains(errorOf(xml), {schemeLine(xml), "does not say when the run ends", "<max-time-windows value=\"100\"/>"});
}

TEST(ConfigCouplingSchemeError, FixedTimeWindowNeedsAValue) {
  const std::string xml = replaced(exampleXml(), "<time-window-size value=\"0.001\" />", "<time-window-size />");
  expectContains(errorOf(xml), {"with method 'fixed' needs a value", "<time-window-size value=\"0.01\"/>"});
  const std::string zero = replaced(exampleXml(), "<time-window-size value=\"0.001\" />", "<time-window-size value=\"0\" />");
  expectContains(errorOf(zero), {"value=\"0\" is out of range: it must be > 0"});
  const std::string first = replaced(exampleXml(), "<time-window-size value=\"0.001\" />", "<time-window-size method=\"first-participant\" />");
  EXPECT_EQ(errorOf(first), "");
}

TEST(ConfigCouplingSchemeError, MinIterationsAboveMaxIterations) {
  const std::string xml = replaced(exampleXml(), "<max-iterations value=\"50\" />", "<max-iterations value=\"5\" /><min-iterations value=\"6\" />");
  expectContains(errorOf(xml), {"min-iterations (6) is larger than max-iterations (5)"});
}

TEST(ConfigCouplingSchemeError, MeasuredDataMustBeExchangedInTheScheme) {
  const std::string xml = replaced(exampleXml(), "<relative-convergence-measure data=\"Force\" mesh=\"Solid-Mesh\"",
                                   "<relative-convergence-measure data=\"Force\" mesh=\"Fluid-Mesh\"");
  expectContains(errorOf(xml), {"case.xml:" + std::to_string(lineOf(xml, "data=\"Force\" mesh=\"Fluid-Mesh\"")) + ":",
                                "the data is not exchanged on that mesh in this scheme"});
}

TEST(ConfigCouplingSchemeError, SerialAccelerationDataMustComeFromTheSecondParticipant) {
  const std::string xml = replaced(exampleXml(), "<data name=\"Displacement\" mesh=\"Solid-Mesh\" />", "<data name=\"Force\" mesh=\"Solid-Mesh\" />");
  expectContains(errorOf(xml), {"case.xml:" + std::to_string(lineOf(xml, "<data name=\"Force\" mesh=\"Solid-Mesh\" />")) + ":",
                                "only data sent from the second participant ('Solid') to the first ('Fluid') is accelerated"});
  // In a parallel scheme both directions are accelerated: the same file is fine.
  EXPECT_EQ(errorOf(asParallel(xml)), "");
}

TEST(ConfigCouplingSchemeError, ParallelAccelerationDataMustBeExchanged) {
  const std::string xml = asParallel(replaced(exampleXml(), "<data name=\"Displacement\" mesh=\"Solid-Mesh\" />",
                                              "<data name=\"Displacement\" mesh=\"Fluid-Mesh\" />"));
  expectContains(errorOf(xml), {"acceleration <data name=\"Displacement\" mesh=\"Fluid-Mesh\"/>",
                                "the data is not exchanged on that mesh in this scheme"});
}

TEST(ConfigCouplingSchemeError, ImvjAlwaysBuildJacobianExcludesRestart) {
  std::string xml = replaced(exampleXml(), "<acceleration:IQN-ILS>",
                             "<acceleration:IQN-IMVJ always-build-jacobian=\"true\"><imvj-restart-mode type=\"RS-SVD\"/>");
  xml = replaced(xml, "</acceleration:IQN-ILS>", "</acceleration:IQN-IMVJ>");
  expectContains(errorOf(xml), {"cannot be combined with a restart mode", "<imvj-restart-mode type=\"no-restart\"/>"});
  const std::string preciceName = replaced(xml, "type=\"RS-SVD\"", "type=\"RS-ZERO\"");
  expectContains(errorOf(preciceName), {"type=\"RS-ZERO\" is not a preCICE name", "type=\"RS-0\""});
}

TEST(ConfigCouplingSchemeError, SecondSchemeForTheSamePair) {
  std::string xml = exampleXml();
  const std::size_t begin = xml.find("  <coupling-scheme:serial-implicit>");
  const std::size_t end = xml.find("</coupling-scheme:serial-implicit>") + std::string("</coupling-scheme:serial-implicit>\n").size();
  xml.insert(end, xml.substr(begin, end - begin));
  expectContains(errorOf(xml), {"a second coupling scheme couples 'Fluid' and 'Solid'"});
}

TEST(ConfigCouplingSchemeError, ExtrapolationOrderIsZeroToTwoWithFixedWindows) {
  const std::string tag = "<max-iterations value=\"50\" />";
  for (const char *order : {"0", "1", "2"})
    EXPECT_EQ(errorOf(replaced(exampleXml(), tag, tag + "<extrapolation-order value=\"" + order + "\" />")), "") << order;
  expectContains(errorOf(replaced(exampleXml(), tag, tag + "<extrapolation-order value=\"3\" />")),
                 {"value=\"3\" is out of range"});
  std::string first = replaced(exampleXml(), "<time-window-size value=\"0.001\" />",
                               "<time-window-size method=\"first-participant\" />");
  first = replaced(first, tag, tag + "\n<extrapolation-order value=\"1\" />");
  expectContains(errorOf(first), {"case.xml:" + std::to_string(lineOf(first, "<extrapolation-order")) + ":",
                                  "<extrapolation-order> needs windows of a fixed size",
                                  "<time-window-size value=\"0.01\"/>"});
}

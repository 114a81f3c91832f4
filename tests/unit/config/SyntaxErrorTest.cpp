// SPDX-License-Identifier: LGPL-3.0-or-later
// Errors found against the declarations: XML syntax, root, unknown and unsupported
// tags/attributes, missing and repeated tags. Every error names case.xml:<line>.
#include "ConfigTestSupport.hpp"

#include <gtest/gtest.h>

using namespace couplet::config::test;

namespace {
std::string at(const std::string &xml, const std::string &text) {
  return "case.xml:" + std::to_string(lineOf(xml, text)) + ":";
}
} // namespace

TEST(ConfigSyntaxError, MalformedXmlGivesLibxmlMessageWithLine) {
  const std::string xml = replaced(exampleXml(), "<provide-mesh name=\"Solid-Mesh\" />", "<provide-mesh name=\"Solid-Mesh\">");
  const std::string message = errorOf(xml);
  expectContains(message, {"not well-formed XML", "malformed XML", "case.xml:"});
  EXPECT_NE(message.find("provide-mesh"), std::string::npos) << message;
}

TEST(ConfigSyntaxError, WrongRootTagIsReported) {
  const std::string message = errorOf("<?xml version=\"1.0\"?>\n<precice-configurations/>\n");
  expectContains(message, {"case.xml:2:", "root tag is <precice-configurations>", "(did you mean 'precice-configuration'?)"});
}

TEST(ConfigSyntaxError, UnknownTagSuggestsTheClosestTag) {
  const std::string xml = replaced(exampleXml(), "<max-iterations value=\"50\" />",
                                   "<max-iterations value=\"50\" /><relative-convergance-measure/>");
  expectContains(errorOf(xml), {at(xml, "<relative-convergance-measure"), "unknown tag <relative-convergance-measure>",
                                "(did you mean 'relative-convergence-measure'?)"});
}

TEST(ConfigSyntaxError, UnknownAttributeSuggestsTheClosestAttribute) {
  const std::string xml = replaced(exampleXml(), "<exchange data=\"Force\" mesh=\"Solid-Mesh\" from=\"Fluid\" to=\"Solid\" />",
                                   "<exchange data=\"Force\" mesh=\"Solid-Mesh\" from=\"Fluid\" to=\"Solid\" initialise=\"true\" />");
  expectContains(errorOf(xml), {at(xml, "initialise="), "unknown attribute 'initialise'", "(did you mean 'initialize'?)"});
}

TEST(ConfigSyntaxError, PreciceTagsCoupletLacksAreNotSupportedYetWithAlternative) {
  const std::string rbf = replaced(exampleXml(), "<mapping:nearest-neighbor direction=\"read\"",
                                   "<mapping:rbf-thin-plate-splines direction=\"read\"");
  expectContains(errorOf(rbf), {at(rbf, "<mapping:rbf"), "<mapping:rbf-thin-plate-splines> is not supported yet",
                                "mapping:nearest-neighbor", "rbf-pum-direct"});
  const std::string mpi = replaced(exampleXml(), "<m2n:sockets", "<m2n:mpi");
  expectContains(errorOf(mpi), {"<m2n:mpi> is not supported yet", "use <m2n:sockets"});
  const std::string vtk = replaced(exampleXml(), "<export:vtu", "<export:vtk");
  expectContains(errorOf(vtk), {"<export:vtk> is not supported yet", "<export:vtu"});
  const std::string action = replaced(exampleXml(), "<provide-mesh name=\"Solid-Mesh\" />",
                                      "<provide-mesh name=\"Solid-Mesh\" /><action:multiply-by-area mesh=\"Solid-Mesh\"/>");
  expectContains(errorOf(action), {"<action:multiply-by-area> is not supported yet"});
  const std::string intra = replaced(exampleXml(), "<provide-mesh name=\"Solid-Mesh\" />",
                                     "<provide-mesh name=\"Solid-Mesh\" /><intra-comm:mpi/>");
  expectContains(errorOf(intra), {"<intra-comm:mpi> is not supported yet"});
  const std::string multi = replaced(exampleXml(), "<m2n:sockets", "<coupling-scheme:multi/><m2n:sockets");
  expectContains(errorOf(multi), {"<coupling-scheme:multi> is not supported yet"});
}

TEST(ConfigSyntaxError, MissingRequiredAttributeShowsASnippet) {
  const std::string xml = replaced(exampleXml(), "<read-data name=\"Force\" mesh=\"Solid-Mesh\" />", "<read-data name=\"Force\" />");
  expectContains(errorOf(xml), {at(xml, "<read-data name=\"Force\" />"), "<read-data> is missing the required attribute 'mesh'",
                                "<read-data name=\"Displacement\" mesh=\"Fluid-Mesh\"/>"});
}

TEST(ConfigSyntaxError, MissingRequiredTagShowsASnippet) {
  const std::string xml = replaced(exampleXml(), "<max-iterations value=\"50\" />", "");
  expectContains(errorOf(xml), {at(xml, "<coupling-scheme:serial-implicit>"), "needs <max-iterations> exactly once, found 0",
                                "<max-iterations value=\"50\"/>"});
}

TEST(ConfigSyntaxError, TooManyOccurrencesAreReported) {
  const std::string xml = replaced(exampleXml(), "<max-time value=\"5.0\" />", "<max-time value=\"5.0\" />\n<max-time value=\"6.0\" />");
  expectContains(errorOf(xml), {at(xml, "<max-time value=\"6.0\""), "too many <max-time>"});
  const std::string two = replaced(exampleXml(), "</acceleration:IQN-ILS>",
                                   "</acceleration:IQN-ILS>\n<acceleration:aitken><data name=\"Displacement\" mesh=\"Solid-Mesh\"/></acceleration:aitken>");
  expectContains(errorOf(two), {at(two, "<acceleration:aitken>"), "cannot be combined with <acceleration:IQN-ILS>"});
}

TEST(ConfigSyntaxError, ExplicitSchemesRejectIterationTags) {
  std::string xml = exampleXml();
  xml = replaced(xml, "<coupling-scheme:serial-implicit>", "<coupling-scheme:serial-explicit>");
  xml = replaced(xml, "</coupling-scheme:serial-implicit>", "</coupling-scheme:serial-explicit>");
  xml = replaced(xml, "<max-iterations value=\"50\" />", "<max-iterations value=\"50\" /><extrapolation-order value=\"1\" />");
  const std::string message = errorOf(xml);
  expectContains(message, {at(xml, "<max-iterations"), "<max-iterations> is only allowed in implicit coupling schemes",
                           "<relative-convergence-measure> is only allowed in implicit",
                           "<acceleration:IQN-ILS> is only allowed in implicit",
                           "<extrapolation-order> is only allowed in implicit", "serial-implicit"});
}

TEST(ConfigSyntaxError, ParallelSchemesRejectTheTimeWindowMethod) {
  std::string xml = exampleXml();
  xml = replaced(xml, "<coupling-scheme:serial-implicit>", "<coupling-scheme:parallel-implicit>");
  xml = replaced(xml, "</coupling-scheme:serial-implicit>", "</coupling-scheme:parallel-implicit>");
  xml = replaced(xml, "<time-window-size value=\"0.001\" />", "<time-window-size value=\"0.001\" method=\"first-participant\" />");
  expectContains(errorOf(xml), {at(xml, "method=\"first-participant\""),
                                "attribute 'method' of <time-window-size> is only available in serial coupling schemes"});
}

TEST(ConfigSyntaxError, AllErrorsOfAFileAreReportedTogetherOnePerLine) {
  std::string xml = exampleXml();
  xml = replaced(xml, "dimensions=\"2\"", "dimensions=\"two\"");
  xml = replaced(xml, "<max-time value=\"5.0\" />", "<max-tme value=\"5.0\" />");
  xml = replaced(xml, "limit=\"1e-4\"", "limit=\"-1\"");
  const std::string message = errorOf(xml);
  expectContains(message, {"has 4 errors:", at(xml, "dimensions=\"two\""), at(xml, "<max-tme"), at(xml, "limit=\"-1\"")});
  std::size_t lines = 0;
  for (char c : message) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, 4u) << message;  // header + one line per error
}

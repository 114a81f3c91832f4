// SPDX-License-Identifier: LGPL-3.0-or-later
// Declarations of <coupling-scheme:...> and its children (part of ConfigurationSchema).
#include "config/ConfigurationSchema.hpp"

namespace couplet::config {

namespace {

TagSpec valueTag(const std::string &name, AttributeSpec value, const std::string &doc, int minOccurs) {
  return TagSpec(name).doc(doc).occurs(minOccurs, 1).attribute(std::move(value));
}

AttributeSpec relativeLimit(const std::string &name) {
  return AttributeSpec::real(name).greaterThan(0).atMost(1).example("1e-4");
}

TagSpec measureTag(const std::string &name, const std::string &doc, std::vector<AttributeSpec> limits) {
  TagSpec tag(name);
  tag.doc(doc)
      .attribute(AttributeSpec::string("data").doc("Data whose change is measured; it must be exchanged in this "
                                                     "scheme.").example("Displacement"))
      .attribute(AttributeSpec::string("mesh").doc("Mesh the data is exchanged on.").example("Solid-Mesh"));
  for (auto &limit : limits) tag.attribute(std::move(limit));
  tag.attribute(AttributeSpec::boolean("strict").defaultValue("false").doc(
         "If true, the run stops with an error when this measure has not converged at max-iterations."))
      .attribute(AttributeSpec::boolean("suffices").defaultValue("false").doc(
          "If true, convergence of this measure alone suffices for the whole scheme."));
  return tag;
}

void addImplicitTags(TagSpec &scheme) {
  scheme.child(valueTag("min-iterations",
                        AttributeSpec::integer("value").atLeast(1).doc("Minimum number of iterations."),
                        "Iterate at least this often in every time window.", 0))
      .child(valueTag("max-iterations",
                      AttributeSpec::integer("value").atLeast(1).example("50").doc("Maximum number of iterations."),
                      "Move on to the next time window after this many iterations, converged or not.", 1))
      .child(measureTag("absolute-convergence-measure",
                        "Converged when the 2-norm of the change of the data between iterations is below limit.",
                        {AttributeSpec::real("limit").greaterThan(0).example("1e-6").doc("Absolute limit (> 0).")}))
      .child(measureTag("relative-convergence-measure",
                        "Converged when the change of the data between iterations, relative to the 2-norm of the "
                        "data, is below limit.",
                        {relativeLimit("limit").doc("Relative limit in (0, 1].")}))
      .child(measureTag("residual-relative-convergence-measure",
                        "Converged when the change of the data, relative to the change in the first iteration of "
                        "the time window, is below limit.",
                        {relativeLimit("limit").doc("Relative limit in (0, 1].")}))
      .child(measureTag("absolute-or-relative-convergence-measure",
                        "Converged when either the absolute or the relative criterion holds.",
                        {AttributeSpec::real("abs-limit").greaterThan(0).example("1e-6").doc("Absolute limit (> 0)."),
                         relativeLimit("rel-limit").doc("Relative limit in (0, 1].")}));
  for (auto &acceleration : ConfigurationSchema::accelerationTags()) scheme.child(std::move(acceleration));
  scheme.child(valueTag(
      "extrapolation-order",
      AttributeSpec::integer("value").atLeast(0).atMost(2).example("1").doc(
          "0: the last window's values; 1: linear, 2 x_n - x_{n-1}; 2: quadratic, "
          "3 x_n - 3 x_{n-1} + x_{n-2}."),
      "**Couplet extension** (preCICE v2 had it, v3 removed it). The first guess of every time window's data "
      "is extrapolated from the converged values of the last windows instead of repeating the last window's. "
      "A better first guess saves iterations when the data change smoothly from window to window; the "
      "quadratic guess is more accurate but amplifies the convergence noise of the last windows more. The first "
      "windows after the start or a restart use the order their history allows. Needs a fixed "
      "time-window-size.",
      0));
}

void rejectImplicitTags(TagSpec &scheme, bool serial) {
  const std::string reason = "is only allowed in implicit coupling schemes";
  const std::string fix = std::string("remove it, or iterate with <coupling-scheme:") +
                          (serial ? "serial" : "parallel") + "-implicit>";
  for (const char *name : {"min-iterations", "max-iterations", "absolute-convergence-measure",
                           "relative-convergence-measure", "residual-relative-convergence-measure",
                           "absolute-or-relative-convergence-measure", "extrapolation-order", "acceleration:*"})
    scheme.rejectChild(name, reason, fix);
}

} // namespace

TagSpec ConfigurationSchema::couplingSchemeTag(const std::string &type) {
  const bool serial = type.rfind("serial", 0) == 0;
  const bool implicit = type.find("implicit") != std::string::npos;
  std::string doc = serial ? "The two participants run one after the other (staggered): the first solves, sends, "
                             "the second solves with its data."
                           : "The two participants run at the same time and exchange at the end of each window.";
  doc += implicit ? " Each time window is iterated until the convergence measures are met (strong coupling)."
                  : " Each time window is solved once (weak coupling).";

  TagSpec timeWindowSize("time-window-size");
  timeWindowSize.doc("Size of the time windows.")
      .occurs(1, 1)
      .attribute(AttributeSpec::real("value").optional().greaterThan(0).example("0.01").doc(
          "Time window size; required with method 'fixed'."));
  if (serial) {
    timeWindowSize.attribute(AttributeSpec::choice("method", {"fixed", "first-participant"})
                                 .defaultValue("fixed")
                                 .doc("'fixed': the window size is 'value'; 'first-participant': the first "
                                      "participant's time step sets the window size."));
  } else {
    timeWindowSize.rejectAttribute("method", "is only available in serial coupling schemes",
                                   "remove it (parallel schemes use a fixed window size)");
  }

  TagSpec scheme("coupling-scheme:" + type);
  scheme.doc(doc)
      .child(TagSpec("participants")
                 .doc("The two coupled participants.")
                 .occurs(1, 1)
                 .attribute(AttributeSpec::string("first").doc("Participant that runs first.").example("Fluid"))
                 .attribute(AttributeSpec::string("second").doc("Participant that runs second.").example("Solid")))
      .child(std::move(timeWindowSize))
      .child(valueTag("max-time", AttributeSpec::real("value").greaterThan(0).example("5.0").doc("End time."),
                      "End of the simulation as a time; this or max-time-windows is required.", 0))
      .child(valueTag("max-time-windows",
                      AttributeSpec::integer("value").atLeast(1).example("100").doc("Number of windows."),
                      "End of the simulation as a number of time windows; this or max-time is required.", 0))
      .child(TagSpec("exchange")
                 .doc("Data sent from one participant to the other on a mesh at the end of every time window "
                      "(and iteration).")
                 .occurs(1, TagSpec::unbounded)
                 .attribute(AttributeSpec::string("data").doc("Data to send.").example("Force"))
                 .attribute(AttributeSpec::string("mesh").doc("Mesh on which the data is sent; one participant "
                                                              "provides it, the other receives it.")
                                .example("Solid-Mesh"))
                 .attribute(AttributeSpec::string("from").doc("Sending participant.").example("Fluid"))
                 .attribute(AttributeSpec::string("to").doc("Receiving participant.").example("Solid"))
                 .attribute(AttributeSpec::boolean("initialize").defaultValue("false").doc(
                     "Send initial values during initialize()."))
                 .attribute(AttributeSpec::boolean("substeps").defaultValue("true").doc(
                     "Send the values of all time steps inside the window, not only the last (needs "
                     "waveform-degree >= 1).")));
  if (implicit)
    addImplicitTags(scheme);
  else
    rejectImplicitTags(scheme, serial);
  return scheme;
}

} // namespace couplet::config

// SPDX-License-Identifier: LGPL-3.0-or-later
// BuildState: *BOUNDARY, *INITIAL CONDITIONS, *STEP, *STATIC, *DYNAMIC, *FREQUENCY, *DLOAD, *CLOAD,
// *NODE FILE, *NODE PRINT, *EL FILE, *RESTART, *END STEP.
#include "inp/InpField.hpp"
#include "inp/Suggest.hpp"
#include "model/BuildState.hpp"

#include <algorithm>

namespace couplet::solid::model {

using inp::InpBlock;
using inp::InpRecord;

namespace {

int requireDof(const InpBlock &block, const InpRecord &r, std::size_t index, const std::string &what)
{
  const std::string text = index < r.fields.size() ? r.fields[index] : "";
  if (!text.empty() && !inp::isInteger(text))
    throw SolidError(r.where, block.title() + ": '" + text + "' is not supported; give the degrees of freedom " +
                                  "as numbers 1..3, e.g. FIX, 1, 3");
  const int dof = inp::requireInt(block, r, index, what);
  if (dof < 1 || dof > 3)
    throw SolidError(r.where, block.title() + ": degree of freedom " + std::to_string(dof) +
                                  " is not supported; solid elements have dofs 1..3 (x, y, z)");
  return dof;
}

} // namespace

void BuildState::boundary(const InpBlock &block)
{
  auto &target = _step ? _step->boundaries : _model.boundaries;
  for (const auto &r : block.records) {
    requireAtMostFields(block, r, 4);
    const auto nodes = nodesOf(block, r, 0);
    const int first = requireDof(block, r, 1, "first degree of freedom");
    const int last = r.fields.size() > 2 && !r.fields[2].empty() ? requireDof(block, r, 2, "last degree of freedom")
                                                                  : first;
    if (last < first)
      throw SolidError(r.where, "*BOUNDARY: last dof " + std::to_string(last) + " is below first dof " +
                                    std::to_string(first));
    const double value = inp::optionalDouble(block, r, 3, "displacement").value_or(0.0);
    for (int n : nodes)
      for (int dof = first; dof <= last; ++dof) target.push_back(Boundary{n, dof, value, r.where});
  }
}

void BuildState::initialConditions(const InpBlock &block)
{
  if (block.records.empty())
    throw SolidError(block.where, block.title() + " needs data lines below it: node or node set, dof, velocity, "
                                                  "e.g. TIP, 2, 0.5");
  for (const auto &r : block.records) {
    requireAtMostFields(block, r, 3);
    const auto nodes = nodesOf(block, r, 0);
    const int dof = requireDof(block, r, 1, "degree of freedom");
    if (r.fields.size() < 3 || r.fields[2].empty())
      throw SolidError(r.where, block.title() + ": the velocity (field 3) is missing; write node or node set, "
                                                "dof, velocity");
    const double value = inp::requireDouble(block, r, 2, "velocity");
    for (int n : nodes) _model.initialVelocities.push_back(InitialVelocity{n, dof, value, r.where});
  }
}

void BuildState::step(const InpBlock &block)
{
  requireNoRecords(block);
  Step s;
  s.where = block.where;
  if (const auto *p = block.find("NLGEOM")) s.nlgeom = !p->hasValue || inp::toUpper(p->value) == "YES";
  if (const auto *p = block.find("INC")) {
    s.maxIncrements = inp::parameterInt(block, *p);
    if (s.maxIncrements < 1) throw SolidError(block.where, "*STEP: INC= must be at least 1");
  }
  _step = s;
  _stepHasProcedure = false;
}

void BuildState::incrementation(const InpBlock &block, Procedure procedure)
{
  if (_stepHasProcedure)
    throw SolidError(block.where, block.title() + ": the step at " + _step->where.str() +
                                      " already has a procedure; start a new *STEP for it");
  _stepHasProcedure = true;
  _step->procedure = procedure;
  Incrementation &inc = _step->incrementation;
  inc.direct = block.find("DIRECT") != nullptr;
  if (block.records.size() > 1)
    throw SolidError(block.records[1].where, block.title() + " takes one data line");
  std::optional<double> minimum;
  std::optional<double> maximum;
  if (!block.records.empty()) {
    const InpRecord &r = block.records.front();
    requireAtMostFields(block, r, 4);
    inc.initial = inp::optionalDouble(block, r, 0, "initial increment").value_or(1.0);
    inc.period = inp::optionalDouble(block, r, 1, "time period").value_or(1.0);
    minimum = inp::optionalDouble(block, r, 2, "minimum increment");
    maximum = inp::optionalDouble(block, r, 3, "maximum increment");
    if (inc.initial <= 0.0 || inc.period <= 0.0 || (minimum && *minimum <= 0.0) || (maximum && *maximum <= 0.0))
      throw SolidError(r.where, block.title() + ": increments and time period must be positive");
  }
  // ccx defaults: minimum = min(initial, 1e-5 * period), maximum = 1e30.
  inc.minimum = minimum.value_or(std::min(inc.initial, 1.0e-5 * inc.period));
  inc.maximum = maximum.value_or(1.0e30);
  if (const auto *p = block.find("ALPHA")) {
    const double alpha = inp::parameterDouble(block, *p);
    if (alpha < -1.0 / 3.0 || alpha > 0.0)
      throw SolidError(block.where, "*DYNAMIC: ALPHA=" + p->value + " is outside [-1/3, 0]; e.g. ALPHA=-0.05");
    _step->alpha = alpha;
  }
}

void BuildState::frequency(const InpBlock &block)
{
  if (_stepHasProcedure)
    throw SolidError(block.where, "*FREQUENCY: the step at " + _step->where.str() +
                                      " already has a procedure; start a new *STEP for it");
  _stepHasProcedure = true;
  _step->procedure = Procedure::Frequency;
  const InpRecord &r = requireOneRecord(block, "10 (the number of modes)");
  requireAtMostFields(block, r, 3);
  FrequencyRequest &f = _step->frequency;
  f.modes = inp::requireInt(block, r, 0, "number of modes");
  if (f.modes < 1) throw SolidError(r.where, "*FREQUENCY: the number of modes must be at least 1");
  f.lower = inp::optionalDouble(block, r, 1, "lower frequency");
  f.upper = inp::optionalDouble(block, r, 2, "upper frequency");
}

void BuildState::distributedLoad(const InpBlock &block)
{
  if (block.records.empty())
    throw SolidError(block.where, "*DLOAD needs data lines, e.g. EALL, GRAV, 9.81, 0., -1., 0. or FLAP, P2, 1.5");
  for (const auto &r : block.records) {
    const auto elements = elementsOf(block, r, 0);
    const std::string label = inp::toUpper(r.fields.size() > 1 ? r.fields[1] : "");
    if (label == "GRAV") {
      requireAtMostFields(block, r, 6);
      GravityLoad g;
      g.elements = elements;
      g.magnitude = inp::requireDouble(block, r, 2, "acceleration magnitude");
      for (std::size_t i = 0; i < 3; ++i)
        g.direction[i] = inp::requireDouble(block, r, 3 + i, std::string("direction ") + "xyz"[i]);
      if (g.direction == std::array<double, 3>{0.0, 0.0, 0.0})
        throw SolidError(r.where, "*DLOAD, GRAV: the direction (fields 4-6) must not be zero");
      g.where = r.where;
      _step->gravityLoads.push_back(std::move(g));
      continue;
    }
    const bool pressure = label.size() == 2 && label[0] == 'P' && label[1] >= '1' && label[1] <= '6';
    if (!pressure) {
      const std::vector<std::string> labels{"GRAV", "P1", "P2", "P3", "P4", "P5", "P6"};
      std::string message = "*DLOAD: load type '" + (r.fields.size() > 1 ? r.fields[1] : "") + "' is not supported";
      const std::string close = inp::closestMatch(label, labels);
      if (!close.empty() && close != label) message += "; did you mean " + close + "?";
      throw SolidError(r.where, message + "; use GRAV or P1..P6 (face pressure)");
    }
    requireAtMostFields(block, r, 3);
    const double value = inp::requireDouble(block, r, 2, "pressure");
    for (int e : elements) {
      _step->pressureLoads.push_back(PressureLoad{e, label[1] - '0', value, r.where});
      _faceRefs.push_back({{e, label[1] - '0'}, r.where, "*DLOAD"});
    }
  }
}

void BuildState::concentratedLoad(const InpBlock &block)
{
  if (block.records.empty()) throw SolidError(block.where, "*CLOAD needs data lines, e.g. TIP, 2, -1.5");
  for (const auto &r : block.records) {
    requireAtMostFields(block, r, 3);
    const auto nodes = nodesOf(block, r, 0);
    const int dof = requireDof(block, r, 1, "degree of freedom");
    const double value = inp::requireDouble(block, r, 2, "force");
    for (int n : nodes) _step->concentratedLoads.push_back(ConcentratedLoad{n, dof, value, r.where});
  }
}

void BuildState::output(const InpBlock &block, OutputRequest::Kind kind)
{
  OutputRequest out;
  out.kind = kind;
  out.where = block.where;
  if (const auto *p = block.find("NSET")) {
    out.nodeSet = inp::toUpper(p->value);
    if (!_model.nodeSets.count(out.nodeSet))
      throw SolidError(block.where, block.title() + ": node set " + p->value +
                                        " is not defined; define it above with *NSET, NSET=" + p->value);
  }
  if (const auto *p = block.find("FREQUENCY")) {
    out.frequency = inp::parameterInt(block, *p);
    if (out.frequency < 1) throw SolidError(block.where, block.title() + ": FREQUENCY= must be at least 1");
  }
  const std::vector<std::string> allowed = kind == OutputRequest::Kind::ElementFile
                                               ? std::vector<std::string>{"S", "E"}
                                               : std::vector<std::string>{"U", "V", "RF"};
  for (const auto &r : block.records)
    for (const auto &field : r.fields) {
      if (field.empty()) continue;
      const std::string v = inp::toUpper(field);
      if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
        std::string message = block.title() + ": output variable " + field + " is not supported";
        const std::string close = inp::closestMatch(v, allowed);
        if (!close.empty()) message += "; did you mean " + close + "?";
        throw SolidError(r.where, message + "; use " + inp::joinAlternatives(allowed));
      }
      if (std::find(out.variables.begin(), out.variables.end(), v) == out.variables.end())
        out.variables.push_back(v);
    }
  if (out.variables.empty())
    throw SolidError(block.where, block.title() + " needs a data line with the variables, e.g. " +
                                      inp::joinAlternatives(allowed, ", "));
  _step->outputs.push_back(std::move(out));
}

void BuildState::restart(const InpBlock &block)
{
  requireNoRecords(block);
  const bool write = block.find("WRITE") != nullptr;
  if (block.find("READ") != nullptr)
    throw SolidError(block.where, std::string("*RESTART, READ is not supported in the deck; ") +
                                      (write ? "drop READ and " : "remove this line and ") +
                                      "continue a run on the command line: couplet-solid JOB --restart [FILE]");
  if (!write)
    throw SolidError(block.where, "*RESTART needs WRITE; write *RESTART, WRITE, FREQUENCY=1 inside a *STATIC or "
                                  "*DYNAMIC step");
  if (!_step)
    throw SolidError(block.where, "*RESTART, WRITE is only allowed inside a step; put it between *STEP and "
                                  "*END STEP of the *STATIC or *DYNAMIC step whose increments it saves");
  if (_step->restart)
    throw SolidError(block.where, "*RESTART: the step at " + _step->where.str() + " already has one at " +
                                      _step->restart->where.str() + "; keep one *RESTART, WRITE per step");
  RestartRequest request;
  request.where = block.where;
  if (const auto *p = block.find("FREQUENCY")) {
    request.frequency = inp::parameterInt(block, *p);
    if (request.frequency < 1)
      throw SolidError(block.where, "*RESTART: FREQUENCY=" + p->value +
                                        " must be at least 1 (a restart file every N increments), e.g. "
                                        "FREQUENCY=10");
  }
  _step->restart = request;
}

void BuildState::endStep(const InpBlock &block)
{
  requireNoRecords(block);
  if (!_stepHasProcedure)
    throw SolidError(_step->where, "*STEP has no procedure; add *STATIC, *DYNAMIC or *FREQUENCY inside it");
  if (_step->restart && _step->procedure == Procedure::Frequency)
    throw SolidError(_step->restart->where, "*RESTART, WRITE is in a *FREQUENCY step (" + _step->where.str() +
                                                "), which has no increments to continue from; move it into a "
                                                "*STATIC or *DYNAMIC step");
  _model.steps.push_back(std::move(*_step));
  _step.reset();
}

} // namespace couplet::solid::model

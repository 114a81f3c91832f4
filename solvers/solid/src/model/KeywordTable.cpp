// SPDX-License-Identifier: LGPL-3.0-or-later
#include "model/KeywordTable.hpp"

#include "inp/InpField.hpp"
#include "inp/Suggest.hpp"
#include "model/ElementType.hpp"

namespace couplet::solid::model {

using inp::InpBlock;

const std::vector<KeywordSpec> &keywordTable()
{
  using F = ParameterForm;
  using P = KeywordPlace;
  static const std::vector<KeywordSpec> table = {
      {"HEADING", P::Model, {}, "free text describing the model"},
      {"NODE", P::Model, {{"NSET", F::Value, false, {}, "also add the nodes to this set"}}, "id, x, y, z"},
      {"ELEMENT",
       P::Model,
       {{"TYPE", F::Value, true, elementTypeNames(), "element type"},
        {"ELSET", F::Value, false, {}, "also add the elements to this set"}},
       "id, node ids"},
      {"NSET",
       P::Model,
       {{"NSET", F::Value, true, {}, "set name"}, {"GENERATE", F::Flag, false, {}, "data: start, end, step"}},
       "node ids or set names"},
      {"ELSET",
       P::Model,
       {{"ELSET", F::Value, true, {}, "set name"}, {"GENERATE", F::Flag, false, {}, "data: start, end, step"}},
       "element ids or set names"},
      {"SURFACE",
       P::Model,
       {{"NAME", F::Value, true, {}, "surface name"}, {"TYPE", F::Value, false, {"ELEMENT"}, "element faces"}},
       "element or element set, S1..S6"},
      {"MATERIAL", P::Model, {{"NAME", F::Value, true, {}, "material name"}}, "starts a material"},
      {"ELASTIC", P::Model, {{"TYPE", F::Value, false, {"ISO"}, "isotropic"}}, "E, nu"},
      {"DENSITY", P::Model, {}, "rho"},
      {"SOLID SECTION",
       P::Model,
       {{"ELSET", F::Value, true, {}, "elements"}, {"MATERIAL", F::Value, true, {}, "material name"}},
       "assigns a material"},
      {"BOUNDARY", P::Anywhere, {}, "node or node set, first dof, last dof, value"},
      {"INITIAL CONDITIONS",
       P::Model,
       {{"TYPE", F::Value, true, {"VELOCITY"}, "VELOCITY: nodal velocities at the start of a *DYNAMIC step"}},
       "node or node set, dof, velocity"},
      {"STEP",
       P::Model,
       {{"NLGEOM", F::FlagOrValue, false, {"YES", "NO"}, "geometrically nonlinear"},
        {"INC", F::Value, false, {}, "maximum number of increments (default 100)"}},
       "starts a step"},
      {"STATIC", P::Step, {{"DIRECT", F::Flag, false, {}, "fixed increments"}},
       "initial increment, period, minimum, maximum"},
      {"DYNAMIC",
       P::Step,
       {{"DIRECT", F::Flag, false, {}, "fixed increments"},
        {"ALPHA", F::Value, false, {}, "HHT alpha in [-1/3, 0], default -0.05"}},
       "initial increment, period, minimum, maximum"},
      {"FREQUENCY", P::Step, {}, "number of modes, lower and upper frequency"},
      {"DLOAD", P::Step, {}, "element or set, GRAV, g, nx, ny, nz | element or set, Px, p"},
      {"CLOAD", P::Step, {}, "node or node set, dof, value"},
      {"NODE FILE",
       P::Step,
       {{"NSET", F::Value, false, {}, "restrict to a node set"},
        {"FREQUENCY", F::Value, false, {}, "every Nth increment"}},
       "U, V, RF"},
      {"NODE PRINT",
       P::Step,
       {{"NSET", F::Value, true, {}, "node set to print"}, {"FREQUENCY", F::Value, false, {}, "every Nth increment"}},
       "U, V, RF"},
      {"EL FILE", P::Step, {{"FREQUENCY", F::Value, false, {}, "every Nth increment"}}, "S, E"},
      {"RESTART",
       P::Anywhere,
       {{"WRITE", F::Flag, false, {}, "write the restart file <job>.restart"},
        {"READ", F::Flag, false, {}, "refused: use couplet-solid JOB --restart"},
        {"FREQUENCY", F::Value, false, {}, "every Nth increment (default 1)"}},
       "restart file (inside a *STATIC or *DYNAMIC step)"},
      {"END STEP", P::Step, {}, "ends a step"},
  };
  return table;
}

const KeywordSpec &lookUpKeyword(const InpBlock &block)
{
  std::vector<std::string> names;
  for (const auto &spec : keywordTable()) {
    if (spec.keyword == block.keyword) return spec;
    names.push_back("*" + spec.keyword);
  }
  names.emplace_back("*INCLUDE");
  std::string message = block.title() + " is not supported";
  const std::string close = inp::closestMatch(block.title(), names);
  if (!close.empty()) message += "; did you mean " + close + "?";
  throw SolidError(block.where, message + "; supported keywords: " + inp::joinAlternatives(names, ", "));
}

namespace {

std::string choiceError(const InpBlock &block, const ParameterSpec &spec, const std::string &value)
{
  std::string message = block.title() + ": " + spec.name + "=" + value + " is not supported";
  const std::string close = inp::closestMatch(inp::toUpper(value), spec.choices);
  if (!close.empty()) message += "; did you mean " + spec.name + "=" + close + "?";
  return message + "; use " + inp::joinAlternatives(spec.choices);
}

} // namespace

void checkParameters(const InpBlock &block, const KeywordSpec &spec)
{
  std::vector<std::string> names;
  for (const auto &p : spec.parameters) names.push_back(p.name);
  for (const auto &given : block.parameters) {
    const ParameterSpec *match = nullptr;
    for (const auto &p : spec.parameters)
      if (p.name == given.name) match = &p;
    if (!match) {
      std::string message = block.title() + ": parameter " + given.name + " is not supported";
      const std::string close = inp::closestMatch(given.name, names);
      if (!close.empty()) message += "; did you mean " + close + "?";
      message += names.empty() ? "; this keyword takes no parameters"
                               : "; supported parameters: " + inp::joinAlternatives(names, ", ");
      throw SolidError(block.where, message);
    }
    if (match->form == ParameterForm::Flag && given.hasValue)
      throw SolidError(block.where, block.title() + ": " + given.name + " takes no value; write just " +
                                        given.name);
    if (match->form == ParameterForm::Value && (!given.hasValue || given.value.empty()))
      throw SolidError(block.where, block.title() + ": " + given.name + " needs a value; write " + given.name +
                                        "=...");
    if (given.hasValue && !match->choices.empty()) {
      bool known = false;
      for (const auto &c : match->choices) known = known || c == inp::toUpper(given.value);
      if (!known) throw SolidError(block.where, choiceError(block, *match, given.value));
    }
  }
  for (const auto &p : spec.parameters)
    if (p.required && !block.find(p.name))
      throw SolidError(block.where, block.title() + " needs " + p.name + "=<" + p.doc + ">; write " +
                                        block.title() + ", " + p.name + "=...");
}

} // namespace couplet::solid::model

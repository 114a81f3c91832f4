// SPDX-License-Identifier: LGPL-3.0-or-later
#include "model/BuildState.hpp"

#include "inp/InpField.hpp"
#include "inp/Suggest.hpp"

#include <algorithm>

namespace couplet::solid::model {

using inp::InpBlock;
using inp::InpRecord;

void requireAtMostFields(const InpBlock &block, const InpRecord &record, std::size_t count)
{
  for (std::size_t i = count; i < record.fields.size(); ++i)
    if (!record.fields[i].empty())
      throw SolidError(record.where, block.title() + ": field " + std::to_string(i + 1) + " ('" +
                                         record.fields[i] + "') is not supported; this line takes at most " +
                                         std::to_string(count) + " fields");
}

void requireNoRecords(const InpBlock &block)
{
  if (!block.records.empty())
    throw SolidError(block.records.front().where,
                     block.title() + " takes no data lines; this line must start with '*' or '**'");
}

const InpRecord &requireOneRecord(const InpBlock &block, const std::string &example)
{
  if (block.records.empty())
    throw SolidError(block.where, block.title() + " needs a data line below it, e.g. " + example);
  if (block.records.size() > 1)
    throw SolidError(block.records[1].where, block.title() + " takes one data line; found " +
                                                 std::to_string(block.records.size()));
  return block.records.front();
}

std::string upperValue(const InpBlock &block, const std::string &name)
{
  const auto *p = block.find(name);
  return p ? inp::toUpper(p->value) : std::string();
}

void BuildState::apply(const InpBlock &block)
{
  const KeywordSpec &spec = lookUpKeyword(block);
  checkParameters(block, spec);
  checkPlace(block, spec);
  const std::string &k = block.keyword;
  if (k != "ELASTIC" && k != "DENSITY") _material = nullptr; // material() sets it again
  if (k == "HEADING") heading(block);
  else if (k == "NODE") node(block);
  else if (k == "ELEMENT") element(block);
  else if (k == "NSET") nodeSet(block);
  else if (k == "ELSET") elementSet(block);
  else if (k == "SURFACE") surface(block);
  else if (k == "MATERIAL") material(block);
  else if (k == "ELASTIC") elastic(block);
  else if (k == "DENSITY") density(block);
  else if (k == "SOLID SECTION") solidSection(block);
  else if (k == "BOUNDARY") boundary(block);
  else if (k == "INITIAL CONDITIONS") initialConditions(block);
  else if (k == "STEP") step(block);
  else if (k == "STATIC") incrementation(block, Procedure::Static);
  else if (k == "DYNAMIC") incrementation(block, Procedure::Dynamic);
  else if (k == "FREQUENCY") frequency(block);
  else if (k == "DLOAD") distributedLoad(block);
  else if (k == "CLOAD") concentratedLoad(block);
  else if (k == "NODE FILE") output(block, OutputRequest::Kind::NodeFile);
  else if (k == "NODE PRINT") output(block, OutputRequest::Kind::NodePrint);
  else if (k == "EL FILE") output(block, OutputRequest::Kind::ElementFile);
  else if (k == "RESTART") restart(block);
  else if (k == "END STEP") endStep(block);
  else throw SolidError(block.where, block.title() + " is in the keyword table but has no reader");
}

void BuildState::checkPlace(const InpBlock &block, const KeywordSpec &spec) const
{
  if (spec.place == KeywordPlace::Step && !_step)
    throw SolidError(block.where, block.title() + " is only allowed inside a step; put it between *STEP and "
                                                  "*END STEP");
  if (spec.place == KeywordPlace::Model && _step)
    throw SolidError(block.where, block.title() + " belongs to the model definition, not inside the *STEP at " +
                                      _step->where.str() + "; move it above the *STEP or close the step with "
                                                           "*END STEP");
}

std::vector<int> BuildState::nodesOf(const InpBlock &block, const InpRecord &record, std::size_t index)
{
  const std::string field = index < record.fields.size() ? record.fields[index] : "";
  if (field.empty()) throw SolidError(record.where, block.title() + ": node or node set (field 1) is missing");
  if (inp::isInteger(field)) {
    const int id = inp::requireInt(block, record, index, "node");
    _nodeRefs.push_back({id, record.where, block.title()});
    return {id};
  }
  const std::string name = inp::toUpper(field);
  const auto it = _model.nodeSets.find(name);
  if (it == _model.nodeSets.end()) {
    std::vector<std::string> names;
    for (const auto &s : _model.nodeSets) names.push_back(s.first);
    std::string message = block.title() + ": node set " + field + " is not defined";
    const std::string close = inp::closestMatch(name, names);
    if (!close.empty()) message += "; did you mean " + close + "?";
    throw SolidError(record.where, message + "; define it above with *NSET, NSET=" + field);
  }
  return it->second.nodes;
}

std::vector<int> BuildState::elementsOf(const InpBlock &block, const InpRecord &record, std::size_t index)
{
  const std::string field = index < record.fields.size() ? record.fields[index] : "";
  if (field.empty())
    throw SolidError(record.where, block.title() + ": element or element set (field 1) is missing");
  if (inp::isInteger(field)) {
    const int id = inp::requireInt(block, record, index, "element");
    _elementRefs.push_back({id, record.where, block.title()});
    return {id};
  }
  const std::string name = inp::toUpper(field);
  const auto it = _model.elementSets.find(name);
  if (it == _model.elementSets.end()) {
    std::vector<std::string> names;
    for (const auto &s : _model.elementSets) names.push_back(s.first);
    std::string message = block.title() + ": element set " + field + " is not defined";
    const std::string close = inp::closestMatch(name, names);
    if (!close.empty()) message += "; did you mean " + close + "?";
    throw SolidError(record.where, message + "; define it above with *ELSET, ELSET=" + field);
  }
  return it->second.elements;
}

void BuildState::addNodes(const std::string &set, const std::vector<int> &ids, const SourceLine &where)
{
  auto &s = _model.nodeSets[set];
  if (s.name.empty()) s = NodeSet{set, {}, where};
  for (int id : ids)
    if (std::find(s.nodes.begin(), s.nodes.end(), id) == s.nodes.end()) s.nodes.push_back(id);
}

void BuildState::addElements(const std::string &set, const std::vector<int> &ids, const SourceLine &where)
{
  auto &s = _model.elementSets[set];
  if (s.name.empty()) s = ElementSet{set, {}, where};
  for (int id : ids)
    if (std::find(s.elements.begin(), s.elements.end(), id) == s.elements.end()) s.elements.push_back(id);
}

Model BuildState::finish()
{
  if (_step)
    throw SolidError(_step->where, "*STEP has no *END STEP; add *END STEP after the step's keywords");
  checkReferences();
  checkSections();
  checkMaterials();
  return std::move(_model);
}

void BuildState::checkReferences() const
{
  for (const auto &e : _model.elements)
    for (int n : e.nodes)
      if (!_model.nodeIndex.count(n))
        throw SolidError(e.where, "*ELEMENT: element " + std::to_string(e.id) + " refers to node " +
                                      std::to_string(n) + ", which no *NODE defines");
  for (const auto &r : _nodeRefs)
    if (!_model.nodeIndex.count(r.id))
      throw SolidError(r.where, r.context + ": node " + std::to_string(r.id) + " is not defined by any *NODE");
  for (const auto &r : _elementRefs)
    if (!_model.elementIndex.count(r.id))
      throw SolidError(r.where, r.context + ": element " + std::to_string(r.id) +
                                    " is not defined by any *ELEMENT");
  for (const auto &r : _faceRefs) {
    const auto it = _model.elementIndex.find(r.face.element);
    if (it == _model.elementIndex.end())
      throw SolidError(r.where, r.context + ": element " + std::to_string(r.face.element) +
                                    " is not defined by any *ELEMENT");
    const Element &e = _model.elements[it->second];
    if (r.face.face > facesPerElement(e.type))
      throw SolidError(r.where, r.context + ": element " + std::to_string(e.id) + " is a " +
                                    elementTypeName(e.type) + " with faces 1.." +
                                    std::to_string(facesPerElement(e.type)) + "; face " +
                                    std::to_string(r.face.face) + " does not exist");
  }
}

void BuildState::checkSections() const
{
  std::unordered_map<int, const SolidSection *> owner;
  for (const auto &s : _model.sections) {
    const auto set = _model.elementSets.find(s.elset);
    if (set == _model.elementSets.end())
      throw SolidError(s.where, "*SOLID SECTION: element set " + s.elset + " is not defined; define it with "
                                                                          "*ELSET or ELSET= on *ELEMENT");
    if (!_model.materials.count(s.material)) {
      std::vector<std::string> names;
      for (const auto &m : _model.materials) names.push_back(m.first);
      std::string message = "*SOLID SECTION: material " + s.material + " is not defined";
      const std::string close = inp::closestMatch(s.material, names);
      if (!close.empty()) message += "; did you mean " + close + "?";
      throw SolidError(s.where, message + "; define it with *MATERIAL, NAME=" + s.material);
    }
    for (int e : set->second.elements) {
      const auto [it, fresh] = owner.emplace(e, &s);
      if (!fresh)
        throw SolidError(s.where, "*SOLID SECTION: element " + std::to_string(e) +
                                      " already has the section at " + it->second->where.str());
    }
  }
  for (const auto &e : _model.elements)
    if (!owner.count(e.id))
      throw SolidError(e.where, "*ELEMENT: element " + std::to_string(e.id) +
                                    " has no material; add it to an element set with a *SOLID SECTION, "
                                    "ELSET=..., MATERIAL=...");
}

void BuildState::checkMaterials() const
{
  const Step *needsMass = nullptr;
  for (const auto &s : _model.steps)
    if (!needsMass && (s.procedure != Procedure::Static || !s.gravityLoads.empty())) needsMass = &s;
  for (const auto &[name, m] : _model.materials) {
    if (!m.youngsModulus)
      throw SolidError(m.where, "*MATERIAL, NAME=" + name + " has no *ELASTIC; add *ELASTIC with E, nu below it");
    if (needsMass && !m.density)
      throw SolidError(m.where, "*MATERIAL, NAME=" + name + " has no *DENSITY, which the step at " +
                                    needsMass->where.str() + " needs (mass); add *DENSITY with rho below it");
  }
}

} // namespace couplet::solid::model

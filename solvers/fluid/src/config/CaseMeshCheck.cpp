// SPDX-License-Identifier: LGPL-3.0-or-later
#include "config/CaseMeshCheck.hpp"

#include "common/Suggest.hpp"

#include <map>
#include <string>
#include <vector>

namespace couplet::fluid::config {

using couplet::common::didYouMean;
using couplet::common::joinNames;
using couplet::common::suggest;
namespace {

using mesh::PatchType;
using mesh::PolyMesh;

std::string typeWord(PatchType t)
{
  switch (t) {
  case PatchType::Patch: return "patch";
  case PatchType::Wall: return "wall";
  case PatchType::Empty: return "empty";
  case PatchType::Symmetry: return "symmetry";
  }
  return "patch";
}

/// A condition that fits a patch of this type, to paste into `boundary:`.
std::string suggestedCondition(PatchType t)
{
  switch (t) {
  case PatchType::Wall: return "{velocity: no-slip}";
  case PatchType::Empty: return "empty";
  case PatchType::Symmetry: return "slip";
  case PatchType::Patch: break;
  }
  return "{velocity: zero-gradient}";
}

class MeshCheck {
public:
  MeshCheck(const CaseConfig &c, const PolyMesh &m) : _case(c), _mesh(m)
  {
    for (const mesh::Patch &p : m.patches()) {
      _names.push_back(p.name);
      _types[p.name] = p.type;
    }
  }

  void run()
  {
    for (const auto &[name, line] : _case.mesh.patchTypeLines)
      expectPatch(name, line, "'mesh.patch-types' gives a type for '" + name + "'",
                  "correct the name, or name the physical surface in the .geo: `Physical Surface(\"" + name +
                      "\") = {...};`");
    boundary();
    if (_case.motion)
      motion(*_case.motion);
    for (const auto &[group, patches] : _case.output.forces)
      for (const std::string &p : patches)
        expectPatch(p, _case.lineOf("output.forces." + group),
                    "'output.forces." + group + "' names '" + p + "'", "correct the name");
    if (_case.pimple.referenceCell >= _mesh.cellCount())
      throw FluidError(_case.lineOf("pimple.reference-cell"),
                       "'pimple.reference-cell' is " + std::to_string(_case.pimple.referenceCell) + ", but the mesh " +
                           _mesh.source() + " has " + std::to_string(_mesh.cellCount()) + " cells (0 .. " +
                           std::to_string(_mesh.cellCount() - 1) + "); write e.g. `reference-cell: 0`");
  }

private:
  void expectPatch(const std::string &name, const SourceLine &where, const std::string &what,
                   const std::string &fix) const
  {
    if (_types.count(name))
      return;
    throw FluidError(where, what + ", which is no patch of the mesh " + _mesh.source() +
                                suggest(name, _names, "its patches are: " + joinNames(_names) + "; " + fix));
  }

  /// "  a: x\n  b: y" for the patches missing from a map, all at once.
  void expectAll(const std::vector<std::string> &missing, const std::string &key,
                 std::string (*condition)(PatchType)) const
  {
    if (missing.empty())
      return;
    std::string lines;
    for (const std::string &p : missing)
      lines += "\n    " + p + ": " + condition(_types.at(p));
    throw FluidError(_case.lineOf(key), "'" + key + "' has no entry for " +
                                            (missing.size() == 1 ? "the patch " : "the patches ") +
                                            joinNames(missing) + " of the mesh " + _mesh.source() +
                                            "; every patch needs one: add under `" + key + ":`" + lines);
  }

  void boundary() const
  {
    for (const auto &[name, bc] : _case.boundary)
      expectPatch(name, bc.where, "'boundary' has an entry '" + name + "'",
                  "rename the entry or remove it");
    std::vector<std::string> missing;
    for (const std::string &p : _names)
      if (!_case.boundary.count(p))
        missing.push_back(p);
    expectAll(missing, "boundary", suggestedCondition);

    for (const auto &[name, bc] : _case.boundary) {
      const PatchType type = _types.at(name);
      const bool empty = bc.velocity.type == VelocityBc::Type::Empty;
      if (type == PatchType::Empty && !empty)
        throw FluidError(bc.where, "'boundary." + name + "': the mesh patch '" + name +
                                       "' is of type empty (the front or back of a 2D mesh), so its condition "
                                       "must be empty too; write `" + name + ": empty`");
      if (type != PatchType::Empty && empty)
        throw FluidError(bc.where, "'boundary." + name + "' is empty, but the mesh patch '" + name + "' is of type " +
                                       typeWord(type) + "; give it a condition, e.g. `" + name + ": " +
                                       suggestedCondition(type) +
                                       "`, or make the patch empty (Gmsh: `patch-types: {" + name +
                                       ": empty}`; OpenFOAM: `type empty;` in constant/polyMesh/boundary)");
      if (type == PatchType::Wall && bc.velocity.type == VelocityBc::Type::ParabolicInflow)
        throw FluidError(bc.velocity.where, "'boundary." + name + ".velocity' is a parabolic-inflow, but the mesh "
                                                "patch '" + name + "' is a wall; write `velocity: no-slip`, or "
                                                "make the patch an inlet of type patch");
      if (type == PatchType::Symmetry && bc.velocity.type != VelocityBc::Type::Slip)
        throw FluidError(bc.velocity.where, "'boundary." + name + "': the mesh patch '" + name +
                                                "' is a symmetry plane, which needs zero normal velocity and "
                                                "no shear; write `" + name + ": slip`");
    }
  }

  static std::string suggestedDisplacement(PatchType) { return "fixed"; }

  void motion(const MotionConfig &m) const
  {
    for (const auto &[name, bc] : m.boundary)
      expectPatch(name, bc.where, "'mesh-motion.boundary' has an entry '" + name + "'",
                  "rename the entry or remove it");
    std::vector<std::string> missing;
    for (const std::string &p : _names)
      if (_types.at(p) != PatchType::Empty && !m.boundary.count(p))
        missing.push_back(p);
    expectAll(missing, "mesh-motion.boundary", suggestedDisplacement);
    for (const auto &[name, bc] : m.boundary) {
      const bool emptyPatch = _types.at(name) == PatchType::Empty;
      const bool empty = bc.type == MotionBc::Type::Empty;
      if (emptyPatch != empty)
        throw FluidError(bc.where, "'mesh-motion.boundary." + name + "' is " + (empty ? "" : "not ") +
                                       "empty, but the mesh patch '" + name + "' is of type " +
                                       typeWord(_types.at(name)) + "; write `" + name + ": " +
                                       (emptyPatch ? "empty" : "fixed") + "`" +
                                       (emptyPatch ? " or leave the entry out" : ""));
    }
    for (const std::string &p : m.distancePatches)
      expectPatch(p, _case.lineOf("mesh-motion.distance-patches"),
                  "'mesh-motion.distance-patches' names '" + p + "'", "correct the name");
  }

  const CaseConfig &_case;
  const PolyMesh &_mesh;
  std::vector<std::string> _names;
  std::map<std::string, PatchType> _types;
};

} // namespace

void checkAgainstMesh(const CaseConfig &config, const mesh::PolyMesh &mesh) { MeshCheck(config, mesh).run(); }

} // namespace couplet::fluid::config

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "inp/InpBlock.hpp"
#include "model/KeywordTable.hpp"
#include "model/Model.hpp"

#include <optional>
#include <string>
#include <vector>

namespace couplet::solid::model {

/// The state of ModelBuilder while it walks the blocks in file order (internal).
/// Mesh and material keywords are in MeshKeywords.cpp, step keywords in
/// StepKeywords.cpp, dispatch and the final consistency checks in BuildState.cpp.
class BuildState final {
public:
  /// Checks the keyword and its parameters, then reads the block into the model.
  void apply(const inp::InpBlock &block);
  /// Checks every reference (nodes, elements, sets, materials, faces) and returns the model.
  Model finish();

private:
  /// A reference to an id that must exist when the deck is complete.
  struct Reference {
    int id;
    SourceLine where;
    std::string context; ///< "*BOUNDARY" etc.
  };
  struct FaceReference {
    ElementFace face;
    SourceLine where;
    std::string context;
  };

  Model _model;
  std::optional<Step> _step;  ///< the open *STEP
  bool _stepHasProcedure = false;
  Material *_material = nullptr; ///< the *MATERIAL that *ELASTIC / *DENSITY belong to
  std::vector<Reference> _nodeRefs;
  std::vector<Reference> _elementRefs;
  std::vector<FaceReference> _faceRefs;

  // MeshKeywords.cpp
  void heading(const inp::InpBlock &block);
  void node(const inp::InpBlock &block);
  void element(const inp::InpBlock &block);
  void nodeSet(const inp::InpBlock &block);
  void elementSet(const inp::InpBlock &block);
  void surface(const inp::InpBlock &block);
  void material(const inp::InpBlock &block);
  void elastic(const inp::InpBlock &block);
  void density(const inp::InpBlock &block);
  void solidSection(const inp::InpBlock &block);

  // StepKeywords.cpp
  void boundary(const inp::InpBlock &block);
  void initialConditions(const inp::InpBlock &block);
  void step(const inp::InpBlock &block);
  void incrementation(const inp::InpBlock &block, Procedure procedure);
  void frequency(const inp::InpBlock &block);
  void distributedLoad(const inp::InpBlock &block);
  void concentratedLoad(const inp::InpBlock &block);
  void output(const inp::InpBlock &block, OutputRequest::Kind kind);
  void restart(const inp::InpBlock &block);
  void endStep(const inp::InpBlock &block);

  // BuildState.cpp: shared helpers
  void checkPlace(const inp::InpBlock &block, const KeywordSpec &spec) const;
  /// Node ids of a data field that is a node id or a node set name.
  std::vector<int> nodesOf(const inp::InpBlock &block, const inp::InpRecord &record, std::size_t index);
  /// Element ids of a data field that is an element id or an element set name.
  std::vector<int> elementsOf(const inp::InpBlock &block, const inp::InpRecord &record, std::size_t index);
  void addNodes(const std::string &set, const std::vector<int> &ids, const SourceLine &where);
  void addElements(const std::string &set, const std::vector<int> &ids, const SourceLine &where);
  void checkReferences() const;
  void checkSections() const;
  void checkMaterials() const;
};

/// @throw SolidError when @p record has non-blank fields beyond the first @p count.
void requireAtMostFields(const inp::InpBlock &block, const inp::InpRecord &record, std::size_t count);
/// @throw SolidError when @p block has data lines.
void requireNoRecords(const inp::InpBlock &block);
/// @throw SolidError unless @p block has exactly one data line; returns it.
const inp::InpRecord &requireOneRecord(const inp::InpBlock &block, const std::string &example);
/// Upper-case value of parameter @p name, or "" when absent.
std::string upperValue(const inp::InpBlock &block, const std::string &name);

} // namespace couplet::solid::model

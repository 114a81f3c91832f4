// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "model/Material.hpp"
#include "model/Mesh.hpp"
#include "model/Step.hpp"

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace couplet::solid::model {

/// Everything a .inp deck describes, checked for consistency: every element node, set
/// member, section material and load target exists; every element has a section.
/// Names (sets, surfaces, materials) are upper case keys.
struct Model {
  std::string heading; ///< *HEADING lines joined with '\n'
  std::vector<Node> nodes;
  std::unordered_map<int, std::size_t> nodeIndex; ///< node id -> index into nodes
  std::vector<Element> elements;
  std::unordered_map<int, std::size_t> elementIndex; ///< element id -> index into elements
  std::map<std::string, NodeSet> nodeSets;
  std::map<std::string, ElementSet> elementSets;
  std::map<std::string, Surface> surfaces;
  std::map<std::string, Material> materials;
  std::vector<SolidSection> sections;
  std::vector<Boundary> boundaries; ///< *BOUNDARY in the model definition (before any *STEP)
  std::vector<InitialVelocity> initialVelocities; ///< *INITIAL CONDITIONS, TYPE=VELOCITY
  std::vector<Step> steps;
};

} // namespace couplet::solid::model

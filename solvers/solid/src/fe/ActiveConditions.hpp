// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "element/CellType.hpp"
#include "fe/DofMap.hpp"
#include "model/Model.hpp"

#include <Eigen/Core>

#include <map>
#include <utility>
#include <vector>

namespace couplet::solid::fe {

/// The boundary conditions and loads in force in one step, with ccx's default OP=MOD
/// carry-over: those of the model definition and of all steps up to and including the
/// step apply; a later entry for the same node and dof (CLOAD, BOUNDARY), element and face
/// (P) or element (GRAV) replaces an earlier one.
struct ActiveConditions {
  std::map<int, double> prescribed;               ///< dof -> value
  std::map<int, double> concentrated;             ///< dof -> value
  std::map<std::pair<int, int>, double> pressure; ///< (element id, face) -> p
  /// element id -> (the *DLOAD entry, acceleration vector magnitude * unit direction)
  std::map<int, std::pair<const model::GravityLoad *, Eigen::Vector3d>> gravity;

  /// @param step 0-based index into Model::steps (all earlier steps are included)
  /// @throws SolidError for a GRAV load with a zero direction.
  static ActiveConditions of(const model::Model &model, const DofMap &dofs, std::size_t step);
};

/// The *MATERIAL of every element (index into Model::elements), from *SOLID SECTION.
std::vector<const model::Material *> elementMaterials(const model::Model &model);

/// The node coordinates of element @p e in element node order.
element::NodeCoordinates elementCoordinates(const model::Model &model, const model::Element &e);

} // namespace couplet::solid::fe

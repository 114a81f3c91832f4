// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/StructuralSystem.hpp"
#include "model/Mesh.hpp"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace couplet::solid::analysis {

/// The loads a coupling adapter sets on the structure, on top of the deck's: nodal forces
/// and uniform face pressures, each call replacing the previous ones, checked against the
/// model (unknown node, element or face number: SolidError naming it).
class CouplingLoads final {
public:
  /// @pre @p system outlives this object.
  explicit CouplingLoads(const StructuralSystem &system);

  /// force(i) acts on node nodes[i] (ids).
  void setNodalForces(const std::vector<int> &nodes,
                      const Eigen::Matrix<double, Eigen::Dynamic, 3> &forces);
  /// Uniform pressure p[i] on faces[i] (positive pushes into the element; follower under
  /// NLGEOM kinematics).
  void setFacePressures(const std::vector<model::ElementFace> &faces,
                        const std::vector<double> &pressures);

  /// The load vector over all dofs at displacement @p u (pressures follow u).
  Eigen::VectorXd force(const Eigen::VectorXd &u) const;

private:
  const StructuralSystem &_system;
  Eigen::VectorXd _force;
  std::vector<std::pair<model::ElementFace, double>> _pressures;
};

} // namespace couplet::solid::analysis

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/CouplingLoads.hpp"

#include "element/ReferenceElement.hpp"
#include "util/SolidError.hpp"

namespace couplet::solid::analysis {

CouplingLoads::CouplingLoads(const StructuralSystem &system)
    : _system(system), _force(Eigen::VectorXd::Zero(system.dofCount()))
{
}

void CouplingLoads::setNodalForces(const std::vector<int> &nodes,
                                   const Eigen::Matrix<double, Eigen::Dynamic, 3> &forces)
{
  if (static_cast<Eigen::Index>(nodes.size()) != forces.rows()) {
    throw SolidError("setNodalForces: " + std::to_string(nodes.size()) + " nodes but " +
                     std::to_string(forces.rows()) + " force rows");
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(_system.dofCount());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (_system.model().nodeIndex.count(nodes[i]) == 0) {
      throw SolidError("setNodalForces: node " + std::to_string(nodes[i]) +
                       " is not in the deck's *NODE list");
    }
    for (int c = 0; c < 3; ++c) {
      f(_system.dofs().dofOfNode(nodes[i], c)) += forces(static_cast<Eigen::Index>(i), c);
    }
  }
  _force = std::move(f);
}

void CouplingLoads::setFacePressures(const std::vector<model::ElementFace> &faces,
                                     const std::vector<double> &pressures)
{
  if (faces.size() != pressures.size()) {
    throw SolidError("setFacePressures: " + std::to_string(faces.size()) + " faces but " +
                     std::to_string(pressures.size()) + " pressures");
  }
  std::vector<std::pair<model::ElementFace, double>> list;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto it = _system.model().elementIndex.find(faces[i].element);
    if (it == _system.model().elementIndex.end()) {
      throw SolidError("setFacePressures: element " + std::to_string(faces[i].element) +
                       " is not in the deck's *ELEMENT list");
    }
    const int count =
        element::ReferenceElement::of(_system.model().elements[it->second].type).faceCount();
    if (faces[i].face < 1 || faces[i].face > count) {
      throw SolidError("setFacePressures: element " + std::to_string(faces[i].element) +
                       " has faces 1.." + std::to_string(count) + ", not " +
                       std::to_string(faces[i].face));
    }
    list.emplace_back(faces[i], pressures[i]);
  }
  _pressures = std::move(list);
}

Eigen::VectorXd CouplingLoads::force(const Eigen::VectorXd &u) const
{
  Eigen::VectorXd f = _force;
  if (!_pressures.empty()) {
    fe::ActiveConditions pressures;
    for (const auto &[face, p] : _pressures) {
      pressures.pressure[{face.element, face.face}] = p;
    }
    f += _system.externalForce(pressures, u);
  }
  return f;
}

} // namespace couplet::solid::analysis

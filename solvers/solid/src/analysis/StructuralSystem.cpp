// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/StructuralSystem.hpp"

#include "fe/ElementLoads.hpp"
#include "fe/ElementMass.hpp"
#include "fe/LinearElasticMaterial.hpp"
#include "util/SolidError.hpp"

namespace couplet::solid::analysis {
namespace {

const model::Material &requireDensity(const model::Material &material, const std::string &why)
{
  if (!material.density || !(*material.density > 0.0)) {
    throw SolidError(material.where, "*MATERIAL, NAME=" + material.name +
                                         " has no positive *DENSITY, which " + why +
                                         " needs; add after *ELASTIC, e.g.\n*DENSITY\n7.85e-9");
  }
  return material;
}

} // namespace

fe::Kinematics StructuralSystem::kinematicsOf(const model::Model &model, std::size_t step)
{
  for (std::size_t s = 0; s <= step && s < model.steps.size(); ++s) {
    if (model.steps[s].nlgeom) {
      return fe::Kinematics::TotalLagrangian;
    }
  }
  return fe::Kinematics::Linear;
}

StructuralSystem::StructuralSystem(const model::Model &model, fe::Kinematics kinematics)
    : _model(model), _dofs(model), _kinematics(kinematics),
      _materials(fe::elementMaterials(model))
{
  _elements.reserve(model.elements.size());
  _elementDofs.reserve(model.elements.size());
  for (std::size_t i = 0; i < model.elements.size(); ++i) {
    const model::Element &e = model.elements[i];
    const fe::LinearElasticMaterial material = fe::LinearElasticMaterial::of(*_materials[i]);
    try {
      _elements.emplace_back(element::ElementLabel{e.type, e.id},
                             fe::elementCoordinates(model, e), material.elasticity(), kinematics);
    } catch (const SolidError &error) { // the element kernels know no file: add its line
      throw SolidError(e.where, error.what());
    }
    _elementDofs.push_back(_dofs.elementDofs(e));
  }
}

std::unique_ptr<fe::SparseSystem> StructuralSystem::makeMatrix(const std::vector<bool> &free) const
{
  return std::make_unique<fe::SparseSystem>(dofCount(), free, _elementDofs);
}

void StructuralSystem::internalForce(const Eigen::VectorXd &u, Eigen::VectorXd &fint,
                                     fe::SparseSystem *tangent) const
{
  fint.setZero(dofCount());
  if (tangent != nullptr) {
    tangent->setZero();
  }
  fe::ElementVector ue, fe;
  fe::ElementMatrix Ke;
  for (std::size_t i = 0; i < _elements.size(); ++i) {
    const std::vector<int> &dofs = _elementDofs[i];
    const Eigen::Index m = static_cast<Eigen::Index>(dofs.size());
    ue.resize(m);
    for (Eigen::Index a = 0; a < m; ++a) {
      ue(a) = u(dofs[static_cast<std::size_t>(a)]);
    }
    _elements[i].evaluate(ue, fe, tangent != nullptr ? &Ke : nullptr);
    for (Eigen::Index a = 0; a < m; ++a) {
      fint(dofs[static_cast<std::size_t>(a)]) += fe(a);
    }
    if (tangent != nullptr) {
      tangent->addElement(i, Ke);
    }
  }
}

void StructuralSystem::assembleMass(fe::SparseSystem &mass, fe::MassIntegration integration) const
{
  mass.setZero();
  for (std::size_t i = 0; i < _elements.size(); ++i) {
    const model::Element &e = _model.elements[i];
    const double rho = *requireDensity(*_materials[i], "a dynamic or frequency step").density;
    mass.add(_elementDofs[i], fe::ElementMass::compute({e.type, e.id},
                                                       fe::elementCoordinates(_model, e), rho,
                                                       integration));
  }
}

Eigen::VectorXd StructuralSystem::externalForce(const fe::ActiveConditions &conditions,
                                                const Eigen::VectorXd &u) const
{
  Eigen::VectorXd f = deadLoad(conditions);
  addFollowerLoad(conditions, u, f);
  return f;
}

Eigen::VectorXd StructuralSystem::deadLoad(const fe::ActiveConditions &conditions) const
{
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofCount());
  for (const auto &[dof, value] : conditions.concentrated) {
    f(dof) += value;
  }
  if (_kinematics == fe::Kinematics::Linear) {
    addPressure(conditions, nullptr, f);
  }
  for (const auto &[id, load] : conditions.gravity) {
    const std::size_t i = _model.elementIndex.at(id);
    const model::Element &e = _model.elements[i];
    const model::Material &material = *_materials[i];
    if (!material.density) {
      throw SolidError(load.first->where,
                       "*DLOAD, GRAV acts on element " + std::to_string(id) +
                           " whose *MATERIAL, NAME=" + material.name +
                           " has no *DENSITY; add after *ELASTIC, e.g.\n*DENSITY\n7.85e-9");
    }
    scatter(i, fe::ElementLoads::bodyForce({e.type, e.id}, fe::elementCoordinates(_model, e),
                                           *material.density * load.second),
            f);
  }
  return f;
}

void StructuralSystem::addFollowerLoad(const fe::ActiveConditions &conditions,
                                       const Eigen::VectorXd &u, Eigen::VectorXd &f) const
{
  if (_kinematics == fe::Kinematics::TotalLagrangian) {
    addPressure(conditions, &u, f);
  }
}

void StructuralSystem::addPressure(const fe::ActiveConditions &conditions,
                                   const Eigen::VectorXd *u, Eigen::VectorXd &f) const
{
  for (const auto &[key, p] : conditions.pressure) {
    const std::size_t i = _model.elementIndex.at(key.first);
    const model::Element &e = _model.elements[i];
    element::NodeCoordinates x = fe::elementCoordinates(_model, e);
    if (u != nullptr) { // on the current configuration
      const std::vector<int> &dofs = _elementDofs[i];
      for (Eigen::Index a = 0; a < x.rows(); ++a) {
        for (int c = 0; c < 3; ++c) {
          x(a, c) += (*u)(dofs[static_cast<std::size_t>(3 * a + c)]);
        }
      }
    }
    scatter(i, fe::ElementLoads::pressure({e.type, e.id}, key.second, x, p), f);
  }
}

void StructuralSystem::scatter(std::size_t element, const Eigen::VectorXd &fe,
                               Eigen::VectorXd &f) const
{
  const std::vector<int> &dofs = _elementDofs[element];
  for (std::size_t a = 0; a < dofs.size(); ++a) {
    f(dofs[a]) += fe(static_cast<Eigen::Index>(a));
  }
}

} // namespace couplet::solid::analysis

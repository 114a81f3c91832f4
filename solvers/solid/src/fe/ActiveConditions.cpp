// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fe/ActiveConditions.hpp"

#include "util/SolidError.hpp"

namespace couplet::solid::fe {

/// The *MATERIAL of every element (index into Model::elements), from *SOLID SECTION.
std::vector<const model::Material *> elementMaterials(const model::Model &model)
{
  std::vector<const model::Material *> materials(model.elements.size(), nullptr);
  for (const model::SolidSection &section : model.sections) {
    const model::Material &material = model.materials.at(section.material);
    for (int id : model.elementSets.at(section.elset).elements) {
      materials[model.elementIndex.at(id)] = &material;
    }
  }
  return materials;
}

element::NodeCoordinates elementCoordinates(const model::Model &model, const model::Element &e)
{
  element::NodeCoordinates X(static_cast<Eigen::Index>(e.nodes.size()), 3);
  for (std::size_t a = 0; a < e.nodes.size(); ++a) {
    const auto &x = model.nodes[model.nodeIndex.at(e.nodes[a])].x;
    X.row(static_cast<Eigen::Index>(a)) << x[0], x[1], x[2];
  }
  return X;
}

ActiveConditions ActiveConditions::of(const model::Model &model, const DofMap &dofs,
                                      std::size_t last)
{
  ActiveConditions c;
  auto addBoundaries = [&](const std::vector<model::Boundary> &list) {
    for (const model::Boundary &b : list) {
      c.prescribed[dofs.dofOfNode(b.node, b.dof - 1)] = b.value;
    }
  };
  addBoundaries(model.boundaries);
  for (std::size_t s = 0; s <= last; ++s) {
    const model::Step &step = model.steps[s];
    addBoundaries(step.boundaries);
    for (const model::ConcentratedLoad &l : step.concentratedLoads) {
      c.concentrated[dofs.dofOfNode(l.node, l.dof - 1)] = l.value;
    }
    for (const model::PressureLoad &l : step.pressureLoads) {
      c.pressure[{l.element, l.face}] = l.value;
    }
    for (const model::GravityLoad &l : step.gravityLoads) {
      const Eigen::Vector3d d(l.direction[0], l.direction[1], l.direction[2]);
      if (!(d.norm() > 0.0)) {
        throw SolidError(l.where, "*DLOAD, GRAV has a zero direction vector; give the "
                                  "direction of gravity, e.g.\nEALL, GRAV, 9.81, 0., 0., -1.");
      }
      for (int e : l.elements) {
        c.gravity[e] = {&l, l.magnitude * d.normalized()};
      }
    }
  }
  return c;
}


} // namespace couplet::solid::fe

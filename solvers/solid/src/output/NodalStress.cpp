// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/NodalStress.hpp"

#include "fe/ElementStress.hpp"
#include "fe/LinearElasticMaterial.hpp"

#include <map>
#include <string>
#include <vector>

namespace couplet::solid::output {

NodalStress NodalStress::compute(const model::Model &model, const Eigen::VectorXd &displacement,
                                 bool nonlinear)
{
  // The elasticity of every element, from *SOLID SECTION (one D per material).
  std::map<std::string, fe::Matrix6d> elasticity;
  std::vector<const fe::Matrix6d *> D(model.elements.size(), nullptr);
  for (const model::SolidSection &section : model.sections) {
    auto it = elasticity.find(section.material);
    if (it == elasticity.end()) {
      const fe::LinearElasticMaterial material =
          fe::LinearElasticMaterial::of(model.materials.at(section.material));
      it = elasticity.emplace(section.material, material.elasticity()).first;
    }
    for (int id : model.elementSets.at(section.elset).elements) {
      D[model.elementIndex.at(id)] = &it->second;
    }
  }

  const Eigen::Index n = static_cast<Eigen::Index>(model.nodes.size());
  NodalStress out;
  out.stress = decltype(out.stress)::Zero(n, 6);
  out.strain = decltype(out.strain)::Zero(n, 6);
  Eigen::VectorXi count = Eigen::VectorXi::Zero(n);
  element::NodeCoordinates X;
  Eigen::VectorXd ue;
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const model::Element &element = model.elements[e];
    const Eigen::Index m = static_cast<Eigen::Index>(element.nodes.size());
    X.resize(m, 3);
    ue.resize(3 * m);
    std::vector<Eigen::Index> index(element.nodes.size());
    for (Eigen::Index a = 0; a < m; ++a) {
      index[static_cast<std::size_t>(a)] =
          static_cast<Eigen::Index>(model.nodeIndex.at(element.nodes[static_cast<std::size_t>(a)]));
      const auto &x = model.nodes[static_cast<std::size_t>(index[static_cast<std::size_t>(a)])].x;
      X.row(a) << x[0], x[1], x[2];
      ue.segment<3>(3 * a) = displacement.segment<3>(3 * index[static_cast<std::size_t>(a)]);
    }
    const fe::StressStrain ip =
        fe::ElementStress::compute({element.type, element.id}, X, ue, *D[e], nonlinear);
    const fe::NodeTensors s = fe::ElementStress::toNodes(element.type, ip.stress);
    const fe::NodeTensors eps = fe::ElementStress::toNodes(element.type, ip.strain);
    for (Eigen::Index a = 0; a < m; ++a) {
      const Eigen::Index i = index[static_cast<std::size_t>(a)];
      out.stress.row(i) += s.row(a);
      out.strain.row(i) += eps.row(a);
      ++count(i);
    }
  }
  out.mises = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (count(i) > 0) {
      out.stress.row(i) /= count(i);
      out.strain.row(i) /= count(i);
      out.mises(i) = fe::ElementStress::vonMises(out.stress.row(i));
    }
  }
  return out;
}

} // namespace couplet::solid::output

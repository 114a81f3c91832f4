// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fe/ElementMass.hpp"

#include "element/ReferenceElement.hpp"

namespace couplet::solid::fe {

Eigen::MatrixXd ElementMass::compute(const element::ElementLabel &label,
                                     const element::NodeCoordinates &X, double density,
                                     MassIntegration integration)
{
  const element::ReferenceElement &ref = element::ReferenceElement::of(label.type);
  const int n = ref.nodeCount();
  Eigen::MatrixXd scalar = Eigen::MatrixXd::Zero(n, n);
  const element::QuadratureRule &rule =
      integration == MassIntegration::Full ? ref.massRule() : ref.rule();
  element::PointGeometry g;
  element::ShapeValues N;
  element::ShapeGradients dNdxi;
  for (int q = 0; q < rule.size(); ++q) {
    ref.shape().values(rule.point(q), N);
    ref.shape().gradients(rule.point(q), dNdxi);
    element::ElementGeometry::evaluate(label, dNdxi, X, rule.point(q), g);
    scalar.noalias() += (density * g.detJ * rule.weight(q)) * (N * N.transpose());
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      for (int i = 0; i < 3; ++i) {
        M(3 * a + i, 3 * b + i) = scalar(a, b);
      }
    }
  }
  return M;
}

} // namespace couplet::solid::fe

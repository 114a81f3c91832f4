// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "element/ElementGeometry.hpp"

#include <Eigen/Core>

namespace couplet::solid::fe {

/// The consistent mass matrix M_e = rho sum_q N_q^T N_q det J_q w_q of one solid element,
/// integrated with ReferenceElement::massRule() (full integration, as ccx for implicit
/// dynamics: hexahedra 3x3x3, tetrahedra exact to degree 5). Dofs node by node in
/// element order; the 3 x 3 blocks are rho int N_a N_b dV times the identity.
class ElementMass final {
public:
  /// @param density rho > 0 (*DENSITY)
  /// @throws SolidError (from ElementGeometry) for an inverted or degenerate element.
  static Eigen::MatrixXd compute(const element::ElementLabel &label,
                                 const element::NodeCoordinates &X, double density);
};

} // namespace couplet::solid::fe

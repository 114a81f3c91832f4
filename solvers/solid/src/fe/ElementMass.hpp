// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "element/ElementGeometry.hpp"

#include <Eigen/Core>

namespace couplet::solid::fe {

/// Which quadrature integrates a mass matrix. ccx uses both: the full rule for implicit
/// dynamics (intscheme 1), where the reduced rule of C3D20R would leave M singular, and
/// the element's own stiffness rule for *FREQUENCY (intscheme 0), whose frequencies we
/// reproduce only with the same rule (C3D4: 1 point, C3D20R: 2x2x2).
enum class MassIntegration {
  Full,         ///< ReferenceElement::massRule(): hexahedra 3x3x3, tetrahedra degree 5
  ElementScheme ///< ReferenceElement::rule()
};

/// The consistent mass matrix M_e = rho sum_q N_q^T N_q det J_q w_q of one solid element.
/// Dofs node by node in element order; the 3 x 3 blocks are rho int N_a N_b dV times the
/// identity.
class ElementMass final {
public:
  /// @param density rho > 0 (*DENSITY)
  /// @throws SolidError (from ElementGeometry) for an inverted or degenerate element.
  static Eigen::MatrixXd compute(const element::ElementLabel &label,
                                 const element::NodeCoordinates &X, double density,
                                 MassIntegration integration = MassIntegration::Full);
};

} // namespace couplet::solid::fe

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "element/ElementGeometry.hpp"
#include "fe/LinearElasticMaterial.hpp"

#include <Eigen/Core>

namespace couplet::solid::fe {

/// Symmetric tensors as 6 components xx, yy, zz, xy, yz, xz: one row per integration point
/// (at most 27, C3D20) or per node (at most 20); fixed capacity, never heap-allocated.
using PointTensors = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, 27, 6>;
using NodeTensors = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, 20, 6>;
/// Nodes x integration points.
using ExtrapolationMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 20, 27>;

/// Stress and strain at the integration points of one element, in the order of
/// ReferenceElement::rule() (ccx's order).
struct StressStrain {
  /// Cauchy stress (small strain: sigma = D eps).
  PointTensors stress;
  /// Tensor components: the shear entries are eps_xy = gamma_xy / 2, as ccx writes them to
  /// the .frd (and as ParaView reads a 6-component symmetric tensor). Small strain, or
  /// Green-Lagrange E for the nonlinear measure.
  PointTensors strain;
};

/// Stresses and strains of one solid element from its nodal displacements, and their
/// extrapolation to the element's nodes as ccx does it for the .frd.
///
/// - Small strain (nonlinear = false): eps = sym(grad u), sigma = D eps.
/// - Total Lagrangian St. Venant-Kirchhoff (nonlinear = true): F = I + grad_X u,
///   E = (F^T F - I) / 2, S = D E (2nd Piola-Kirchhoff), Cauchy sigma = F S F^T / det F,
///   which is what ccx prints for NLGEOM; the strain is E.
///
/// C3D8I: with small strain the incompatible-mode amplitudes are recovered from u_e by the
/// same static condensation as ElementStiffness (alpha = -K_aa^-1 K_au u_e) and their
/// strains are included, as in ccx. With the nonlinear measure the modes are left out
/// (displacement field only): SolidElement refuses C3D8I with NLGEOM, so this case does
/// not arise in an analysis.
///
/// Extrapolation (ccx extrapolate.f, derived here rather than tabulated): the integration
/// point values are fitted in the least-squares sense by a basis over the element and
/// evaluated at its nodes:
/// C3D4 (1 point) constant; C3D10 (4 points) linear Tet4 through the 4 points, mid-edge
/// nodes the mean of their edge's corners; C3D8/C3D8I and C3D20R (2x2x2) trilinear Hex8
/// through the 8 points, C3D20R mid-edge nodes the mean of their corners; C3D20 (3x3x3)
/// the 20-node serendipity field fitted to the 27 points. For the square fits this is
/// interpolation; ccx's tabulated matrices are these to 4-5 digits (its C3D8 rows sum to
/// 0.99996, so ccx's nodal values of a uniform field are 4e-5 low; ours are exact).
class ElementStress final {
public:
  /// @param X node coordinates in element node order (the reference configuration)
  /// @param ue nodal displacements, 3 per node, node by node in element order
  /// @param D the 6x6 elasticity of LinearElasticMaterial (engineering shear)
  /// @throws SolidError (from ElementGeometry) for an inverted or degenerate element.
  static StressStrain compute(const element::ElementLabel &label,
                              const element::NodeCoordinates &X,
                              const Eigen::Ref<const Eigen::VectorXd> &ue, const Matrix6d &D,
                              bool nonlinear);

  /// The matrix taking integration-point values to nodal values for @p type
  /// (nodeCount x rule size); built once per type.
  static const ExtrapolationMatrix &extrapolation(element::ElementType type);

  /// Integration-point values to the element's nodes (element node order).
  static NodeTensors toNodes(element::ElementType type, const PointTensors &values);

  /// sqrt(((sxx-syy)^2 + (syy-szz)^2 + (szz-sxx)^2) / 2 + 3 (sxy^2 + syz^2 + sxz^2)).
  static double vonMises(const Eigen::Ref<const Eigen::Matrix<double, 1, 6>> &stress);
};

} // namespace couplet::solid::fe

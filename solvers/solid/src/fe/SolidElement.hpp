// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "element/ElementGeometry.hpp"
#include "fe/LinearElasticMaterial.hpp"

#include <Eigen/Core>

#include <vector>

namespace couplet::solid::fe {

/// Dense element vectors and matrices: at most 60 dofs (C3D20), never heap-allocated.
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 60, 1>;
using ElementMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 60, 60>;

/// Small strain (linear elasticity) or total Lagrangian large deformation.
enum class Kinematics { Linear, TotalLagrangian };

/// One solid element prepared for repeated evaluation in Newton iterations: the
/// reference-configuration gradients dN/dX and volume weights det J w of every integration
/// point are computed once (total Lagrangian: they never change).
///
/// Internal force and tangent, dofs node by node in element order:
/// - Linear: f = K_0 u with K_0 = sum B_0^T D B_0 dV (C3D8I: ElementStiffness with the
///   incompatible modes condensed out), tangent K_0.
/// - TotalLagrangian, St. Venant-Kirchhoff: F = I + grad_X u, E = (F^T F - I) / 2,
///   S = D E (2nd Piola-Kirchhoff, Voigt), f = sum B^T S dV with the nonlinear
///   strain-displacement matrix B(F); consistent tangent K = sum (B^T D B + G) dV with the
///   initial-stress (geometric) part G_ab = (dN_a/dX . S dN_b/dX) I_3.
/// - C3D8I: the 3 incompatible modes (element/IncompatibleModes) add sum_k alpha_k (x)
///   dM_k/dX to grad_X u. Small strain: condensed statically (ElementStiffness). Total
///   Lagrangian: alpha solves the element's mode equations f_alpha(u, alpha) = 0 by Newton
///   at every evaluation, so it is a function of u and needs no saved state; the tangent is
///   the condensed K_uu - K_ua K_aa^-1 K_au, consistent with f_u(u, alpha(u)).
class SolidElement final {
public:
  /// @throws SolidError (from ElementGeometry) for an inverted or degenerate element.
  SolidElement(const element::ElementLabel &label, const element::NodeCoordinates &X,
               const Matrix6d &D, Kinematics kinematics);

  int dofCount() const { return 3 * _nodeCount; }
  const element::ElementLabel &label() const { return _label; }

  /// @param ue element displacements (dofCount())
  /// @param fint internal force (resized to dofCount())
  /// @param tangent when not null, the tangent stiffness (dofCount() square; symmetric,
  ///        only its lower triangle is filled: read it through selfadjointView<Lower>())
  /// @throws SolidError when the incompatible modes of a C3D8I do not converge (a badly
  ///         distorted element under NLGEOM).
  void evaluate(const ElementVector &ue, ElementVector &fint, ElementMatrix *tangent) const;

private:
  /// The quadrature loop for _kernelNodes "nodes" (C3D8I under NLGEOM: 8 nodes and then
  /// the 3 modes, ue holding their amplitudes after the nodal displacements).
  void integrate(const ElementVector &ue, ElementVector &fint, ElementMatrix *tangent) const;

  element::ElementLabel _label;
  element::NodeCoordinates _X;
  Matrix6d _D;
  Matrix6d _LT; ///< L^T of the Cholesky factor D = L L^T
  Kinematics _kinematics;
  int _nodeCount = 0;
  int _kernelNodes = 0; ///< _nodeCount, plus the 3 modes of C3D8I under NLGEOM
  std::vector<element::ShapeGradients> _dNdX; ///< per integration point
  std::vector<double> _dV;                    ///< det J * weight per integration point
};

} // namespace couplet::solid::fe

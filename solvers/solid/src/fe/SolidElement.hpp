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
class SolidElement final {
public:
  /// @throws SolidError (from ElementGeometry) for an inverted or degenerate element, or
  ///         for C3D8I with TotalLagrangian kinematics (not supported: use C3D20R or C3D8).
  SolidElement(const element::ElementLabel &label, const element::NodeCoordinates &X,
               const Matrix6d &D, Kinematics kinematics);

  int dofCount() const { return 3 * _nodeCount; }
  const element::ElementLabel &label() const { return _label; }

  /// @param ue element displacements (dofCount())
  /// @param fint internal force (resized to dofCount())
  /// @param tangent when not null, the tangent stiffness (dofCount() square; symmetric,
  ///        only its lower triangle is filled: read it through selfadjointView<Lower>())
  void evaluate(const ElementVector &ue, ElementVector &fint, ElementMatrix *tangent) const;

private:
  element::ElementLabel _label;
  element::NodeCoordinates _X;
  Matrix6d _D;
  Matrix6d _LT; ///< L^T of the Cholesky factor D = L L^T
  Kinematics _kinematics;
  int _nodeCount = 0;
  std::vector<element::ShapeGradients> _dNdX; ///< per integration point
  std::vector<double> _dV;                    ///< det J * weight per integration point
};

} // namespace couplet::solid::fe

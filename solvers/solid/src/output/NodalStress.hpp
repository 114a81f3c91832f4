// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "model/Model.hpp"

#include <Eigen/Core>

namespace couplet::solid::output {

/// Nodal stresses and strains of a whole model as ccx writes them to the .frd: each
/// element's integration-point values (fe::ElementStress) extrapolated to its nodes, then
/// at every node the plain mean over the elements that share it (ccx: no volume
/// weighting). Nodes of no element get zeros.
struct NodalStress {
  /// Cauchy stress, row = node index in Model::nodes, columns xx, yy, zz, xy, yz, xz.
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> stress;
  /// Strain tensor components (shear eps_xy = gamma_xy / 2): small strain, or
  /// Green-Lagrange for @p nonlinear.
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> strain;
  /// von Mises stress of the averaged nodal stress.
  Eigen::VectorXd mises;

  /// @param displacement nodal displacements in DofMap order
  /// @param nonlinear total-Lagrangian measures (NLGEOM): Cauchy stress, Green-Lagrange strain
  /// @throws SolidError for an element whose material has no *ELASTIC, or an inverted
  ///         element.
  static NodalStress compute(const model::Model &model, const Eigen::VectorXd &displacement,
                             bool nonlinear);
};

} // namespace couplet::solid::output

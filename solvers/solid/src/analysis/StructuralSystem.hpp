// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "fe/ActiveConditions.hpp"
#include "fe/DofMap.hpp"
#include "fe/ElementMass.hpp"
#include "fe/SolidElement.hpp"
#include "fe/SparseSystem.hpp"
#include "model/Model.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace couplet::solid::analysis {

/// The discretised model: every element prepared once (SolidElement), global assembly of
/// internal forces, tangent stiffness and mass into SparseSystem matrices, and the
/// external load vector of *CLOAD, *DLOAD (P: follower pressure on the current
/// configuration under TotalLagrangian kinematics, GRAV: dead body force).
class StructuralSystem final {
public:
  /// @throws SolidError for a material without *ELASTIC, an inverted element, or C3D8I
  ///         under TotalLagrangian kinematics.
  StructuralSystem(const model::Model &model, fe::Kinematics kinematics);

  /// TotalLagrangian when step @p step or an earlier one is NLGEOM (ccx: NLGEOM stays on
  /// for the following steps), else Linear.
  static fe::Kinematics kinematicsOf(const model::Model &model, std::size_t step);

  const model::Model &model() const { return _model; }
  const fe::DofMap &dofs() const { return _dofs; }
  int dofCount() const { return _dofs.size(); }
  fe::Kinematics kinematics() const { return _kinematics; }
  const std::vector<std::vector<int>> &elementDofs() const { return _elementDofs; }

  /// A matrix over the dofs with free[d] true, with the pattern of this mesh.
  std::unique_ptr<fe::SparseSystem> makeMatrix(const std::vector<bool> &free) const;

  /// Internal forces f_int(u) over all dofs; when @p tangent is given, it is set to zero
  /// and receives the tangent stiffness at u (free dofs only).
  void internalForce(const Eigen::VectorXd &u, Eigen::VectorXd &fint,
                     fe::SparseSystem *tangent) const;
  /// The consistent mass matrix into @p mass (set to zero first), integrated as
  /// @p integration says (Full for dynamics, ElementScheme for *FREQUENCY, as ccx).
  /// @throws SolidError naming the *MATERIAL when a material has no *DENSITY.
  void assembleMass(fe::SparseSystem &mass,
                    fe::MassIntegration integration = fe::MassIntegration::Full) const;
  /// f_ext of @p conditions at displacement @p u (follower pressure needs u): concentrated
  /// loads, pressure and gravity.
  /// @throws SolidError for GRAV on an element whose material has no *DENSITY.
  Eigen::VectorXd externalForce(const fe::ActiveConditions &conditions,
                                const Eigen::VectorXd &u) const;

  /// The part of externalForce() that does not depend on u (concentrated loads, gravity,
  /// and pressure under small strain): computed once per step by the solver.
  Eigen::VectorXd deadLoad(const fe::ActiveConditions &conditions) const;
  /// Adds the part that follows the deformation (pressure under TotalLagrangian) at @p u.
  void addFollowerLoad(const fe::ActiveConditions &conditions, const Eigen::VectorXd &u,
                       Eigen::VectorXd &f) const;

private:
  /// Pressure loads into f, on the reference configuration (u null) or at X + u.
  void addPressure(const fe::ActiveConditions &conditions, const Eigen::VectorXd *u,
                   Eigen::VectorXd &f) const;
  void scatter(std::size_t element, const Eigen::VectorXd &fe, Eigen::VectorXd &f) const;

  const model::Model &_model;
  fe::DofMap _dofs;
  fe::Kinematics _kinematics;
  std::vector<const model::Material *> _materials;
  std::vector<fe::SolidElement> _elements;
  std::vector<std::vector<int>> _elementDofs;
};

} // namespace couplet::solid::analysis

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "config/CaseConfig.hpp"
#include "field/VolField.hpp"
#include "flow/BoundaryValues.hpp"
#include "flow/FlowState.hpp"
#include "fv/ConvectionScheme.hpp"
#include "fv/FvGeometry.hpp"
#include "fv/Gradient.hpp"
#include "fv/LaplacianScheme.hpp"
#include "fv/TimeScheme.hpp"
#include "linalg/LinearSolver.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/LaplacianMotion.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace couplet::fluid::flow {

/// Forces on a group of patches (N, or N per unit depth in 2D when divided by the depth).
struct Force {
  Eigen::Vector3d pressure = Eigen::Vector3d::Zero();
  Eigen::Vector3d viscous = Eigen::Vector3d::Zero();
  Eigen::Vector3d total() const { return pressure + viscous; }
};

/// Incompressible Navier-Stokes with PIMPLE on a static or moving mesh, the algorithm of
/// OpenFOAM's pimpleFoam (v1912) step for step:
///   per outer corrector: momentum matrix ddt(U) + div(phi - phi_mesh, U) - laplacian(nu, U)
///   - div(nu dev2(grad(U)^T)), relaxed; optional momentum predictor with -grad(p);
///   per pressure corrector: rAU = 1/A, HbyA = rAU H (fixed velocities on their patches),
///   phiHbyA = S . HbyA_f + rAU_f ddtCorr (Rhie-Chow with the time-derivative coupling),
///   laplacian(rAU, p) = div(phiHbyA) with non-orthogonal correctors, phi = phiHbyA - flux,
///   U = HbyA - rAU grad(p).
/// Pressure is kinematic (p / rho). On a moving mesh the caller moves the points before
/// solve() (movePoints); the mesh flux is the swept volume through the time scheme, so the
/// space conservation law holds to round-off.
///
/// Hooks (the generic time loop and the coupling adapter drive these):
///   preSolve(dt)  - advances time, shifts the old levels
///   movePoints(x) - optional, between preSolve and solve: the new mesh of this step
///   solve()       - the PIMPLE iterations of this step
///   postSolve()   - completes the step (the report is ready)
///   saveState() / restoreState() - exact copies of everything a step depends on.
class PimpleSolver final {
public:
  PimpleSolver(const config::CaseConfig &config, mesh::PolyMesh mesh);

  void preSolve(double dt);
  void movePoints(const std::vector<Eigen::Vector3d> &points);
  void solve();
  void postSolve();
  FlowState saveState() const;
  void restoreState(const FlowState &state);

  double time() const { return _time; }
  int timeIndex() const { return _timeIndex; }
  const mesh::PolyMesh &mesh() const { return _mesh; }
  const fv::FvGeometry &geometry() const { return _geometry; }
  const field::VolVectorField &velocity() const { return _u; }
  const field::VolScalarField &pressure() const { return _p; }
  /// The absolute volumetric flux through every face.
  const std::vector<double> &flux() const { return _phi; }
  const StepReport &report() const { return _report; }
  double density() const { return _rho; }

  /// Pressure and viscous force (rho p S and -rho nu S . dev(grad U + grad U^T)) on the
  /// listed patches, as OpenFOAM's forces function object; in N (N per metre of the mesh
  /// depth would need dividing by geometry().depth()).
  Force force(const std::vector<std::string> &patches) const;
  /// Interface queries for a coupling adapter (names are mesh patches; the solver itself
  /// knows nothing of coupling):
  /// Where patchFaceCentres and patchPoints take the points: the current mesh, or the
  /// mesh as read (the reference configuration of a coupling mesh, also after a restart).
  enum class Positions { Current, Initial };
  /// Centres and area vectors (outward from the fluid) of the faces of @p patch.
  std::vector<Eigen::Vector3d> patchFaceCentres(const std::string &patch, Positions at = Positions::Current) const;
  std::vector<Eigen::Vector3d> patchFaceAreas(const std::string &patch) const;
  /// Coordinates of the points of @p patch, ascending by mesh point index: the order
  /// setPatchDisplacement takes.
  std::vector<Eigen::Vector3d> patchPoints(const std::string &patch, Positions at = Positions::Current) const;
  /// Sets the displacement (from the initial mesh) of the points of a `coupled` patch of
  /// the mesh motion; the next solve() moves the mesh.
  /// @throws FluidError without mesh motion, for a patch that is not coupled, or a count
  ///         that does not match patchPoints(patch)
  void setPatchDisplacement(const std::string &patch, const std::vector<Eigen::Vector3d> &displacement);
  /// Traction (force per area, N/m^2) the fluid exerts on each face of @p patch, in the
  /// order of patchFaceCentres.
  std::vector<Eigen::Vector3d> faceTractions(const std::string &patch) const;
  /// Sets the velocity and pressure fields (initial conditions); boundaries are evaluated.
  void setInitialVelocity(const Eigen::Vector3d &u);

  /// The mesh-motion solver of the case (null for a static mesh or when the caller moves
  /// the points itself); solve() runs it unless movePoints() was called for this step.
  motion::LaplacianMotion *meshMotion() { return _motion.get(); }

private:
  void momentumEquation(fv::FvVectorMatrix &eqn, bool firstOuter, bool finalOuter);
  void pressureCorrector(fv::FvVectorMatrix &ueqn, bool finalOuter, bool finalCorrector);
  void updateFaceVelocity();
  void updateMeshFlux();
  void wallVelocities(std::vector<Eigen::Vector3d> &faceVelocity) const;
  void zeroEmptyDirection(std::vector<Eigen::Vector3d> &v) const;
  void courant();
  /// Pressure and viscous force on each face of a patch (N).
  void faceForces(const std::string &patch, std::vector<Eigen::Vector3d> &pressure,
                  std::vector<Eigen::Vector3d> &viscous) const;

  mesh::PolyMesh _mesh;
  fv::FvGeometry _geometry;
  double _nu, _rho;
  config::PimpleConfig _pimple;
  BoundaryValues _bc;
  fv::GradientScheme _gradScheme;
  fv::LaplacianScheme _laplacian;
  fv::ConvectionScheme _convection;
  fv::TimeScheme _timeScheme;
  std::unique_ptr<motion::LaplacianMotion> _motion;
  std::unique_ptr<linalg::LinearSolver> _pSolver, _pFinalSolver, _uSolver, _uFinalSolver;
  bool _needReference = false;

  field::VolVectorField _u;
  field::VolScalarField _p;
  std::vector<double> _phi;
  std::vector<Eigen::Vector3d> _uf;
  std::vector<Eigen::Vector3d> _u0, _u00, _uf0, _uf00;
  std::vector<Eigen::Vector3d> _points0;
  std::vector<Eigen::Vector3d> _initialPoints; ///< the points as read
  std::vector<Eigen::Vector3d> _boundaryCentres0; ///< boundary face centres at _points0 (moving meshes)
  std::vector<double> _v0, _v00, _swept, _swept0, _meshPhi;
  double _time = 0.0, _dt = 0.0, _dt0 = 0.0;
  // Time as base + steps * dt while the step stays the same (no drift from summing dt).
  double _baseTime = 0.0;
  int _baseIndex = 0;
  int _timeIndex = 0;
  bool _moving = false;      ///< the mesh has moved at least once
  bool _movedThisStep = false;
  StepReport _report;
  std::vector<Eigen::Matrix3d> _gradU;
};

} // namespace couplet::fluid::flow

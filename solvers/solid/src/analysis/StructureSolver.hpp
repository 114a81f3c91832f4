// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/CouplingLoads.hpp"
#include "analysis/InterfaceSurface.hpp"
#include "analysis/NewtonSettings.hpp"
#include "analysis/SolverState.hpp"
#include "analysis/StructuralSystem.hpp"
#include "fe/ActiveConditions.hpp"
#include "fe/SparseSystem.hpp"
#include "model/Model.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace couplet::solid::analysis {

/// One *STATIC or *DYNAMIC step, advanced increment by increment through hooks, so that a
/// generic time loop (StepRunner, or a coupling adapter) drives it:
///
///     solver.preSolve(dt);   // the increment to take
///     solver.solve();        // Newton iterations; throws NewtonFailure, state unchanged
///     solver.postSolve();    // accept: the new state becomes the current one
///
/// with saveState() / restoreState() for implicit coupling (repeat a time window) and
/// surface(), setNodalForces(), setFacePressures(), displacement() and velocity() for the
/// interface. The solver knows nothing of coupling.
///
/// Statics: loads and prescribed displacements ramp linearly over the step from their
/// values of the previous step (ccx's default for *STATIC); Newton-Raphson with the
/// consistent tangent. Dynamics: HHT-alpha as in ccx, with alpha in [-1/3, 0],
/// beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha,
///     M a_{n+1} + (1 + alpha) f_int(u_{n+1}) - alpha f_int(u_n)
///         = (1 + alpha) f_ext(t_{n+1}) - alpha f_ext(t_n),
/// loads applied at once (ccx's default for *DYNAMIC), initial accelerations from
/// M a_0 = f_ext - f_int when the previous step had none. Under small-strain kinematics
/// (no NLGEOM) the matrix is factorised once per step and increment size.
class StructureSolver final {
public:
  /// @param step 0-based index into Model::steps, a *STATIC or *DYNAMIC step
  /// @param previous the state at the end of the previous step (null: at rest, undeformed)
  /// @param progress where to print one line per increment (null: quiet)
  /// @throws SolidError for a step of another procedure, a material without *ELASTIC or
  ///         (dynamics) *DENSITY, an inverted element.
  StructureSolver(const model::Model &model, std::size_t step, const SolverState *previous,
                  std::ostream *progress, NewtonSettings settings = {});
  ~StructureSolver();
  StructureSolver(const StructureSolver &) = delete;
  StructureSolver &operator=(const StructureSolver &) = delete;

  // --- hooks --------------------------------------------------------------------------
  /// Dynamic steps: computes the accelerations at the start from M a = f_ext - f_int with
  /// the loads in force now, when the state has none (the first preSolve() does it
  /// otherwise, with the coupling loads set by then). A coupling adapter calls it before
  /// any coupling load, so that the start is the same for every iteration of the first
  /// window. Does nothing for static steps or when accelerations are known.
  void startAccelerations();
  /// Sets the size of the next increment. @throws SolidError when dt <= 0.
  void preSolve(double dt);
  /// Solves the increment set by preSolve(). @throws NewtonFailure when Newton does not
  /// converge; the current state is unchanged, so preSolve() with a smaller dt may retry.
  void solve();
  /// Accepts the solved increment. @pre solve() succeeded.
  void postSolve();
  SolverState saveState() const { return _state; }
  /// Restores a state from saveState() (exactly: displacement, velocity, acceleration,
  /// forces, times).
  void restoreState(const SolverState &state);
  /// Continues the step from @p state, saved by an earlier run of the same step (a
  /// restart file): @p stepStart is that run's stepStartDisplacement(). The increments
  /// that follow give the same numbers, bit for bit, as in the earlier run.
  /// @throws SolidError when the vectors do not have the model's dof count.
  void resume(const SolverState &state, const Eigen::VectorXd &stepStart);
  /// Counts the analysis time from @p totalTime (>= 0) instead of the previous state's:
  /// a job started later than t = 0 (SolidJob::startAt). Before the first increment only.
  /// @throws SolidError after an increment, or for a negative or non-finite time.
  void startAtTotalTime(double totalTime);
  /// The displacement at the start of the step (the start of the prescribed ramp).
  const Eigen::VectorXd &stepStartDisplacement() const { return _startDisplacement; }

  // --- interface query ----------------------------------------------------------------
  /// @throws SolidError listing the defined surfaces when @p name is not one.
  InterfaceSurface surface(const std::string &name) const
  {
    return InterfaceSurface::of(_model, name);
  }
  /// Replaces the coupling forces (CouplingLoads::setNodalForces): on top of the deck's
  /// loads, not ramped. @throws SolidError for an unknown node.
  void setNodalForces(const std::vector<int> &nodes,
                      const Eigen::Matrix<double, Eigen::Dynamic, 3> &forces)
  {
    _coupling.setNodalForces(nodes, forces);
  }
  /// Replaces the coupling pressures (CouplingLoads::setFacePressures).
  /// @throws SolidError for an unknown face.
  void setFacePressures(const std::vector<model::ElementFace> &faces,
                        const std::vector<double> &pressures)
  {
    _coupling.setFacePressures(faces, pressures);
  }
  /// Of node @p id in the current (last accepted) state. @throws SolidError if unknown.
  Eigen::Vector3d displacement(int node) const;
  Eigen::Vector3d velocity(int node) const;

  // --- state ----------------------------------------------------------------------------
  const model::Step &step() const { return _step; }
  std::size_t stepIndex() const { return _stepIndex; }
  bool dynamic() const { return _dynamic; }
  double stepTime() const { return _state.stepTime; }
  /// True once stepTime has reached the step period (to round-off).
  bool finished() const;
  const SolverState &state() const { return _state; }
  const StructuralSystem &system() const { return _system; }
  /// Dofs not prescribed by a *BOUNDARY in force: the size of the systems solved.
  int freeDofCount() const { return _matrix->size(); }
  /// Reaction forces f_int - f_ext at the prescribed dofs of the current state, 0 elsewhere.
  Eigen::VectorXd reactions() const;
  /// Newton iterations of the last solve().
  int lastIterations() const { return _lastIterations; }

private:
  Eigen::VectorXd externalForceAt(double stepTime, const Eigen::VectorXd &u) const;
  void applyPrescribed(double stepTime, Eigen::VectorXd &u) const;
  /// The deck's *INITIAL CONDITIONS, TYPE=VELOCITY, at the start of an analysis (not a
  /// continued state). @throw SolidError for a *STATIC first step or a fixed dof.
  void applyInitialVelocities();
  void initialAcceleration();
  [[noreturn]] void fail(const std::string &what) const;

  const model::Model &_model;
  std::size_t _stepIndex;
  const model::Step &_step;
  std::ostream *_progress;
  NewtonSettings _settings;
  StructuralSystem _system;
  bool _dynamic;
  double _alpha = 0.0, _beta = 0.25, _gamma = 0.5;
  fe::ActiveConditions _current;
  fe::ActiveConditions _previous; ///< ramp start for statics
  Eigen::VectorXd _currentDeadLoad;  ///< StructuralSystem::deadLoad(_current)
  Eigen::VectorXd _previousDeadLoad; ///< StructuralSystem::deadLoad(_previous)
  Eigen::VectorXd _startDisplacement; ///< at the start of the step (prescribed ramp)
  std::vector<bool> _free;
  std::unique_ptr<fe::SparseSystem> _matrix;
  std::unique_ptr<fe::SparseSystem> _mass;
  double _factorisedFor = -1.0; ///< linear kinematics: dt of the factorised matrix
  bool _factorisedOnce = false;
  CouplingLoads _coupling;
  SolverState _state;
  SolverState _trial;
  double _dt = 0.0;
  bool _solved = false;
  int _lastIterations = 0;
};

} // namespace couplet::solid::analysis

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/StructureSolver.hpp"

#include "analysis/NewtonFailure.hpp"
#include "util/SolidError.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace couplet::solid::analysis {
namespace {

const model::Step &checkedStep(const model::Model &model, std::size_t step)
{
  if (step >= model.steps.size()) {
    throw SolidError("step " + std::to_string(step + 1) + " does not exist: the deck has " +
                     std::to_string(model.steps.size()) + " *STEP block(s)");
  }
  const model::Step &s = model.steps[step];
  if (s.procedure != model::Procedure::Static && s.procedure != model::Procedure::Dynamic) {
    throw SolidError(s.where, "this step is a *FREQUENCY step; the time-stepping solver runs "
                              "*STATIC and *DYNAMIC steps (modes: FrequencyAnalysis)");
  }
  return s;
}

double maxAbs(const Eigen::VectorXd &v) { return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff(); }

std::string sci(double x)
{
  std::ostringstream s;
  s.precision(3);
  s << std::scientific << x;
  return s.str();
}

} // namespace

StructureSolver::StructureSolver(const model::Model &model, std::size_t step,
                                 const SolverState *previous, std::ostream *progress,
                                 NewtonSettings settings)
    : _model(model), _stepIndex(step), _step(checkedStep(model, step)), _progress(progress),
      _settings(settings), _system(model, StructuralSystem::kinematicsOf(model, step)),
      _dynamic(_step.procedure == model::Procedure::Dynamic), _coupling(_system)
{
  const fe::DofMap &dofs = _system.dofs();
  const int n = dofs.size();
  _current = fe::ActiveConditions::of(model, dofs, step);
  if (step > 0) {
    _previous = fe::ActiveConditions::of(model, dofs, step - 1);
  }
  // Dead loads once per step; only follower pressure is evaluated per Newton iteration.
  _currentDeadLoad = _system.deadLoad(_current);
  _previousDeadLoad = _system.deadLoad(_previous);
  if (previous != nullptr) {
    _state = *previous;
  } else {
    _state.displacement = Eigen::VectorXd::Zero(n);
    _state.velocity = Eigen::VectorXd::Zero(n);
    _state.acceleration = Eigen::VectorXd::Zero(n);
    _state.internalForce = Eigen::VectorXd::Zero(n);
    _state.externalForce = Eigen::VectorXd::Zero(n);
  }
  _state.stepTime = 0.0;
  _state.increment = 0;
  _startDisplacement = _state.displacement;
  _free.assign(static_cast<std::size_t>(n), true);
  for (const auto &[dof, value] : _current.prescribed) {
    _free[static_cast<std::size_t>(dof)] = false;
  }
  _matrix = _system.makeMatrix(_free);
  if (_dynamic) {
    _alpha = _step.alpha;
    if (!(_alpha >= -1.0 / 3.0 - 1e-12 && _alpha <= 0.0)) {
      throw SolidError(_step.where, "*DYNAMIC, ALPHA=" + std::to_string(_alpha) +
                                        " is outside [-1/3, 0]; use e.g. ALPHA=-0.05");
    }
    _beta = 0.25 * (1.0 - _alpha) * (1.0 - _alpha);
    _gamma = 0.5 - _alpha;
    _mass = _system.makeMatrix(_free);
    _system.assembleMass(*_mass);
  } else {
    _state.velocity.setZero();
    _state.acceleration.setZero();
    _state.hasAcceleration = false;
  }
  if (previous == nullptr) applyInitialVelocities();
}

void StructureSolver::applyInitialVelocities()
{
  const auto &given = _model.initialVelocities;
  if (given.empty()) return;
  if (!_dynamic) {
    throw SolidError(given.front().where,
                     "*INITIAL CONDITIONS, TYPE=VELOCITY: the analysis starts with the *STATIC step at " +
                         _step.where.str() + ", which has no velocities; make the first step *DYNAMIC or "
                                             "remove the initial velocities");
  }
  for (const model::InitialVelocity &v : given) {
    const int dof = _system.dofs().dofOfNode(v.node, v.dof - 1);
    if (!_free[static_cast<std::size_t>(dof)] && v.value != 0.0) {
      throw SolidError(v.where, "*INITIAL CONDITIONS, TYPE=VELOCITY: " + _system.dofs().describe(dof) +
                                    " is fixed by *BOUNDARY, so it cannot move at " + sci(v.value) +
                                    "; give the velocity only to free nodes");
    }
    _state.velocity(dof) = v.value;
  }
}

StructureSolver::~StructureSolver() = default;

bool StructureSolver::finished() const
{
  return _state.stepTime >= _step.incrementation.period * (1.0 - 1.0e-12);
}

void StructureSolver::preSolve(double dt)
{
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw SolidError(_step.where, "the time increment must be positive, not " + sci(dt));
  }
  // The last increment ends at the end of the step (as in ccx).
  _dt = std::min(dt, _step.incrementation.period - _state.stepTime);
  if (!(_dt > 0.0)) {
    throw SolidError(_step.where, "the step is already finished (time " + sci(_state.stepTime) +
                                      " of period " + sci(_step.incrementation.period) + ")");
  }
  _solved = false;
}

Eigen::VectorXd StructureSolver::externalForceAt(double stepTime, const Eigen::VectorXd &u) const
{
  Eigen::VectorXd f = _currentDeadLoad;
  _system.addFollowerLoad(_current, u, f);
  if (!_dynamic && _stepIndex > 0) {
    const double lambda = stepTime / _step.incrementation.period;
    Eigen::VectorXd start = _previousDeadLoad;
    _system.addFollowerLoad(_previous, u, start);
    f = lambda * f + (1.0 - lambda) * start;
  } else if (!_dynamic) {
    f *= stepTime / _step.incrementation.period;
  }
  f += _coupling.force(u);
  return f;
}

void StructureSolver::applyPrescribed(double stepTime, Eigen::VectorXd &u) const
{
  const double lambda = _dynamic ? 1.0 : stepTime / _step.incrementation.period;
  for (const auto &[dof, value] : _current.prescribed) {
    const double start = _startDisplacement(dof);
    u(dof) = start + lambda * (value - start);
  }
}

void StructureSolver::startAccelerations()
{
  if (_dynamic && !_state.hasAcceleration)
    initialAcceleration();
}

void StructureSolver::initialAcceleration()
{
  Eigen::VectorXd &u = _state.displacement;
  applyPrescribed(0.0, u);
  _system.internalForce(u, _state.internalForce, nullptr);
  _state.externalForce = externalForceAt(0.0, u);
  const Eigen::VectorXd r = _state.externalForce - _state.internalForce;
  _matrix->setZero();
  _matrix->addScaled(*_mass, 1.0);
  _factorisedFor = -1.0;
  if (!_matrix->factorize()) {
    throw SolidError(_step.where,
                     "the mass matrix is singular (at " +
                         _system.dofs().describe(_matrix->breakdownDof()) +
                         "): every free node needs mass; check *DENSITY of all materials");
  }
  const std::vector<int> &freeDofs = _matrix->freeDofs();
  Eigen::VectorXd rf(static_cast<Eigen::Index>(freeDofs.size()));
  for (std::size_t i = 0; i < freeDofs.size(); ++i) {
    rf(static_cast<Eigen::Index>(i)) = r(freeDofs[i]);
  }
  const Eigen::VectorXd af = _matrix->solve(rf);
  _state.acceleration.setZero();
  for (std::size_t i = 0; i < freeDofs.size(); ++i) {
    _state.acceleration(freeDofs[i]) = af(static_cast<Eigen::Index>(i));
  }
  _state.hasAcceleration = true;
  if (_progress != nullptr) {
    *_progress << "  initial accelerations from M a = f_ext - f_int (largest " +
                      sci(maxAbs(_state.acceleration)) + ")\n";
  }
}

void StructureSolver::fail(const std::string &what) const
{
  std::ostringstream s;
  s << "step " << _stepIndex + 1 << ", increment " << _state.increment + 1 << " (time "
    << _state.stepTime << " + " << _dt << "): " << what
    << "; reduce the time increment (first field of the *" << (_dynamic ? "DYNAMIC" : "STATIC")
    << " data line), or check the loads and *BOUNDARY conditions";
  throw NewtonFailure(_step.where, s.str());
}

void StructureSolver::solve()
{
  if (!(_dt > 0.0)) {
    throw SolidError("StructureSolver::solve() called without preSolve(dt)");
  }
  if (_dynamic && !_state.hasAcceleration) {
    initialAcceleration();
  }
  const double dt = _dt;
  const double t1 = _state.stepTime + dt;
  const SolverState &s0 = _state;
  const bool linear = _system.kinematics() == fe::Kinematics::Linear;
  const std::vector<int> &freeDofs = _matrix->freeDofs();
  const Eigen::Index nf = static_cast<Eigen::Index>(freeDofs.size());

  Eigen::VectorXd u = s0.displacement;
  Eigen::VectorXd base; // dynamics: u_n + dt v_n + dt^2 (1/2 - beta) a_n
  if (_dynamic) {
    base = s0.displacement + dt * s0.velocity + dt * dt * (0.5 - _beta) * s0.acceleration;
    u = base + _beta * dt * dt * s0.acceleration; // predictor a_{n+1} = a_n
  }
  applyPrescribed(t1, u);

  const double massFactor = _dynamic ? 1.0 / (_beta * dt * dt) : 0.0;
  const double stiffnessFactor = _dynamic ? 1.0 + _alpha : 1.0;
  Eigen::VectorXd fint, fext, a1, r(nf), du;
  double correction = 0.0;
  double residual = 0.0;
  double scale = 0.0;
  int k = 0;
  for (;; ++k) {
    // The residual first, without the tangent: the converged iterate needs no tangent.
    const bool reuse = linear && _factorisedFor == (_dynamic ? dt : 0.0);
    _system.internalForce(u, fint, nullptr);
    fext = externalForceAt(t1, u);
    Eigen::VectorXd rAll;
    if (_dynamic) {
      a1 = (u - base) * massFactor;
      rAll = (1.0 + _alpha) * fext - _alpha * s0.externalForce - (1.0 + _alpha) * fint +
             _alpha * s0.internalForce;
    } else {
      rAll = fext - fint;
    }
    for (Eigen::Index i = 0; i < nf; ++i) {
      r(i) = rAll(freeDofs[static_cast<std::size_t>(i)]);
    }
    scale = std::max(maxAbs(fext), maxAbs(fint));
    if (_dynamic) {
      Eigen::VectorXd af(nf);
      for (Eigen::Index i = 0; i < nf; ++i) {
        af(i) = a1(freeDofs[static_cast<std::size_t>(i)]);
      }
      const Eigen::VectorXd inertia = _mass->multiply(af);
      r -= inertia;
      scale = std::max(scale, maxAbs(inertia));
    }
    residual = maxAbs(r);
    if (!std::isfinite(residual)) {
      fail("the residual is not finite after " + std::to_string(k) + " Newton iteration(s)");
    }
    const double change = maxAbs(u - s0.displacement);
    const bool smallResidual = residual <= _settings.residualTolerance * scale;
    const bool smallCorrection = k == 0 || correction <= _settings.correctionTolerance * change;
    // The first solve of a step always factorises, so that a model free to move rigidly
    // is reported even when nothing loads it yet.
    if (((smallResidual && smallCorrection) || residual == 0.0) && _factorisedOnce) {
      break;
    }
    if (k >= _settings.maxIterations) {
      fail("Newton did not converge in " + std::to_string(k) + " iterations (largest residual " +
           sci(residual) + " against a force scale of " + sci(scale) + ", last correction " +
           sci(correction) + ")");
    }
    if (!reuse) {
      Eigen::VectorXd unused;
      _system.internalForce(u, unused, _matrix.get());
      if (_dynamic) {
        _matrix->scale(stiffnessFactor);
        _matrix->addScaled(*_mass, massFactor);
      }
      if (!_matrix->factorize()) {
        _factorisedFor = -1.0;
        const std::string where = _matrix->breakdownDof() >= 0
                                      ? " (the factorisation broke down at " +
                                            _system.dofs().describe(_matrix->breakdownDof()) + ")"
                                      : "";
        if (linear) { // no smaller increment can help
          throw SolidError(_step.where,
                           "the stiffness matrix is singular: the model is not fixed against "
                           "rigid-body motion" + where +
                           "; add *BOUNDARY conditions that hold every part in all three "
                           "directions and against rotation, e.g.\n*BOUNDARY\nFIXED, 1, 3\n"
                           "and check that every node belongs to an element");
        }
        fail("the tangent stiffness is singular" + where +
             ": a rigid-body mode (add *BOUNDARY conditions) or a buckling load");
      }
      _factorisedFor = linear ? (_dynamic ? dt : 0.0) : -1.0;
      _factorisedOnce = true;
    }
    du = _matrix->solve(r);
    correction = maxAbs(du);
    for (Eigen::Index i = 0; i < nf; ++i) {
      u(freeDofs[static_cast<std::size_t>(i)]) += du(i);
    }
  }

  _trial = s0;
  _trial.stepTime = t1;
  _trial.totalTime = s0.totalTime + dt;
  _trial.increment = s0.increment + 1;
  _trial.internalForce = fint;
  _trial.externalForce = fext;
  if (_dynamic) {
    _trial.velocity = s0.velocity + dt * ((1.0 - _gamma) * s0.acceleration + _gamma * a1);
    _trial.acceleration = a1;
    _trial.hasAcceleration = true;
  }
  _trial.displacement = std::move(u);
  _lastIterations = k;
  _solved = true;
  if (_progress != nullptr) {
    std::ostringstream line;
    line << "  increment " << _trial.increment << ": time " << _trial.totalTime << " (step "
         << t1 << " of " << _step.incrementation.period << "), dt " << dt << ", " << k
         << " iteration" << (k == 1 ? "" : "s") << ", residual " << sci(residual)
         << " of force " << sci(scale) << "\n";
    *_progress << line.str() << std::flush;
  }
}

void StructureSolver::postSolve()
{
  if (!_solved) {
    throw SolidError("StructureSolver::postSolve() called without a successful solve()");
  }
  _state = std::move(_trial);
  _solved = false;
  _dt = 0.0;
}

void StructureSolver::restoreState(const SolverState &state)
{
  _state = state;
  _solved = false;
}

void StructureSolver::startAtTotalTime(double totalTime)
{
  if (_state.increment != 0 || _state.stepTime != 0.0)
    throw SolidError(_step.where, "the start time of step " + std::to_string(_stepIndex + 1) +
                                      " can only be set before its first increment");
  if (!std::isfinite(totalTime) || totalTime < 0.0)
    throw SolidError(_step.where, "start time " + std::to_string(totalTime) + ": the analysis starts at a time >= 0");
  _state.totalTime = totalTime;
}

void StructureSolver::resume(const SolverState &state, const Eigen::VectorXd &stepStart)
{
  const Eigen::Index n = _system.dofCount();
  for (const Eigen::VectorXd *v : {&state.displacement, &state.velocity, &state.acceleration,
                                   &state.internalForce, &state.externalForce, &stepStart}) {
    if (v->size() != n) {
      throw SolidError(_step.where, "a saved state of " + std::to_string(v->size()) +
                                        " dofs cannot continue step " + std::to_string(_stepIndex + 1) +
                                        " of a model with " + std::to_string(n) + " dofs");
    }
  }
  _state = state;
  _startDisplacement = stepStart;
  // The earlier run factorised in its first increment; the check it stands for is done.
  _factorisedOnce = _factorisedOnce || state.increment > 0;
  _factorisedFor = -1.0;
  _solved = false;
  _dt = 0.0;
}

Eigen::VectorXd StructureSolver::reactions() const
{
  Eigen::VectorXd rf = Eigen::VectorXd::Zero(_system.dofCount());
  for (const auto &[dof, value] : _current.prescribed) {
    rf(dof) = _state.internalForce(dof) - _state.externalForce(dof);
  }
  return rf;
}

Eigen::Vector3d StructureSolver::displacement(int node) const
{
  if (_model.nodeIndex.count(node) == 0) {
    throw SolidError("node " + std::to_string(node) + " is not in the deck's *NODE list");
  }
  const int d = _system.dofs().dofOfNode(node, 0);
  return _state.displacement.segment<3>(d);
}

Eigen::Vector3d StructureSolver::velocity(int node) const
{
  if (_model.nodeIndex.count(node) == 0) {
    throw SolidError("node " + std::to_string(node) + " is not in the deck's *NODE list");
  }
  const int d = _system.dofs().dofOfNode(node, 0);
  return _state.velocity.segment<3>(d);
}

} // namespace couplet::solid::analysis

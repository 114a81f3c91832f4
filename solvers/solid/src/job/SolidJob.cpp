// SPDX-License-Identifier: LGPL-3.0-or-later
#include "job/SolidJob.hpp"

#include "analysis/FrequencyAnalysis.hpp"
#include "analysis/StepRunner.hpp"
#include "model/ModelBuilder.hpp"
#include "restart/RestartFile.hpp"
#include "util/SolidError.hpp"

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <ostream>

namespace couplet::solid::job {

namespace {

std::string format(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char *fmt, ...)
{
  char buffer[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const char *procedureName(const model::Step &step)
{
  switch (step.procedure) {
  case model::Procedure::Static: return "*STATIC";
  case model::Procedure::Dynamic: return "*DYNAMIC";
  case model::Procedure::Frequency: return "*FREQUENCY";
  }
  return "?";
}

std::string deckPath(const std::string &argument)
{
  const bool hasSuffix = argument.size() > 4 && argument.compare(argument.size() - 4, 4, ".inp") == 0;
  return hasSuffix ? argument : argument + ".inp";
}

model::Model readDeck(const std::string &deck, std::ostream &log)
{
  const auto start = std::chrono::steady_clock::now();
  log << "couplet-solid: reading " << deck << "\n";
  if (!std::ifstream(deck))
    throw SolidError("cannot open '" + deck + "': check the job name (couplet-solid JOB or JOB.inp)");
  model::Model model = model::ModelBuilder::fromFile(deck);
  log << format("  %zu nodes, %zu elements, %zu steps (%.3f s)\n", model.nodes.size(), model.elements.size(),
                model.steps.size(), secondsSince(start));
  // Refuse output we cannot write, before spending time on the steps.
  output::OutputManager::check(model);
  return model;
}

} // namespace

SolidJob::SolidJob(const std::string &deck, std::ostream &log, std::optional<std::string> restart)
    : _log(log), _job(deckPath(deck).substr(0, deckPath(deck).size() - 4)), _model(readDeck(deckPath(deck), log)),
      _output(std::make_unique<output::OutputManager>(
          _model, _job, output::OutputOptions{output::VtuFormat::AppendedBase64, &log})),
      _fingerprint(restart::ModelFingerprint::of(_model)), _restartPath(_job + ".restart")
{
  if (restart) {
    _restartSource = restart->empty() ? _restartPath : std::filesystem::path(*restart);
    readRestart(_restartSource);
  }
}

SolidJob::~SolidJob() = default;

void SolidJob::readRestart(const std::filesystem::path &file)
{
  restart::RestartData d = restart::RestartFile::read(file, _fingerprint);
  const std::string name = file.string();
  if (d.step >= _model.steps.size())
    throw SolidError(name + ": the restart file is of step " + std::to_string(d.step + 1) + ", but " + _job +
                     ".inp has " + std::to_string(_model.steps.size()) +
                     " step(s): restart with the deck the run was started with");
  const model::Step &step = _model.steps[d.step];
  const bool nonlinear = analysis::StructuralSystem::kinematicsOf(_model, d.step) == fe::Kinematics::TotalLagrangian;
  auto describe = [](bool dynamic, bool nlgeom, double alpha) {
    return std::string(dynamic ? "*DYNAMIC" : "*STATIC") + (nlgeom ? " NLGEOM" : " small-strain") +
           (dynamic ? format(" ALPHA=%.9g", alpha) : std::string());
  };
  const bool dynamic = step.procedure == model::Procedure::Dynamic;
  if (step.procedure == model::Procedure::Frequency || dynamic != d.dynamic || nonlinear != d.nonlinear ||
      (dynamic && step.alpha != d.alpha))
    throw SolidError(step.where, "step " + std::to_string(d.step + 1) + " is " +
                                     (step.procedure == model::Procedure::Frequency
                                          ? std::string("a *FREQUENCY step")
                                          : "a " + describe(dynamic, nonlinear, step.alpha) + " step") +
                                     ", but the restart file " + name + " was written in it as a " +
                                     describe(d.dynamic, d.nonlinear, d.alpha) +
                                     " step: restart with the deck the run was started with");
  const double period = step.incrementation.period;
  if (d.state.stepTime > period * (1.0 + 1e-12))
    throw SolidError(step.where, "the restart file " + name + " is at time " + format("%.9g", d.state.stepTime) +
                                     " of step " + std::to_string(d.step + 1) + ", after the end of its period " +
                                     format("%.9g", period) +
                                     ": restart with the step's period of the run that wrote it");
  const bool finished = d.state.stepTime >= period * (1.0 - 1e-12);
  _firstStep = finished ? d.step + 1 : d.step;
  if (_firstStep >= _model.steps.size())
    throw SolidError(name + ": the restart file is at t = " + format("%.9g", d.state.totalTime) +
                     ", the end of step " + std::to_string(d.step + 1) + ", the last step of " + _job +
                     ".inp: nothing is left to run; add a *STEP after it to go on from there");
  _restartTime = d.state.totalTime;
  _output->resume(d.outputs, d.state.totalTime);
  _log << "  restart from " << name << " at t = " << format("%.9g", d.state.totalTime) << " (step " << d.step + 1
       << ", increment " << d.state.increment << ")\n";
  _state = d.state;
  _hasState = true;
  if (!finished)
    _resume = std::move(d);
}

void SolidJob::run()
{
  for (std::size_t s = _firstStep; s < _model.steps.size(); ++s) {
    if (_model.steps[s].procedure == model::Procedure::Frequency) {
      runFrequencyStep(s);
      continue;
    }
    std::unique_ptr<analysis::StructureSolver> solver = beginTimeStep(s);
    analysis::StepRunner::run(
        *solver, &_log, [&](const analysis::StructureSolver &solved, bool last) { writeIncrement(solved, last); },
        &_increments);
    endTimeStep(*solver);
  }
  if (_lastRestart)
    _log << "  restart file: " << _restartPath.string() << " (" << *_lastRestart
         << "); go on with: couplet-solid " << _job << ".inp --restart\n";
  _log << "couplet-solid: done\n";
}

void SolidJob::startAt(double t)
{
  if (_restartTime)
    throw SolidError("the job restarts at t = " + format("%.9g", *_restartTime) + " from its restart file; it "
                     "cannot also start at t = " + format("%.9g", t) + " from the initial conditions");
  if (!std::isfinite(t) || t < 0.0)
    throw SolidError("start time " + format("%.9g", t) + " of " + _job + ": the analysis starts at a time >= 0");
  if (_begun)
    throw SolidError("SolidJob::startAt() after a step of " + _job + " began; call it before the first step");
  _startTime = t;
  _log << "  starting at t = " << format("%.9g", t) << " from the initial conditions\n";
}

std::unique_ptr<analysis::StructureSolver> SolidJob::beginTimeStep(std::size_t s)
{
  if (_resume && s != _resume->step)
    throw SolidError("the job restarts in step " + std::to_string(_resume->step + 1) +
                     " from its restart file; begin there (SolidJob::firstStep()), not in step " +
                     std::to_string(s + 1));
  _output->beginStep(s);
  const model::Step &step = _model.steps[s];
  auto solver = std::make_unique<analysis::StructureSolver>(_model, s, _hasState ? &_state : nullptr, &_log);
  if (_startTime && !_hasState)
    solver->startAtTotalTime(*_startTime);
  _begun = true;
  _increments = analysis::IncrementControl{};
  _stepIterations = 0;
  if (_resume) {
    solver->resume(_resume->state, _resume->stepStartDisplacement);
    _increments = _resume->increments;
    _stepIterations = _resume->stepIterations;
  }
  const bool nonlinear = solver->system().kinematics() == fe::Kinematics::TotalLagrangian;
  const std::string hht = solver->dynamic() ? format(" HHT alpha %g", step.alpha) : std::string();
  _log << format("step %zu (%s): %s%s, %s, %d dofs (%d free), period %g, first increment %g%s\n", s + 1,
                 step.where.str().c_str(), procedureName(step), hht.c_str(),
                 nonlinear ? "NLGEOM (total Lagrangian, St. Venant-Kirchhoff)" : "small strain",
                 solver->system().dofCount(), solver->freeDofCount(), step.incrementation.period,
                 step.incrementation.initial, step.incrementation.direct ? " (DIRECT)" : "");
  if (_resume)
    _log << format("  continuing at step time %.9g, increment %d\n", _resume->state.stepTime,
                   _resume->state.increment);
  _resume.reset();
  _stepStart = std::chrono::steady_clock::now();
  return solver;
}

void SolidJob::writeIncrement(const analysis::StructureSolver &solver, bool lastOfStep)
{
  _stepIterations += solver.lastIterations();
  const analysis::SolverState &x = solver.state();
  const bool reactions = _output->wants("RF");
  const Eigen::VectorXd rf = reactions ? solver.reactions() : Eigen::VectorXd();
  _output->write({x.totalTime, x.increment, &x.displacement, solver.dynamic() ? &x.velocity : nullptr,
                  reactions ? &rf : nullptr},
                 lastOfStep);
  const std::optional<model::RestartRequest> &request = _model.steps[solver.stepIndex()].restart;
  if (request && (lastOfStep || x.increment % request->frequency == 0))
    writeRestart(solver);
}

void SolidJob::writeRestart(const analysis::StructureSolver &solver)
{
  restart::RestartData d;
  d.step = solver.stepIndex();
  d.state = solver.state();
  d.stepStartDisplacement = solver.stepStartDisplacement();
  d.dynamic = solver.dynamic();
  d.nonlinear = solver.system().kinematics() == fe::Kinematics::TotalLagrangian;
  d.alpha = solver.step().alpha;
  d.increments = _increments;
  d.stepIterations = _stepIterations;
  d.outputs = _output->fileSizes();
  restart::RestartFile::write(_restartPath, d, _fingerprint);
  // The coupling history next to the file replaced belongs to it; a coupled run's adapter
  // writes the one of this file (adapter::CoupledSolver::restartFile).
  std::filesystem::remove(_restartPath.string() + ".coupling");
  ++_restartsWritten;
  if (!_lastRestart)
    _log << "  writing " << _restartPath.string() << "\n";
  _lastRestart = format("t = %.9g, step %zu, increment %d", d.state.totalTime, d.step + 1, d.state.increment);
}

void SolidJob::endTimeStep(const analysis::StructureSolver &solver)
{
  _state = solver.saveState();
  _hasState = true;
  const double seconds = secondsSince(_stepStart);
  _log << format("  step %zu done: %d increments, %d Newton iterations, %.3f s (%.4f s per increment), max |u| = "
                 "%.6g\n",
                 solver.stepIndex() + 1, _state.increment, _stepIterations, seconds,
                 _state.increment > 0 ? seconds / _state.increment : 0.0,
                 _state.displacement.size() ? _state.displacement.cwiseAbs().maxCoeff() : 0.0);
}

void SolidJob::runFrequencyStep(std::size_t s)
{
  _output->beginStep(s);
  const model::Step &step = _model.steps[s];
  const analysis::StructuralSystem system(_model, fe::Kinematics::Linear);
  _log << format("step %zu (%s): *FREQUENCY, %d modes, %d dofs, linear stiffness of the undeformed structure\n", s + 1,
                 step.where.str().c_str(), step.frequency.modes, system.dofCount());
  for (const model::Element &e : _model.elements) {
    if (e.type == model::ElementType::C3D8I) {
      _log << format("  note: C3D8I elements (e.g. %d): their incompatible modes are condensed statically and "
                     "carry no mass, while ccx gives them mass; frequencies can differ from ccx's by about 1 %%\n",
                     e.id);
      break;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(system.dofCount());
  const fe::ActiveConditions conditions = fe::ActiveConditions::of(_model, system.dofs(), s);
  const analysis::FrequencyResult result = analysis::FrequencyAnalysis::run(system, step, conditions, u0, &_log);
  // RF of a mode: the nodal forces K phi (f_int is linear in u here).
  const bool reactions = _output->wants("RF");
  std::vector<Eigen::VectorXd> forces(result.modeShapes.size());
  std::vector<output::ModeShape> modes;
  for (std::size_t m = 0; m < result.modeShapes.size(); ++m) {
    if (reactions)
      system.internalForce(result.modeShapes[m], forces[m], nullptr);
    modes.push_back({result.modeNumbers[m], result.eigenvalues[m], &result.modeShapes[m],
                     reactions ? &forces[m] : nullptr});
  }
  _output->writeModes(modes, (_hasState ? _state.totalTime : 0.0) + 1.0);
  _log << format("  step %zu done: %zu modes, %.3f s\n", s + 1, modes.size(), secondsSince(start));
}

} // namespace couplet::solid::job

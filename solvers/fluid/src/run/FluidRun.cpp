// SPDX-License-Identifier: LGPL-3.0-or-later
#include "run/FluidRun.hpp"

#include "config/CaseMeshCheck.hpp"
#include "config/CaseReader.hpp"
#include "config/MeshLoader.hpp"
#include "output/FlowStateFile.hpp"
#include "output/FluidField.hpp"
#include "util/FluidError.hpp"

#include <algorithm>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

namespace couplet::fluid::run {

namespace {

std::string format(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char *fmt, ...)
{
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

std::string clock(double seconds)
{
  const long s = std::lround(std::max(0.0, seconds));
  return format("%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
}

mesh::PolyMesh loadChecked(const config::CaseConfig &config)
{
  mesh::PolyMesh mesh = config::loadMesh(config.mesh);
  config::checkAgainstMesh(config, mesh);
  return mesh;
}

/// The first of start + k interval (k = 1, 2, ...) after @p t by more than round-off.
double nextMultiple(double t, double start, double interval)
{
  const double k = std::floor((t - start) / interval + 1e-9) + 1.0;
  return start + k * interval;
}

} // namespace

FluidRun::FluidRun(const std::string &caseFile, std::ostream &log, std::optional<std::string> restart)
    : _config(config::readCase(caseFile)), _log(log), _end(_config.time.end)
{
  mesh::PolyMesh mesh = loadChecked(_config);
  _fingerprint = mesh::MeshFingerprint::of(mesh);
  _log << "couplet-fluid: case " << caseFile << "\n"
       << "  mesh " << _config.mesh.file << ": " << mesh.cellCount() << " cells, " << mesh.faceCount()
       << " faces, " << mesh.pointCount() << " points, " << mesh.patches().size() << " patches\n";
  _solver = std::make_unique<flow::PimpleSolver>(_config, std::move(mesh));
  const fv::FvGeometry &geometry = _solver->geometry();
  if (geometry.depth() > 0.0)
    _log << "  2D (one cell thick, depth " << geometry.depth() << " m): forces are written per unit depth\n";
  _log << "  fluid: rho " << _config.fluid.density << " kg/m^3, nu " << _config.fluid.viscosity << " m^2/s; time "
       << _config.time.start << " .. " << _config.time.end << " s, step " << _config.time.step << " s; "
       << (_config.motion ? "moving mesh (Laplacian motion)" : "static mesh") << "\n";
  const std::filesystem::path dir(_config.output.directory);
  std::filesystem::create_directories(dir);
  const std::string name = std::filesystem::path(caseFile).stem().string();
  _restartPath = dir / (name + ".restart");

  std::optional<double> restartTime;
  if (restart) {
    const std::filesystem::path file = restart->empty() ? _restartPath : std::filesystem::path(*restart);
    _restartSource = file;
    _solver->restoreState(output::FlowStateFile::read(file, _fingerprint));
    restartTime = _solver->time();
    if (*restartTime >= _config.time.end - 1e-9 * _config.time.step)
      throw FluidError(_config.time.where, "the restart file " + file.string() + " is at t = " +
                                               format("%.9g", *restartTime) + ", not before the end time " +
                                               format("%.9g", _config.time.end) + "; raise time.end to go on");
    _log << "  restart from " << file.string() << " at t = " << format("%.9g", *restartTime) << " (step "
         << _solver->timeIndex() << ")\n";
    _lastRestartTime = *restartTime;
    _restarted = true;
  }
  _series = std::make_unique<output::FluidResultSeries>(_solver->mesh(), dir, name, output::FluidVtuOptions{},
                                                        restartTime);
  for (const auto &[group, patches] : _config.output.forces)
    _forces.emplace_back(patches, std::make_unique<output::ForcesCsvWriter>(dir, group, patches, name,
                                                                            geometry.depth(), restartTime));
  const double t = _solver->time();
  const double start = _config.time.start;
  _nextRestart = _config.output.restartInterval > 0.0 ? nextMultiple(t, start, _config.output.restartInterval) : 1e300;
  if (!restartTime) {
    _nextVtu = start;
    writeOutput(_config.output.vtuInterval > 0.0);
    return;
  }
  // The earlier run wrote the frame of the restart time (when one was due) and the
  // force rows up to it; a restart into a new output directory starts them with a row.
  _nextVtu = _config.output.vtuInterval > 0.0 ? nextMultiple(t, start, _config.output.vtuInterval) : 1e300;
  _lastVtuTime = t;
  for (auto &[patches, writer] : _forces)
    if (!writer->lastKeptTime() || std::abs(*writer->lastKeptTime() - t) > 1e-9 * std::max(1.0, std::abs(t))) {
      const flow::Force f = _solver->force(patches);
      writer->write(t, f.total(), f.pressure, f.viscous);
    }
  _lastForceTime = t;
}

FluidRun::~FluidRun() = default;

void FluidRun::setEndTime(double t)
{
  const double eps = 1e-9 * _config.time.step;
  if (!std::isfinite(t) || t <= _solver->time() + eps || t > _config.time.end + eps)
    throw FluidError(_config.time.where, "--end-time " + format("%.9g", t) + " is not after the start (t = " +
                                             format("%.9g", _solver->time()) + ") and at most time.end = " +
                                             format("%.9g", _config.time.end) + "; give a time in between");
  _end = std::min(t, _config.time.end);
}

int FluidRun::run()
{
  const double end = _end;
  const double dt = _config.time.step;
  while (_solver->time() < end - 1e-9 * dt) {
    // The last step ends exactly at the end time; a remainder that is the step up to
    // round-off is the step itself, so that a run to T and a run to T/2 restarted to T
    // take the same steps.
    const double remaining = end - _solver->time();
    if (std::abs(remaining - dt) <= 1e-9 * dt)
      step(dt);
    else
      step(remaining < 1.5 * dt && remaining > 0.5 * dt ? remaining : std::min(dt, remaining));
  }
  writeOutput(true);
  if (_solver->time() != _lastRestartTime)
    writeRestart();
  printSummary();
  return _steps;
}

void FluidRun::step(double dt, bool output)
{
  _solver->preSolve(dt);
  _solver->solve();
  _solver->postSolve();
  ++_steps;
  const flow::StepReport &r = _solver->report();
  _wallSeconds += r.wallSeconds;
  _motionSeconds += r.motionSeconds;
  _pressureIterations += r.pressureIterations;
  if (!output) {
    progress();
    return;
  }
  writeOutput();
  writeRestartIfDue();
  progress();
}

void FluidRun::writeRestartIfDue()
{
  if (_solver->time() < _nextRestart - 1e-9 * _config.time.step)
    return;
  writeRestart();
  while (_nextRestart <= _solver->time() + 1e-9 * _config.time.step)
    _nextRestart += _config.output.restartInterval;
}

void FluidRun::writeRestart()
{
  output::FlowStateFile::write(_restartPath, _solver->saveState(), _fingerprint);
  // The coupling history next to the file replaced belongs to it; a coupled run's adapter
  // writes the one of this file (adapter::CoupledSolver::restartFile).
  std::filesystem::remove(_restartPath.string() + ".coupling");
  _lastRestartTime = _solver->time();
  ++_restartsWritten;
}

void FluidRun::writeOutput(bool final)
{
  const double t = _solver->time();
  if (t != _lastForceTime) {
    for (auto &[patches, writer] : _forces) {
      const flow::Force f = _solver->force(patches);
      writer->write(t, f.total(), f.pressure, f.viscous);
    }
    _lastForceTime = t;
  }
  const double interval = _config.output.vtuInterval;
  const double eps = 1e-9 * _config.time.step;
  const bool due = (interval > 0.0 && t >= _nextVtu - eps) || (final && t != _lastVtuTime);
  if (!due)
    return;
  const auto &u = _solver->velocity().cells();
  const auto &p = _solver->pressure().cells();
  std::vector<double> pressure(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    pressure[i] = _solver->density() * p[i];
  std::vector<output::FluidField> cells{output::FluidField::vector("U", u), output::FluidField::scalar("p", pressure)};
  std::vector<output::FluidField> points;
  std::vector<Eigen::Vector3d> displacement;
  if (_solver->meshMotion() != nullptr) {
    displacement = _solver->meshMotion()->pointDisplacement();
    points.push_back(output::FluidField::vector("pointDisplacement", displacement));
  }
  _series->write(t, cells, points);
  _lastVtuTime = t;
  if (interval > 0.0)
    while (_nextVtu <= t + eps)
      _nextVtu += interval;
}

void FluidRun::progress()
{
  const flow::StepReport &r = _solver->report();
  std::string line = format("step %6d  t %.6g  dt %.3g  Co %.3f (mean %.3f)", r.timeIndex, r.time, r.dt, r.courantMax,
                            r.courantMean);
  const char *names[3] = {"Ux", "Uy", "Uz"};
  for (int d = 0; d < 3; ++d)
    if (_solver->geometry().solvedDirections()[d] != 0)
      line += format("  %s %.2e", names[d], r.velocityResidual[d]);
  line += format(" (%d)  p %.2e (%d)  cont %.1e  %.3f s", r.velocityIterations, r.pressureResidual,
                 r.pressureIterations, r.continuityError, r.wallSeconds);
  if (_solver->meshMotion() != nullptr)
    line += format(" (motion %.3f)", r.motionSeconds);
  const double left = (_end - r.time) / r.dt * (_wallSeconds / _steps);
  line += "  left " + clock(left);
  _log << line << "\n";
  _log.flush();
}

void FluidRun::printSummary()
{
  if (_steps == 0)
    return;
  _log << format("couplet-fluid: %d steps to t = %.6g in %.2f s: %.4f s per step (mesh motion %.4f), %.1f pressure "
                 "iterations per step\n",
                 _steps, _solver->time(), _wallSeconds, _wallSeconds / _steps, _motionSeconds / _steps,
                 static_cast<double>(_pressureIterations) / _steps);
  for (const auto &[patches, writer] : _forces)
    _log << "  forces: " << writer->path().string() << "\n";
  _log << "  results: " << _series->pvdPath().string() << "\n";
  if (_lastRestartTime == _solver->time())
    _log << "  restart: " << _restartPath.string() << " (t = " << format("%.9g", _lastRestartTime)
         << "; go on with --restart" << (_end < _config.time.end ? "" : " and a later time.end") << ")\n";
}

} // namespace couplet::fluid::run

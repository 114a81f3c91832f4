// SPDX-License-Identifier: LGPL-3.0-or-later
#include "SolidAdapter.hpp"

#include "adapter/AdapterError.hpp"
#include "common/Suggest.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>

namespace couplet::adapter {

namespace {

std::string upper(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

} // namespace

SolidAdapter::SolidAdapter(const AdapterConfig &config, solid::job::SolidJob &job) : _job(job)
{
  for (const InterfaceConfig &c : config.interfaces) {
    auto fail = [&](const DataConfig &d, const std::string &fix) {
      throw AdapterError(c.where + ": interface '" + c.mesh + "': couplet-solid cannot " +
                         (std::find_if(c.read.begin(), c.read.end(), [&](const DataConfig &r) { return &r == &d; }) !=
                                  c.read.end()
                              ? "read "
                              : "write ") +
                         kindName(d.kind) + " ('" + d.name + "') at " + locationName(c.location) + "; " + fix);
    };
    if (c.location != Location::Points)
      for (const DataConfig &d : c.read)
        fail(d, "couple the structure at its nodes (`nodes-mesh:` or `location: points`) and read Force");
    for (const DataConfig &d : c.read)
      if (d.kind != DataKind::Force)
        fail(d, d.kind == DataKind::Stress ? "let the fluid write Force (face force) and read Force at the nodes"
                                           : "the structure reads Force and writes Displacement");
    for (const DataConfig &d : c.write)
      if (d.kind != DataKind::Displacement && d.kind != DataKind::DisplacementDelta)
        fail(d, "the structure writes Displacement or DisplacementDelta");
    if (c.location != Location::Points && !c.write.empty())
      fail(c.write.front(), "write displacements at the nodes (`nodes-mesh:` or `location: points`)");
    _interfaces.push_back({c, nodesOf(c), nullptr, 1.0});
  }
  startStep(_job.firstStep()); // after a restart: the step of the restart file, mid-step
  if (!_solver)
    throw AdapterError(config.file + ": the deck has no *STATIC or *DYNAMIC step to couple; add one (e.g. *STEP, "
                                     "NLGEOM / *DYNAMIC, DIRECT)");
  _previous = _solver->saveState();
}

SolidAdapter::~SolidAdapter() = default;

std::vector<int> SolidAdapter::nodesOf(const InterfaceConfig &c) const
{
  const solid::model::Model &model = _job.model();
  const std::string p = upper(c.patch);
  for (const std::string &name : {"N" + p, p})
    if (auto it = model.nodeSets.find(name); it != model.nodeSets.end())
      return it->second.nodes;
  for (const std::string &name : {p, "S" + p})
    if (model.surfaces.count(name) != 0)
      return solid::analysis::InterfaceSurface::of(model, name).nodes;
  std::vector<std::string> names;
  for (const auto &[name, set] : model.nodeSets)
    names.push_back("NSET " + name);
  for (const auto &[name, surface] : model.surfaces)
    names.push_back("SURFACE " + name);
  throw AdapterError(c.where + ": patch '" + c.patch + "' is neither a node set (N" + p + " or " + p +
                     ") nor a surface (" + p + " or S" + p + ") of " + _job.job() + ".inp; the deck has " +
                     common::joinNames(names) + ". Add `*NSET, NSET=N" + p + "` with the interface nodes");
}

void SolidAdapter::startStep(std::size_t first)
{
  const solid::model::Model &model = _job.model();
  _solver.reset();
  for (_step = first; _step < model.steps.size(); ++_step) {
    if (model.steps[_step].procedure == solid::model::Procedure::Frequency) {
      _job.runFrequencyStep(_step);
      continue;
    }
    _solver = _job.beginTimeStep(_step);
    _solver->startAccelerations(); // from the deck's loads, before any coupling load
    return;
  }
}

double SolidAdapter::timeStep() const
{
  const solid::model::Incrementation &inc = _solver->step().incrementation;
  return std::min(inc.initial, inc.period - _solver->stepTime());
}

double SolidAdapter::time() const { return _solver->state().totalTime; }

Eigen::Vector3d SolidAdapter::displacement(int node, const solid::analysis::SolverState &state) const
{
  return state.displacement.segment<3>(_solver->system().dofs().dofOfNode(node, 0));
}

void SolidAdapter::defineMeshes(Participant &participant)
{
  const solid::model::Model &model = _job.model();
  for (Interface &i : _interfaces) {
    std::vector<Eigen::Vector3d> items;
    double zmin = 1e300, zmax = -1e300;
    for (int n : i.nodes) {
      const auto &x = model.nodes[model.nodeIndex.at(n)].x;
      items.emplace_back(x[0], x[1], x[2]);
      zmin = std::min(zmin, x[2]);
      zmax = std::max(zmax, x[2]);
    }
    i.mesh = std::make_unique<InterfaceMesh>(participant, i.config, items);
    if (i.mesh->dimensions() == 2) {
      i.depth = zmax - zmin;
      if (!(i.depth > 0.0))
        throw AdapterError(i.config.where + ": mesh '" + i.config.mesh + "' is 2D, so the structure must have a "
                           "depth in z (one element through it, u_z fixed for plane strain), but the nodes of '" +
                           i.config.patch + "' all have z = " + std::to_string(zmin));
    }
  }
}

void SolidAdapter::writeData(Participant &participant)
{
  for (Interface &i : _interfaces)
    for (const DataConfig &d : i.config.write) {
      std::vector<Eigen::Vector3d> values;
      for (int n : i.nodes) {
        Eigen::Vector3d u = displacement(n, _solver->state());
        if (d.kind == DataKind::DisplacementDelta)
          u -= displacement(n, _previous);
        values.push_back(u);
      }
      i.mesh->write(participant, d.name, values, InterfaceMesh::Combine::Mean);
    }
}

void SolidAdapter::readData(const Participant &participant, double relativeTime)
{
  for (Interface &i : _interfaces)
    for (const DataConfig &d : i.config.read) {
      const std::vector<Eigen::Vector3d> f = i.mesh->read(participant, d.name, relativeTime, InterfaceMesh::Spread::Split);
      Eigen::Matrix<double, Eigen::Dynamic, 3> forces(static_cast<Eigen::Index>(f.size()), 3);
      const double depth = i.mesh->dimensions() == 2 ? i.depth : 1.0;
      for (std::size_t n = 0; n < f.size(); ++n)
        forces.row(static_cast<Eigen::Index>(n)) = depth * f[n].transpose();
      _solver->setNodalForces(i.nodes, forces);
    }
}

void SolidAdapter::saveCheckpoint() { _checkpoint = _solver->saveState(); }

void SolidAdapter::restoreCheckpoint() { _solver->restoreState(_checkpoint); }

void SolidAdapter::step(double dt)
{
  if (_solver->finished()) {
    _job.endTimeStep(*_solver);
    startStep(_step + 1);
    if (!_solver)
      throw AdapterError("the deck's last *STATIC or *DYNAMIC step ended at t = " + std::to_string(time()) +
                         " before the coupling did; lengthen its period (the *DYNAMIC data line, field 2) to the "
                         "coupling's max-time");
  }
  _previous = _solver->saveState();
  _solver->preSolve(dt);
  _solver->solve();
  _solver->postSolve();
}

void SolidAdapter::windowComplete() { _job.writeIncrement(*_solver, _solver->finished()); }

void SolidAdapter::finish()
{
  // A coupling that ends inside the step (a part of a long run, --max-time) leaves a
  // restart file of its end to go on from.
  _job.writeRestart(*_solver);
  _job.endTimeStep(*_solver);
  std::cout.flush();
}

} // namespace couplet::adapter

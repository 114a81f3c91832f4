// SPDX-License-Identifier: LGPL-3.0-or-later
#include "FluidAdapter.hpp"

#include "adapter/AdapterError.hpp"

namespace couplet::adapter {

namespace {

[[noreturn]] void unsupported(const InterfaceConfig &c, const DataConfig &d, bool read)
{
  const std::string what = std::string(read ? "read " : "write ") + kindName(d.kind);
  std::string fix;
  if (d.kind == DataKind::Force || d.kind == DataKind::Stress)
    fix = read ? "the fluid writes forces and reads displacements" : "write it with `location: face-centres`";
  else
    fix = read ? "read it with `location: points`" : "the fluid reads displacements and writes forces";
  throw AdapterError(c.where + ": interface '" + c.mesh + "': couplet-fluid cannot " + what + " at " +
                     locationName(c.location) + " ('" + d.name + "'); " + fix);
}

} // namespace

FluidAdapter::FluidAdapter(const AdapterConfig &config, fluid::run::FluidRun &run) : _run(run)
{
  for (const InterfaceConfig &c : config.interfaces) {
    const bool points = c.location == Location::Points;
    for (const DataConfig &d : c.read)
      if (!points || d.kind == DataKind::Force || d.kind == DataKind::Stress)
        unsupported(c, d, true);
    for (const DataConfig &d : c.write)
      if (points || d.kind == DataKind::Displacement || d.kind == DataKind::DisplacementDelta)
        unsupported(c, d, false);
    if (run.restarted())
      for (const DataConfig &d : c.read)
        if (d.kind == DataKind::DisplacementDelta)
          throw AdapterError(c.where + ": interface '" + c.mesh + "' reads " + d.name + " (DisplacementDelta): a "
                             "restarted couplet-fluid does not know the displacement summed by the earlier run; "
                             "couple Displacement (absolute) to restart");
    _interfaces.push_back({c, nullptr, {}, {}, {}});
  }
}

double FluidAdapter::timeStep() const { return _run.config().time.step; }
double FluidAdapter::time() const { return _run.solver().time(); }
bool FluidAdapter::restarted() const { return _run.restarted(); }

void FluidAdapter::defineMeshes(Participant &participant)
{
  fluid::flow::PimpleSolver &solver = _run.solver();
  for (Interface &i : _interfaces) {
    const bool points = i.config.location == Location::Points;
    std::vector<Eigen::Vector3d> items;
    try {
      // The coupling mesh is the patch as read, also when a restart has moved it: the
      // structure defines its mesh undeformed, and the mappings must be those of the first run.
      const auto initial = fluid::flow::PimpleSolver::Positions::Initial;
      items = points ? solver.patchPoints(i.config.patch, initial) : solver.patchFaceCentres(i.config.patch, initial);
      if (points && !i.config.read.empty()) // a patch the mesh motion does not couple fails here, not later
        solver.setPatchDisplacement(i.config.patch, std::vector<Eigen::Vector3d>(items.size(), Eigen::Vector3d::Zero()));
    } catch (const std::exception &e) {
      throw AdapterError(i.config.where + ": interface '" + i.config.mesh + "' on patch '" + i.config.patch +
                         "': " + e.what());
    }
    i.mesh = std::make_unique<InterfaceMesh>(participant, i.config, items);
    if (i.mesh->dimensions() == 2 && solver.geometry().depth() <= 0.0)
      throw AdapterError(i.config.where + ": mesh '" + i.config.mesh + "' is 2D but the fluid mesh is not one cell "
                         "thick with empty front and back patches; make the coupling mesh dimensions=\"3\"");
    if (points)
      i.displacement.assign(items.size(), Eigen::Vector3d::Zero());
  }
}

void FluidAdapter::writeData(Participant &participant)
{
  const fluid::flow::PimpleSolver &solver = _run.solver();
  for (Interface &i : _interfaces) {
    if (i.config.write.empty())
      continue;
    const std::vector<Eigen::Vector3d> traction = solver.faceTractions(i.config.patch);
    for (const DataConfig &d : i.config.write) {
      std::vector<Eigen::Vector3d> values = traction;
      if (d.kind == DataKind::Force) {
        // Per unit depth on a 2D coupling mesh, so that the structure may have its own depth.
        const double perDepth = i.mesh->dimensions() == 2 ? 1.0 / solver.geometry().depth() : 1.0;
        const std::vector<Eigen::Vector3d> areas = solver.patchFaceAreas(i.config.patch);
        for (std::size_t f = 0; f < values.size(); ++f)
          values[f] *= areas[f].norm() * perDepth;
      }
      i.mesh->write(participant, d.name, values, InterfaceMesh::Combine::Sum);
    }
  }
}

void FluidAdapter::readData(const Participant &participant, double relativeTime)
{
  fluid::flow::PimpleSolver &solver = _run.solver();
  for (Interface &i : _interfaces) {
    for (const DataConfig &d : i.config.read) {
      std::vector<Eigen::Vector3d> values = i.mesh->read(participant, d.name, relativeTime, InterfaceMesh::Spread::Copy);
      if (d.kind == DataKind::DisplacementDelta)
        for (std::size_t p = 0; p < values.size(); ++p)
          values[p] += i.displacement[p];
      i.next = values;
      solver.setPatchDisplacement(i.config.patch, values);
    }
  }
}

void FluidAdapter::saveCheckpoint()
{
  _checkpoint = _run.solver().saveState();
  for (Interface &i : _interfaces)
    i.checkpoint = i.displacement;
}

void FluidAdapter::restoreCheckpoint()
{
  _run.solver().restoreState(_checkpoint);
  for (Interface &i : _interfaces)
    i.displacement = i.checkpoint;
}

void FluidAdapter::step(double dt)
{
  // The case's end time bounds a coupled run as the deck's step period bounds the solid's:
  // a case that ends before the coupling is an input error, not something to run past.
  const auto &time = _run.config().time;
  if (_run.solver().time() + dt > time.end + 1e-9 * time.step)
    throw AdapterError(time.where.str() + ": the case ends at time.end = " + std::to_string(time.end) +
                       " s, before the coupling does (the next step would end at " +
                       std::to_string(_run.solver().time() + dt) + " s); raise time.end to the coupling's max-time");
  _run.step(dt, false);
  for (Interface &i : _interfaces)
    if (!i.next.empty())
      i.displacement = i.next;
}

void FluidAdapter::windowComplete()
{
  // Converged windows only: a restart file holds an accepted state.
  _run.writeOutput();
  _run.writeRestartIfDue();
}

void FluidAdapter::finish()
{
  _run.writeOutput(true);
  if (_run.solver().time() != _run.lastRestartTime())
    _run.writeRestart();
  _run.printSummary();
}

} // namespace couplet::adapter

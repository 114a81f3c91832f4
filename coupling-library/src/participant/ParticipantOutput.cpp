// SPDX-License-Identifier: LGPL-3.0-or-later
#include "participant/ParticipantOutput.hpp"

#include "util/Check.hpp"

namespace couplet::participant {

ParticipantOutput::ParticipantOutput(const config::ParticipantConfig &participant, std::vector<io::MeshFields> meshes,
                                     std::optional<double> restartTime)
    : _meshes(std::move(meshes)) {
  for (const auto &e : participant.exports)
    _exporters.push_back(
        std::make_unique<io::VtuExporter>(e.directory, participant.name, e.everyNTimeWindows, e.everyIteration));
  for (const auto &w : participant.watchPoints) {
    const io::MeshFields *fields = nullptr;
    for (const auto &m : _meshes)
      if (m.mesh->name() == w.mesh) fields = &m;
    COUPLET_ASSERT(fields);  // the configuration checks that the mesh belongs to the participant
    auto watchPoint = std::make_unique<io::WatchPoint>(w.name, w.coordinate, ".", participant.name);
    watchPoint->initialize(*fields, restartTime);
    _watchPoints.push_back(std::move(watchPoint));
  }
}

void ParticipantOutput::writeInitial(double time) {
  for (auto &w : _watchPoints) w->write(time);
  for (auto &e : _exporters) writeAll(*e, "init", time);
}

void ParticipantOutput::afterAdvance(const coupling::CouplingScheme &scheme) {
  if (scheme.isTimeWindowComplete()) {
    _iterationsInWindow = 0;
    for (auto &w : _watchPoints) w->write(scheme.time());
    const int finished = scheme.windowIndex() - 1;
    for (auto &e : _exporters)
      if (e->wantsWindow(finished)) writeAll(*e, "dt" + std::to_string(finished), scheme.time());
  } else if (scheme.requiresReadingCheckpoint()) {
    ++_iterationsInWindow;
    const std::string label = "dt" + std::to_string(scheme.windowIndex()) + ".it" + std::to_string(_iterationsInWindow);
    for (auto &e : _exporters)
      if (e->everyIteration()) writeAll(*e, label, scheme.time());
  }
}

void ParticipantOutput::writeAll(io::VtuExporter &exporter, const std::string &label, double time) {
  for (const auto &m : _meshes) exporter.write(m, label, time);
}

} // namespace couplet::participant

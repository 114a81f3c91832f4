// SPDX-License-Identifier: LGPL-3.0-or-later
// The public facade: forwards to ParticipantImpl, telling the peer on failure.
#include "participant/ParticipantImpl.hpp"
#include "util/Check.hpp"

#include <couplet/Participant.hpp>

namespace couplet {

namespace {
void checkMultiple(std::size_t n, int per, const char *call) {
  COUPLET_CHECK(n % per == 0, call << ": " << n << " vertex ids is not a multiple of " << per);
}
} // namespace

Participant::Participant(std::string_view participantName, std::string_view configurationFile,
                         int solverProcessIndex, int solverProcessSize)
    : _impl(std::make_unique<ParticipantImpl>(participantName, configurationFile, solverProcessIndex,
                                              solverProcessSize)) {}

Participant::~Participant() = default;

void Participant::initialize() {
  _impl->guarded([&] { _impl->initialize(); });
}
void Participant::advance(double dt) {
  _impl->guarded([&] { _impl->advance(dt); });
}
void Participant::finalize() {
  _impl->guarded([&] { _impl->finalize(); });
}
int Participant::getMeshDimensions(std::string_view mesh) const { return _impl->meshDimensions(mesh); }
int Participant::getDataDimensions(std::string_view mesh, std::string_view data) const {
  return _impl->dataDimensions(mesh, data);
}
bool Participant::isCouplingOngoing() const { return _impl->isCouplingOngoing(); }
void Participant::setStartTime(double time) { _impl->setStartTime(time); }
void Participant::writeCouplingState(std::string_view path) const { _impl->writeCouplingState(path); }
void Participant::readCouplingState(std::string_view path) { _impl->readCouplingState(path); }
TimeBreakdown Participant::timeBreakdown() const { return _impl->timeBreakdown(); }
bool Participant::isTimeWindowComplete() const { return _impl->isTimeWindowComplete(); }
double Participant::getMaxTimeStepSize() const { return _impl->maxTimeStepSize(); }
bool Participant::requiresInitialData() { return _impl->requiresInitialData(); }
bool Participant::requiresWritingCheckpoint() { return _impl->requiresWritingCheckpoint(); }
bool Participant::requiresReadingCheckpoint() { return _impl->requiresReadingCheckpoint(); }
bool Participant::requiresMeshConnectivityFor(std::string_view mesh) const {
  return _impl->requiresMeshConnectivityFor(mesh);
}
bool Participant::requiresGradientDataFor(std::string_view mesh, std::string_view data) const {
  (void)_impl->dataDimensions(mesh, data);
  return false;
}

VertexID Participant::setMeshVertex(std::string_view mesh, span<const double> position) {
  COUPLET_CHECK(static_cast<int>(position.size()) == _impl->meshDimensions(mesh),
                "setMeshVertex(\"" << mesh << "\"): " << position.size() << " coordinates given, the mesh has "
                                   << _impl->meshDimensions(mesh) << " dimensions");
  return _impl->setMeshVertices(mesh, position.data(), 1);
}
int Participant::getMeshVertexSize(std::string_view mesh) const { return _impl->meshVertexSize(mesh); }
void Participant::setMeshVertices(std::string_view mesh, span<const double> positions, span<VertexID> ids) {
  const int dim = _impl->meshDimensions(mesh);
  COUPLET_CHECK(positions.size() == ids.size() * dim,
                "setMeshVertices(\"" << mesh << "\"): " << positions.size() << " coordinates for " << ids.size()
                                     << " ids; a " << dim << "D mesh needs " << ids.size() * dim);
  const int first = _impl->setMeshVertices(mesh, positions.data(), ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = first + static_cast<int>(i);
}
void Participant::setMeshEdge(std::string_view mesh, VertexID a, VertexID b) {
  const int ids[] = {a, b};
  _impl->setCells(mesh, ids, 2, ParticipantImpl::CellKind::Edge);
}
void Participant::setMeshEdges(std::string_view mesh, span<const VertexID> ids) {
  checkMultiple(ids.size(), 2, "setMeshEdges()");
  _impl->setCells(mesh, ids.data(), ids.size(), ParticipantImpl::CellKind::Edge);
}
void Participant::setMeshTriangle(std::string_view mesh, VertexID a, VertexID b, VertexID c) {
  const int ids[] = {a, b, c};
  _impl->setCells(mesh, ids, 3, ParticipantImpl::CellKind::Triangle);
}
void Participant::setMeshTriangles(std::string_view mesh, span<const VertexID> ids) {
  checkMultiple(ids.size(), 3, "setMeshTriangles()");
  _impl->setCells(mesh, ids.data(), ids.size(), ParticipantImpl::CellKind::Triangle);
}
void Participant::setMeshQuad(std::string_view mesh, VertexID a, VertexID b, VertexID c, VertexID d) {
  const int ids[] = {a, b, c, d};
  _impl->setCells(mesh, ids, 4, ParticipantImpl::CellKind::Quad);
}
void Participant::setMeshQuads(std::string_view mesh, span<const VertexID> ids) {
  checkMultiple(ids.size(), 4, "setMeshQuads()");
  _impl->setCells(mesh, ids.data(), ids.size(), ParticipantImpl::CellKind::Quad);
}
void Participant::setMeshTetrahedron(std::string_view mesh, VertexID a, VertexID b, VertexID c, VertexID d) {
  const int ids[] = {a, b, c, d};
  _impl->setCells(mesh, ids, 4, ParticipantImpl::CellKind::Tetrahedron);
}
void Participant::setMeshTetrahedra(std::string_view mesh, span<const VertexID> ids) {
  checkMultiple(ids.size(), 4, "setMeshTetrahedra()");
  _impl->setCells(mesh, ids.data(), ids.size(), ParticipantImpl::CellKind::Tetrahedron);
}

void Participant::writeData(std::string_view mesh, std::string_view data, span<const VertexID> ids,
                            span<const double> values) {
  _impl->guarded([&] { _impl->writeData(mesh, data, ids, values); });
}
void Participant::readData(std::string_view mesh, std::string_view data, span<const VertexID> ids,
                           double relativeReadTime, span<double> values) const {
  // guarded() may drop the connection after telling the peer; that is not a logical
  // change of the participant's observable state, hence the const_cast.
  auto &impl = const_cast<ParticipantImpl &>(*_impl);
  impl.guarded([&] { impl.readData(mesh, data, ids, relativeReadTime, values); });
}

const char *versionInformation() { return COUPLET_VERSION_STRING; }

} // namespace couplet

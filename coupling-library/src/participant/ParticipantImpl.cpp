// SPDX-License-Identifier: LGPL-3.0-or-later
#include "participant/ParticipantImpl.hpp"

#include "com/Connect.hpp"
#include "config/ConfigurationReader.hpp"
#include "com/ByteWriter.hpp"
#include "participant/AccelerationFactory.hpp"
#include "participant/CouplingStateFile.hpp"
#include "participant/MappingFactory.hpp"
#include "participant/MeshExchange.hpp"
#include "util/Check.hpp"
#include "util/Stopwatch.hpp"
#include "util/Suggest.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace couplet {

using participant::DataSlot;

namespace {

std::vector<std::string> keys(const std::map<std::string, std::unique_ptr<mesh::Mesh>, std::less<>> &meshes) {
  std::vector<std::string> out;
  for (const auto &[name, m] : meshes) out.push_back(name);
  return out;
}

const char *stateName(int s) {
  static const char *names[] = {"constructed", "initialized", "finalized", "failed"};
  return names[s];
}

} // namespace

ParticipantImpl::ParticipantImpl(std::string_view name, std::string_view configurationFile, int rank, int size)
    : _name(name) {
  util::Logger::setContext(_name, rank);
  COUPLET_CHECK(size == 1 && rank == 0,
                "participant '" << _name << "' was created with rank " << rank << " of " << size
                << " processes; MPI-parallel participants are not supported yet, run the solver on one process "
                   "(Participant(name, config, 0, 1))");
  _config = config::readConfiguration(std::string(configurationFile));
  config::checkParticipantName(_config, _name);
  _me = _config.findParticipant(_name);
  COUPLET_ASSERT(_me);
  for (const auto &s : _config.couplingSchemes) {
    if (s.first != _name && s.second != _name) continue;
    COUPLET_CHECK(!_schemeConfig, _config.file << ": participant '" << _name
                  << "' takes part in more than one coupling scheme; coupling more than two participants "
                     "(multi or compositional schemes) is not supported yet");
    _schemeConfig = &s;
  }
  COUPLET_CHECK(_schemeConfig, _config.file << ": participant '" << _name
                << "' is in no coupling scheme; add a <coupling-scheme:...> with <participants first=\"" << _name
                << "\" second=\"...\"/>");
  for (const auto &m : _me->provideMeshes) {
    const auto *mc = _config.findMesh(m);
    _meshes.emplace(m, std::make_unique<mesh::Mesh>(m, mc->dimensions));
  }
  for (const auto &r : _me->receiveMeshes) {
    const auto *mc = _config.findMesh(r.mesh);
    _meshes.emplace(r.mesh, std::make_unique<mesh::Mesh>(r.mesh, mc->dimensions));
  }
  COUPLET_INFO(_log, "participant '" << _name << "' configured from " << _config.file);
}

ParticipantImpl::~ParticipantImpl() {
  if (_state == State::Initialized) {
    try {
      finalize();
    } catch (const Error &error) {
      COUPLET_ERROR_LOG(_log, "finalize() in the destructor failed: " << error.what());
    }
  }
}

void ParticipantImpl::requireState(State state, const char *call) const {
  if (_state == state) return;
  if (_state == State::Failed)
    COUPLET_THROW(call << " was called after an earlier call failed; the coupling is over, end the solver");
  if (state == State::Constructed)
    COUPLET_THROW(call << " must be called before initialize() (participant '" << _name << "' is "
                       << stateName(int(_state)) << ")");
  if (state == State::Initialized && _state == State::Constructed)
    COUPLET_THROW(call << " must be called after initialize(); call initialize() once all meshes are defined");
  COUPLET_THROW(call << " was called after finalize(); participant '" << _name << "' is finalized");
}

mesh::Mesh &ParticipantImpl::providedMesh(std::string_view name, const char *call) {
  const mesh::Mesh &m = anyMesh(name, call);
  const auto &provided = _me->provideMeshes;
  COUPLET_CHECK(std::find(provided.begin(), provided.end(), m.name()) != provided.end(),
                call << ": mesh '" << m.name() << "' is received by participant '" << _name
                     << "' from its provider; only meshes with <provide-mesh name=\"" << m.name()
                     << "\"/> can be defined" << util::didYouMean(std::string(name), provided));
  return const_cast<mesh::Mesh &>(m);
}

const mesh::Mesh &ParticipantImpl::anyMesh(std::string_view name, const char *call) const {
  auto it = _meshes.find(name);
  COUPLET_CHECK(it != _meshes.end(), call << ": participant '" << _name << "' has no mesh '" << name
                << "'" << util::didYouMean(std::string(name), keys(_meshes)) << "; its meshes are "
                << util::joinChoices(keys(_meshes)));
  return *it->second;
}

DataSlot &ParticipantImpl::slot(const std::string &data, const std::string &meshName) {
  auto key = std::make_pair(data, meshName);
  auto it = _slots.find(key);
  if (it != _slots.end()) return *it->second;
  const auto *dc = _config.findData(data);
  const mesh::Mesh &m = *_meshes.at(meshName);
  const int components = dc->isVector ? m.dimensions() : 1;
  auto created = std::make_unique<DataSlot>(data, meshName, components, dc->waveformDegree,
                                            static_cast<Eigen::Index>(m.vertexCount()) * components);
  created->waveform.setSample(0.0, Eigen::VectorXd::Zero(created->waveform.size()));
  return *_slots.emplace(key, std::move(created)).first->second;
}

const DataSlot *ParticipantImpl::findSlot(std::string_view data, std::string_view meshName) const {
  auto it = _slots.find(std::make_pair(std::string(data), std::string(meshName)));
  return it == _slots.end() ? nullptr : it->second.get();
}

int ParticipantImpl::meshDimensions(std::string_view mesh) const {
  return anyMesh(mesh, "getMeshDimensions()").dimensions();
}

int ParticipantImpl::dataDimensions(std::string_view meshName, std::string_view data) const {
  const mesh::Mesh &m = anyMesh(meshName, "getDataDimensions()");
  const auto *mc = _config.findMesh(m.name());
  COUPLET_CHECK(std::find(mc->useData.begin(), mc->useData.end(), data) != mc->useData.end(),
                "getDataDimensions(): mesh '" << m.name() << "' does not use data '" << data << "'"
                << util::didYouMean(std::string(data), mc->useData));
  return _config.findData(std::string(data))->isVector ? m.dimensions() : 1;
}

int ParticipantImpl::setMeshVertices(std::string_view meshName, const double *positions, std::size_t count) {
  requireState(State::Constructed, "setMeshVertices()");
  mesh::Mesh &m = providedMesh(meshName, "setMeshVertices()");
  for (const auto &[key, d] : _slots)
    COUPLET_CHECK(key.second != m.name(), "setMeshVertices(\"" << m.name() << "\") after initial data were "
                  "written on this mesh; define all vertices first, then write the initial data");
  for (std::size_t i = 0; i < count * m.dimensions(); ++i)
    COUPLET_CHECK(std::isfinite(positions[i]), "setMeshVertices(\"" << m.name() << "\"): coordinate " << i
                  << " of the given positions is " << positions[i] << "; pass finite coordinates");
  return m.addVertices(positions, count);
}

int ParticipantImpl::meshVertexSize(std::string_view meshName) const {
  return static_cast<int>(anyMesh(meshName, "getMeshVertexSize()").vertexCount());
}

void ParticipantImpl::setCells(std::string_view meshName, const int *ids, std::size_t idCount, CellKind kind) {
  static const char *calls[] = {"setMeshEdges()", "setMeshTriangles()", "setMeshQuads()", "setMeshTetrahedra()"};
  static const std::size_t vertices[] = {2, 3, 4, 4};
  const char *call = calls[static_cast<int>(kind)];
  const std::size_t perCell = vertices[static_cast<int>(kind)];
  requireState(State::Constructed, call);
  mesh::Mesh &m = providedMesh(meshName, call);
  COUPLET_CHECK(idCount % perCell == 0, call << ": " << idCount << " vertex ids is not a multiple of " << perCell);
  for (std::size_t i = 0; i < idCount; ++i)
    COUPLET_CHECK(ids[i] >= 0 && static_cast<std::size_t>(ids[i]) < m.vertexCount(),
                  call << ": vertex id " << ids[i] << " does not exist on mesh '" << m.name() << "' ("
                       << m.vertexCount() << " vertices); set the vertices first");
  for (std::size_t i = 0; i < idCount; i += perCell) {
    switch (kind) {
    case CellKind::Edge: m.addEdge(ids[i], ids[i + 1]); break;
    case CellKind::Triangle: m.addTriangle(ids[i], ids[i + 1], ids[i + 2]); break;
    case CellKind::Quad: m.addQuad(ids[i], ids[i + 1], ids[i + 2], ids[i + 3]); break;
    case CellKind::Tetrahedron: m.addTetrahedron(ids[i], ids[i + 1], ids[i + 2], ids[i + 3]); break;
    }
  }
}

void ParticipantImpl::setStartTime(double time) {
  requireState(State::Constructed, "setStartTime()");
  COUPLET_CHECK(std::isfinite(time) && time >= 0.0,
                "setStartTime(" << time << "): the restart time must be a finite time >= 0");
  _startTime = time;
}

void ParticipantImpl::writeCouplingState(std::string_view path) const {
  requireState(State::Initialized, "writeCouplingState()");
  participant::CouplingStateFile file;
  file.participant = _name;
  file.time = _scheme->time();
  com::ByteWriter state;
  _scheme->writeState(state);
  file.state = state.take();
  file.write(std::string(path));
}

void ParticipantImpl::readCouplingState(std::string_view path) {
  requireState(State::Constructed, "readCouplingState()");
  COUPLET_CHECK(_startTime, "readCouplingState(\"" << path << "\"): call setStartTime() first; the coupling "
                "history continues a restarted run");
  participant::CouplingStateFile file = participant::CouplingStateFile::read(std::string(path));
  COUPLET_CHECK(file.participant == _name, path << " is the coupling state of participant '" << file.participant
                                                << "', not of '" << _name << "'");
  COUPLET_CHECK(std::abs(file.time - *_startTime) <= 1e-9 * std::max(1.0, std::abs(*_startTime)),
                path << " is the coupling state of t = " << file.time << ", but the run restarts at t = "
                     << *_startTime << "; restart from the restart files of that time, or delete " << path
                     << " to restart without the coupling history");
  _couplingState = std::move(file.state);
}

bool ParticipantImpl::requiresInitialData() {
  requireState(State::Constructed, "requiresInitialData()");
  for (const auto &e : _schemeConfig->exchanges)
    if (e.from == _name && initializes(e)) return true;
  return false;
}

bool ParticipantImpl::initializes(const config::ExchangeConfig &e) const {
  // A run that starts later (a restart) exchanges all its data at initialize(): the values
  // of the state it starts from, which the earlier run's last window ended with.
  return e.initialize || _startTime.has_value();
}

void ParticipantImpl::initialize() {
  requireState(State::Constructed, "initialize()");
  util::Stopwatch clock;
  for (const auto &m : _me->provideMeshes)
    COUPLET_CHECK(_meshes.at(m)->vertexCount() > 0,
                  "initialize(): provided mesh '" << m << "' has no vertices; call setMeshVertices(\"" << m
                                                  << "\", ...) before initialize()");
  connect();
  exchangeMeshes();
  createSlots();
  computeMappings();
  buildScheme();
  // Initial data the solver wrote before initialize() become the samples at t = 0 (at
  // the restart time of a restarted run).
  storeWrittenSamples(_startTime.value_or(0.0));
  if (!_couplingState.empty()) _scheme->restoreState(std::move(_couplingState));
  _scheme->initialize();
  setUpOutput();
  _state = State::Initialized;
  _output->writeInitial(_scheme->time());
  COUPLET_INFO(_log, "initialized in " << clock.seconds() << " s");
}

void ParticipantImpl::connect() {
  const std::string &peer = _schemeConfig->first == _name ? _schemeConfig->second : _schemeConfig->first;
  const config::M2NConfig *m2n = nullptr;
  for (const auto &c : _config.m2ns)
    if ((c.acceptor == _name && c.connector == peer) || (c.acceptor == peer && c.connector == _name)) m2n = &c;
  COUPLET_CHECK(m2n, _config.file << ": no <m2n:sockets acceptor=\"" << _name << "\" connector=\"" << peer
                                  << "\"/> connects participant '" << _name << "' with '" << peer << "'");
  com::ConnectionSettings s;
  s.localName = _name;
  s.peerName = peer;
  s.isAcceptor = m2n->acceptor == _name;
  s.acceptorName = m2n->acceptor;
  s.connectorName = m2n->connector;
  s.exchangeDirectory = m2n->exchangeDirectory;
  s.network = m2n->network;
  s.port = m2n->port;
  s.configHash = _config.hash;
  s.timeout = std::chrono::milliseconds(static_cast<long long>(m2n->timeout * 1000.0));
  _channel = com::establish(s);
}

void ParticipantImpl::exchangeMeshes() {
  // The first of the scheme sends its meshes before it receives: never both blocked.
  std::vector<const mesh::Mesh *> toSend;
  for (const auto &m : _me->provideMeshes) {
    const auto *peer = _config.findParticipant(_channel->peerName());
    for (const auto &r : peer->receiveMeshes)
      if (r.mesh == m && r.from == _name) toSend.push_back(_meshes.at(m).get());
  }
  auto sendAll = [&] {
    for (const auto *m : toSend) participant::MeshExchange::send(*_channel, *m);
  };
  auto receiveAll = [&] {
    for (const auto &r : _me->receiveMeshes) {
      participant::MeshExchange::receive(*_channel, *_meshes.at(r.mesh));
      COUPLET_INFO(_log, "received mesh '" << r.mesh << "' from '" << r.from << "' ("
                                            << _meshes.at(r.mesh)->vertexCount() << " vertices)");
    }
  };
  if (_schemeConfig->first == _name) {
    sendAll();
    receiveAll();
  } else {
    receiveAll();
    sendAll();
  }
}

void ParticipantImpl::createSlots() {
  for (const auto &w : _me->writeData) slot(w.data, w.mesh).isWrite = true;
  for (const auto &r : _me->readData) slot(r.data, r.mesh).isRead = true;
  for (const auto &e : _schemeConfig->exchanges)
    if (e.from == _name || e.to == _name) slot(e.data, e.mesh).isExchanged = true;
  for (auto &[key, d] : _slots) {
    const bool watched = std::any_of(_me->watchPoints.begin(), _me->watchPoints.end(),
                                     [&](const auto &w) { return w.mesh == d->mesh; });
    d->hasObservers = watched || !_me->exports.empty();
  }
}

void ParticipantImpl::computeMappings() {
  for (const auto &mc : _me->mappings) {
    const mesh::Mesh &input = *_meshes.at(mc.from);
    const mesh::Mesh &output = *_meshes.at(mc.to);
    std::string method;
    auto m = participant::createMapping(mc, input, output, method);
    util::Stopwatch clock;
    try {
      m->compute(input, output);
    } catch (const Error &e) {
      throw Error(mc.where.str() + ": " + e.what());
    }
    _mappingSeconds += clock.seconds();
    COUPLET_INFO(_log, "computed " << mapping::constraintName(m->constraint()) << " " << method << " mapping "
                                   << mc.from << " -> " << mc.to << " (" << input.vertexCount() << " -> "
                                   << output.vertexCount() << " vertices) in " << clock.seconds() << " s");
    if (const std::string report = m->report(); !report.empty()) COUPLET_INFO(_log, "  " << report);
    _mappings.push_back({&mc, std::move(m)});
  }
}

bool ParticipantImpl::requiresMeshConnectivityFor(std::string_view mesh) const {
  (void)meshDimensions(mesh); // checks the name
  return participant::needsConnectivity(_config, std::string(mesh));
}

void ParticipantImpl::buildScheme() {
  const auto &sc = *_schemeConfig;
  coupling::SchemeSettings s;
  s.serial = sc.isSerial();
  s.implicit = sc.isImplicit();
  s.isFirst = sc.first == _name;
  s.localName = _name;
  s.peerName = _channel->peerName();
  s.windowSize = sc.timeWindowSize.value_or(-1.0);
  s.firstParticipantSetsWindow = sc.timeWindowMethod == config::TimeWindowMethod::FirstParticipant;
  s.maxTime = sc.maxTime;
  s.maxWindows = sc.maxTimeWindows;
  s.minIterations = sc.minIterations;
  s.maxIterations = sc.maxIterations;
  s.extrapolationOrder = sc.extrapolationOrder;
  s.startTime = _startTime;
  _scheme = std::make_unique<coupling::CouplingScheme>(s, *_channel);
  auto findData = [&](const std::string &data, const std::string &mesh) -> coupling::CouplingData * {
    for (auto &cd : _couplingData)
      if (cd->data() == data && cd->mesh() == mesh) return cd.get();
    return nullptr;
  };
  for (const auto &e : sc.exchanges) {
    if (e.from != _name && e.to != _name) continue;
    DataSlot &d = slot(e.data, e.mesh);
    _couplingData.push_back(std::make_unique<coupling::CouplingData>(e.data, e.mesh, d.components, d.waveform,
                                                                     e.substeps, initializes(e)));
    if (e.from == _name) _scheme->addSendData(*_couplingData.back());
    else _scheme->addReceiveData(*_couplingData.back());
  }
  if (!s.isFirst) {
    for (const auto &m : sc.measures) {
      auto *cd = findData(m.data, m.mesh);
      COUPLET_CHECK(cd, m.where.str() << ": the convergence measure on data '" << m.data << "' of mesh '"
                                      << m.mesh << "' refers to data that is not exchanged in this scheme");
      _scheme->addMeasure(std::make_unique<coupling::ConvergenceMeasure>(
          static_cast<coupling::ConvergenceMeasure::Kind>(m.kind), *cd, m.limit, m.absLimit, m.relLimit, m.strict,
          m.suffices));
    }
    if (sc.acceleration) {
      std::vector<coupling::CouplingData *> accelerated;
      std::vector<acceleration::Block> blocks;
      Eigen::Index offset = 0;
      for (const auto &a : sc.acceleration->data) {
        auto *cd = findData(a.data, a.mesh);
        COUPLET_CHECK(cd, a.where.str() << ": acceleration data '" << a.data << "' on mesh '" << a.mesh
                                        << "' is not exchanged in this scheme");
        accelerated.push_back(cd);
        blocks.push_back({cd->label(), offset, cd->size(), a.scaling});
        offset += cd->size();
      }
      if (sc.acceleration->type == config::AccelerationType::Constant && accelerated.empty()) {
        // <acceleration:constant> has no <data>: it relaxes what the second sends and, in
        // a parallel scheme, also what it receives (both directions are iterated jointly).
        for (auto &cd : _couplingData)
          for (const auto &e : sc.exchanges) {
            const bool iterated = e.from == _name || !s.serial;
            if (iterated && e.data == cd->data() && e.mesh == cd->mesh()) {
              accelerated.push_back(cd.get());
              blocks.push_back({cd->label(), offset, cd->size(), 1.0});
              offset += cd->size();
            }
          }
      }
      _scheme->setAcceleration(acceleration::createAcceleration(participant::accelerationSettings(*sc.acceleration),
                                                                blocks),
                               accelerated);
    }
  }
  _scheme->setOnReceive([this](double since) { mapReadData(since); });
}

void ParticipantImpl::storeWrittenSamples(double time) {
  const util::Stopwatch clock;
  for (auto &[key, d] : _slots) {
    if (!d->isWrite) continue;
    for (const auto &m : _mappings) {
      if (m.config->direction != config::MappingDirection::Write || m.config->from != d->mesh) continue;
      DataSlot &target = slot(d->data, m.config->to);
      Eigen::VectorXd values = target.waveform.acquire();
      m.mapping->map(d->written.data(), values.data(), d->components);
      target.waveform.setSample(time, std::move(values));
    }
    if (d->isExchanged) {
      d->waveform.setSample(time, d->written);  // the scheme trims these samples per window
    } else if (d->hasObservers) {
      // Only exports and watch points look at this field: its latest values suffice.
      d->waveform.setSample(time, d->written);
      d->waveform.keepLastOnly();
    }
  }
  _mappingSeconds += clock.seconds();
}

void ParticipantImpl::mapReadData(double since) {
  const util::Stopwatch clock;
  for (const auto &m : _mappings) {
    if (m.config->direction != config::MappingDirection::Read) continue;
    for (const auto &r : _me->readData) {
      if (r.mesh != m.config->to) continue;
      const DataSlot *source = findSlot(r.data, m.config->from);
      if (!source) continue;
      DataSlot &targetSlot = slot(r.data, r.mesh);
      if (m.mapping->isIdentity() && source->components == targetSlot.components) {
        targetSlot.values = &source->waveform;  // matching meshes: read the source directly
        continue;
      }
      time::Waveform &target = targetSlot.waveform;
      const auto &sourceSamples = source->waveform.samples();
      auto inSource = [&](double t) {
        return std::any_of(sourceSamples.begin(), sourceSamples.end(),
                           [t](const time::Sample &s) { return time::Waveform::sameTime(s.time, t); });
      };
      // Samples up to `since` were mapped before and did not change; map only the rest.
      target.removeIf([&](const time::Sample &s) {
        return (s.time > since && !time::Waveform::sameTime(s.time, since)) || !inSource(s.time);
      });
      for (const auto &s : sourceSamples) {
        const bool mapped = std::any_of(target.samples().begin(), target.samples().end(),
                                        [&](const time::Sample &t) { return time::Waveform::sameTime(t.time, s.time); });
        if (mapped) continue;
        Eigen::VectorXd values = target.acquire();
        m.mapping->map(s.values.data(), values.data(), source->components);
        target.setSample(s.time, std::move(values));
      }
    }
  }
  _mappingSeconds += clock.seconds();
}

void ParticipantImpl::advance(double dt) {
  requireState(State::Initialized, "advance()");
  COUPLET_CHECK(std::isfinite(dt), "advance(" << dt << "): the time step size must be finite");
  storeWrittenSamples(_scheme->time() + dt);
  _scheme->advance(dt);
  _output->afterAdvance(*_scheme);
}

void ParticipantImpl::finalize() {
  requireState(State::Initialized, "finalize()");
  _scheme->finalize();
  _schemeTimes = timeBreakdown();
  COUPLET_INFO(_log, "time in the library: mapping " << _mappingSeconds << " s, communication (incl. waiting) "
                     << _schemeTimes.communication << " s, convergence and acceleration "
                     << _schemeTimes.acceleration << " s");
  _state = State::Finalized;
  _scheme.reset();
  _channel.reset();
  COUPLET_INFO(_log, "finalized");
}

TimeBreakdown ParticipantImpl::timeBreakdown() const {
  TimeBreakdown t = _schemeTimes;
  if (_scheme) {
    t.communication = _scheme->communicationSeconds();
    t.acceleration = _scheme->accelerationSeconds();
  }
  t.mapping = _mappingSeconds;
  return t;
}

bool ParticipantImpl::isCouplingOngoing() const {
  requireState(State::Initialized, "isCouplingOngoing()");
  return _scheme->isCouplingOngoing();
}

bool ParticipantImpl::isTimeWindowComplete() const {
  requireState(State::Initialized, "isTimeWindowComplete()");
  return _scheme->isTimeWindowComplete();
}

double ParticipantImpl::maxTimeStepSize() const {
  requireState(State::Initialized, "getMaxTimeStepSize()");
  return _scheme->maxTimeStepSize();
}

bool ParticipantImpl::requiresWritingCheckpoint() {
  requireState(State::Initialized, "requiresWritingCheckpoint()");
  return _scheme->requiresWritingCheckpoint();
}

bool ParticipantImpl::requiresReadingCheckpoint() {
  requireState(State::Initialized, "requiresReadingCheckpoint()");
  return _scheme->requiresReadingCheckpoint();
}

bool ParticipantImpl::checkVertexIds(const mesh::Mesh &m, span<const VertexID> ids, const char *call) const {
  if (ids.empty()) return false;
  // Most solvers pass the ids setMeshVertices() returned, in order: then the first and
  // last id bound the rest, and the values can be copied as one block.
  const bool contiguous = std::adjacent_find(ids.begin(), ids.end(), [](int a, int b) { return b != a + 1; }) == ids.end();
  if (contiguous && ids[0] >= 0 && static_cast<std::size_t>(ids[ids.size() - 1]) < m.vertexCount()) return true;
  const auto [low, high] = std::minmax_element(ids.begin(), ids.end());
  const VertexID bad = *low < 0 ? *low : *high;
  COUPLET_CHECK(*low >= 0 && static_cast<std::size_t>(*high) < m.vertexCount(),
                call << ": vertex id " << bad << " does not exist on mesh '" << m.name() << "' ("
                     << m.vertexCount() << " vertices); use the ids returned by setMeshVertices()");
  return false;
}

void ParticipantImpl::writeData(std::string_view meshName, std::string_view data, span<const VertexID> ids,
                                span<const double> values) {
  COUPLET_CHECK(_state == State::Constructed || _state == State::Initialized,
                "writeData() was called after finalize()");
  const mesh::Mesh &m = anyMesh(meshName, "writeData()");
  const bool declared = std::any_of(_me->writeData.begin(), _me->writeData.end(), [&](const auto &w) {
    return w.data == data && w.mesh == m.name();
  });
  COUPLET_CHECK(declared, "writeData(\"" << m.name() << "\", \"" << data << "\"): participant '" << _name
                          << "' does not write this data; add <write-data name=\"" << data << "\" mesh=\""
                          << m.name() << "\"/> to its configuration");
  if (_state == State::Constructed) {
    COUPLET_CHECK(requiresInitialData(), "writeData() before initialize() is only allowed for initial data; "
                                         "mark the exchange with initialize=\"true\"");
    COUPLET_CHECK(m.vertexCount() > 0, "writeData() on mesh '" << m.name() << "' before its vertices are set");
    // Slots are created at initialize(); remember the initial values until then.
  }
  const bool contiguous = checkVertexIds(m, ids, "writeData()");
  const int components = _config.findData(std::string(data))->isVector ? m.dimensions() : 1;
  COUPLET_CHECK(values.size() == ids.size() * components,
                "writeData(\"" << m.name() << "\", \"" << data << "\"): " << values.size() << " values for "
                               << ids.size() << " vertices; " << data << " has " << components
                               << " component(s) per vertex, so pass " << ids.size() * components << " values");
  const Eigen::Map<const Eigen::VectorXd> given(values.data(), static_cast<Eigen::Index>(values.size()));
  if (!given.allFinite()) {
    const auto bad = std::find_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); });
    COUPLET_THROW("writeData(\"" << m.name() << "\", \"" << data << "\"): value " << (bad - values.begin()) << " is "
                  << *bad << "; the solver produced a non-finite result");
  }
  DataSlot &d = slot(std::string(data), m.name());
  d.isWrite = true;
  if (d.written.size() != static_cast<Eigen::Index>(m.vertexCount()) * components)
    d.written = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.vertexCount()) * components);
  if (contiguous) {
    std::copy(values.begin(), values.end(), d.written.data() + static_cast<std::size_t>(ids[0]) * components);
    return;
  }
  for (std::size_t i = 0; i < ids.size(); ++i)
    for (int c = 0; c < components; ++c) d.written[ids[i] * components + c] = values[i * components + c];
}

void ParticipantImpl::readData(std::string_view meshName, std::string_view data, span<const VertexID> ids,
                               double relativeReadTime, span<double> values) const {
  requireState(State::Initialized, "readData()");
  const mesh::Mesh &m = anyMesh(meshName, "readData()");
  const bool declared = std::any_of(_me->readData.begin(), _me->readData.end(), [&](const auto &r) {
    return r.data == data && r.mesh == m.name();
  });
  COUPLET_CHECK(declared, "readData(\"" << m.name() << "\", \"" << data << "\"): participant '" << _name
                          << "' does not read this data; add <read-data name=\"" << data << "\" mesh=\""
                          << m.name() << "\"/> to its configuration");
  const double limit = _scheme->maxTimeStepSize();
  COUPLET_CHECK(relativeReadTime >= 0.0 && (relativeReadTime <= limit || time::Waveform::sameTime(relativeReadTime, limit)),
                "readData(..., relativeReadTime = " << relativeReadTime << "): the read time must lie in [0, "
                << limit << "], the rest of the time window; pass e.g. the time step size dt");
  checkVertexIds(m, ids, "readData()");
  const DataSlot *d = findSlot(data, m.name());
  COUPLET_ASSERT(d);
  COUPLET_CHECK(values.size() == ids.size() * d->components,
                "readData(\"" << m.name() << "\", \"" << data << "\"): room for " << values.size()
                              << " values, but " << ids.size() << " vertices x " << d->components
                              << " components = " << ids.size() * d->components << " are needed");
  d->current().sampleEntries(_scheme->time() + relativeReadTime, ids.data(), ids.size(), d->components, values.data());
}

void ParticipantImpl::setUpOutput() {
  std::vector<io::MeshFields> meshes;
  for (const auto &[name, m] : _meshes) {
    io::MeshFields fields{m.get(), {}};
    for (const auto &[key, d] : _slots)
      if (d->mesh == name) fields.fields.push_back({d->data, d->components, &d->current()});
    meshes.push_back(std::move(fields));
  }
  _output = std::make_unique<participant::ParticipantOutput>(*_me, std::move(meshes), _startTime);
}

} // namespace couplet

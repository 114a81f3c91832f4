// SPDX-License-Identifier: LGPL-3.0-or-later
#include "config/CouplingSchemeChecker.hpp"

#include "config/ConfigurationQueries.hpp"
#include "util/Suggest.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace couplet::config {

namespace {

std::string quoted(const std::string &s) { return "'" + s + "'"; }

std::string schemeTag(const CouplingSchemeConfig &scheme) {
  switch (scheme.type) {
  case CouplingSchemeType::SerialExplicit: return "<coupling-scheme:serial-explicit>";
  case CouplingSchemeType::ParallelExplicit: return "<coupling-scheme:parallel-explicit>";
  case CouplingSchemeType::SerialImplicit: return "<coupling-scheme:serial-implicit>";
  case CouplingSchemeType::ParallelImplicit: return "<coupling-scheme:parallel-implicit>";
  }
  return "<coupling-scheme>";
}

std::string exchangeTag(const ExchangeConfig &e) {
  return "<exchange data=\"" + e.data + "\" mesh=\"" + e.mesh + "\" from=\"" + e.from + "\" to=\"" + e.to + "\"/>";
}

bool isExchanged(const CouplingSchemeConfig &scheme, const std::string &data, const std::string &mesh) {
  return std::any_of(scheme.exchanges.begin(), scheme.exchanges.end(),
                     [&](const ExchangeConfig &e) { return e.data == data && e.mesh == mesh; });
}

} // namespace

CouplingSchemeChecker::CouplingSchemeChecker(const Configuration &config, Diagnostics &diagnostics)
    : _config(config), _diagnostics(diagnostics) {}

void CouplingSchemeChecker::check() {
  for (const auto &scheme : _config.couplingSchemes) checkScheme(scheme);
  checkSchemesPerParticipant();
  for (const auto &participant : _config.participants) {
    checkWrittenDataIsSent(participant);
    checkReadDataIsReceived(participant);
  }
}

bool CouplingSchemeChecker::checkDataOnMesh(int line, const std::string &what, const std::string &data,
                                            const std::string &mesh) {
  if (data.empty() || mesh.empty()) return false;
  bool ok = true;
  if (_config.findData(data) == nullptr) {
    _diagnostics.error(line, what + " refers to data " + quoted(data) + ", which is not declared" +
                                 util::didYouMean(data, _config.dataNames()),
                       "declare it: <data:vector name=\"" + data + "\"/> (or data:scalar)");
    ok = false;
  }
  if (_config.findMesh(mesh) == nullptr) {
    _diagnostics.error(line, what + " refers to mesh " + quoted(mesh) + ", which is not declared" +
                                 util::didYouMean(mesh, _config.meshNames()),
                       "declare it: <mesh name=\"" + mesh + "\" dimensions=\"3\">");
    ok = false;
  }
  if (ok && !meshUsesData(_config, mesh, data)) {
    _diagnostics.error(line, what + ": mesh " + quoted(mesh) + " does not use data " + quoted(data),
                       "add <use-data name=\"" + data + "\"/> to <mesh name=\"" + mesh + "\">");
    ok = false;
  }
  return ok;
}

void CouplingSchemeChecker::checkScheme(const CouplingSchemeConfig &scheme) {
  checkSchemeParticipants(scheme);
  checkTime(scheme);
  checkIterations(scheme);
  // With unknown participants every exchange would fail again; one error is enough.
  if (_config.findParticipant(scheme.first) == nullptr || _config.findParticipant(scheme.second) == nullptr ||
      scheme.first == scheme.second)
    return;
  std::map<std::string, int> seen;
  for (const auto &exchange : scheme.exchanges) {
    auto [it, inserted] = seen.emplace(exchangeTag(exchange), exchange.where.line);
    if (!inserted) {
      _diagnostics.error(exchange.where.line,
                         exchangeTag(exchange) + " appears twice (first at line " + std::to_string(it->second) + ")",
                         "remove one of them");
      continue;
    }
    checkExchange(scheme, exchange);
  }
  for (const auto &measure : scheme.measures) checkMeasure(scheme, measure);
  if (scheme.acceleration) checkAcceleration(scheme, *scheme.acceleration);
}

void CouplingSchemeChecker::checkSchemeParticipants(const CouplingSchemeConfig &scheme) {
  const int line = scheme.participantsWhere.line > 0 ? scheme.participantsWhere.line : scheme.where.line;
  bool known = true;
  for (const std::string *name : {&scheme.first, &scheme.second}) {
    if (name->empty()) {
      known = false;
    } else if (_config.findParticipant(*name) == nullptr) {
      known = false;
      _diagnostics.error(line,
                         schemeTag(scheme) + " <participants> refers to " + quoted(*name) + ", which is no participant" +
                             util::didYouMean(*name, _config.participantNames()),
                         "use one of " + util::joinChoices(_config.participantNames()));
    }
  }
  if (!known) return;
  if (scheme.first == scheme.second) {
    _diagnostics.error(line, schemeTag(scheme) + " couples participant " + quoted(scheme.first) + " with itself",
                       "write two different participants: <participants first=\"...\" second=\"...\"/>");
    return;
  }
  const bool connected = std::any_of(_config.m2ns.begin(), _config.m2ns.end(), [&](const M2NConfig &m) {
    return (m.acceptor == scheme.first && m.connector == scheme.second) ||
           (m.acceptor == scheme.second && m.connector == scheme.first);
  });
  if (!connected)
    _diagnostics.error(line,
                       schemeTag(scheme) + " couples " + quoted(scheme.first) + " and " + quoted(scheme.second) +
                           ", but no m2n connects them",
                       "add <m2n:sockets acceptor=\"" + scheme.first + "\" connector=\"" + scheme.second +
                           "\" exchange-directory=\"..\"/>");
}

void CouplingSchemeChecker::checkTime(const CouplingSchemeConfig &scheme) {
  const int line = scheme.where.line;
  if (!scheme.maxTime && !scheme.maxTimeWindows)
    _diagnostics.error(line, schemeTag(scheme) + " does not say when the run ends",
                       "add <max-time value=\"1.0\"/> or <max-time-windows value=\"100\"/>");
  const int windowLine = scheme.timeWindowSizeWhere.line > 0 ? scheme.timeWindowSizeWhere.line : line;
  if (scheme.timeWindowMethod == TimeWindowMethod::Fixed && !scheme.timeWindowSize)
    _diagnostics.error(windowLine, schemeTag(scheme) + ": <time-window-size> with method 'fixed' needs a value",
                       "write <time-window-size value=\"0.01\"/>");
  if (scheme.timeWindowMethod == TimeWindowMethod::FirstParticipant && !scheme.isSerial())
    _diagnostics.error(windowLine, schemeTag(scheme) + ": method 'first-participant' is only available in serial schemes",
                       "write <time-window-size value=\"0.01\"/>");
}

void CouplingSchemeChecker::checkIterations(const CouplingSchemeConfig &scheme) {
  if (!scheme.isImplicit()) return;
  const int line = scheme.where.line;
  if (scheme.measures.empty())
    _diagnostics.error(line, schemeTag(scheme) + " has no convergence measure",
                       "add e.g. <relative-convergence-measure data=\"...\" mesh=\"...\" limit=\"1e-4\"/>");
  if (scheme.minIterations > scheme.maxIterations && scheme.maxIterations > 0)
    _diagnostics.error(line,
                       schemeTag(scheme) + ": min-iterations (" + std::to_string(scheme.minIterations) +
                           ") is larger than max-iterations (" + std::to_string(scheme.maxIterations) + ")",
                       "write <max-iterations value=\"" + std::to_string(scheme.minIterations) + "\"/> or lower "
                       "min-iterations");
  if (scheme.extrapolationOrder > 0 && scheme.timeWindowMethod == TimeWindowMethod::FirstParticipant)
    _diagnostics.error(scheme.extrapolationWhere.line > 0 ? scheme.extrapolationWhere.line : line,
                       schemeTag(scheme) + ": <extrapolation-order> needs windows of a fixed size, but the first "
                       "participant sets them (method 'first-participant')",
                       "remove <extrapolation-order>, or write <time-window-size value=\"0.01\"/>");
}

void CouplingSchemeChecker::checkExchange(const CouplingSchemeConfig &scheme, const ExchangeConfig &exchange) {
  const int line = exchange.where.line;
  const std::string tag = exchangeTag(exchange);
  const bool dataOk = checkDataOnMesh(line, tag, exchange.data, exchange.mesh);
  bool participantsOk = !exchange.from.empty() && !exchange.to.empty();
  for (const std::string *name : {&exchange.from, &exchange.to}) {
    if (name->empty() || *name == scheme.first || *name == scheme.second) continue;
    participantsOk = false;
    _diagnostics.error(line,
                       tag + ": " + quoted(*name) + " is not a participant of this scheme" +
                           util::didYouMean(*name, {scheme.first, scheme.second}),
                       "use " + util::joinChoices({scheme.first, scheme.second}));
  }
  if (participantsOk && exchange.from == exchange.to) {
    _diagnostics.error(line, tag + " sends from a participant to itself",
                       "write from=\"" + scheme.first + "\" to=\"" + scheme.second + "\" or the reverse");
    participantsOk = false;
  }
  if (!dataOk || !participantsOk) return;
  const ParticipantConfig *from = _config.findParticipant(exchange.from);
  const ParticipantConfig *to = _config.findParticipant(exchange.to);
  if (from == nullptr || to == nullptr) return;  // unknown scheme participants are reported already
  checkExchangeMesh(exchange, *from, *to);
  checkExchangeServed(exchange, *from, *to);
  const DataConfig *data = _config.findData(exchange.data);
  if (data != nullptr && data->waveformDegree == 0 && exchange.substeps)
    _diagnostics.error(line, tag + " sends substeps of data " + quoted(data->name) + ", which has waveform-degree 0",
                       "add substeps=\"false\" to the exchange");
}

void CouplingSchemeChecker::checkExchangeMesh(const ExchangeConfig &exchange, const ParticipantConfig &from,
                                              const ParticipantConfig &to) {
  const std::string &mesh = exchange.mesh;
  if ((provides(from, mesh) && receives(to, mesh)) || (provides(to, mesh) && receives(from, mesh))) return;
  std::string fix;
  if (provides(from, mesh))
    fix = "add <receive-mesh name=\"" + mesh + "\" from=\"" + from.name + "\"/> to " + participantTag(to.name);
  else if (provides(to, mesh))
    fix = "add <receive-mesh name=\"" + mesh + "\" from=\"" + to.name + "\"/> to " + participantTag(from.name);
  else
    fix = "exchange on a mesh that " + quoted(from.name) + " or " + quoted(to.name) + " provides";
  _diagnostics.error(exchange.where.line,
                     exchangeTag(exchange) + ": mesh " + quoted(mesh) + " must be provided by one of " +
                         quoted(from.name) + " and " + quoted(to.name) + " and received by the other",
                     fix);
}

void CouplingSchemeChecker::checkExchangeServed(const ExchangeConfig &exchange, const ParticipantConfig &from,
                                                const ParticipantConfig &to) {
  const std::string &data = exchange.data;
  const std::string &mesh = exchange.mesh;
  const int line = exchange.where.line;
  // Sender: writes the data on the exchange mesh, or on a provided mesh mapped onto it.
  bool written = writesData(from, data, mesh);
  for (const auto &w : from.writeData)
    written = written || (w.data == data && hasMapping(from, MappingDirection::Write, w.mesh, mesh));
  if (!written) {
    const std::string own = from.provideMeshes.empty() ? "..." : from.provideMeshes.front();
    _diagnostics.error(line,
                       exchangeTag(exchange) + ": participant " + quoted(from.name) + " never writes " + quoted(data) +
                           " on mesh " + quoted(mesh) + " (neither directly nor through a write mapping)",
                       provides(from, mesh)
                           ? "add <write-data name=\"" + data + "\" mesh=\"" + mesh + "\"/> to " + participantTag(from.name)
                           : "add <write-data name=\"" + data + "\" mesh=\"" + own +
                                 "\"/> and <mapping:nearest-neighbor direction=\"write\" from=\"" + own + "\" to=\"" +
                                 mesh + "\" constraint=\"conservative\"/> to " + participantTag(from.name));
  }
  // Receiver: reads the data on the exchange mesh, or maps it onto a mesh it reads on.
  bool read = readsData(to, data, mesh);
  for (const auto &r : to.readData)
    read = read || (r.data == data && hasMapping(to, MappingDirection::Read, mesh, r.mesh));
  if (!read) {
    const std::string own = to.provideMeshes.empty() ? "..." : to.provideMeshes.front();
    _diagnostics.error(line,
                       exchangeTag(exchange) + ": participant " + quoted(to.name) + " never reads " + quoted(data) +
                           " from mesh " + quoted(mesh) + " (neither directly nor through a read mapping)",
                       provides(to, mesh)
                           ? "add <read-data name=\"" + data + "\" mesh=\"" + mesh + "\"/> to " + participantTag(to.name)
                           : "add <read-data name=\"" + data + "\" mesh=\"" + own +
                                 "\"/> and <mapping:nearest-neighbor direction=\"read\" from=\"" + mesh + "\" to=\"" +
                                 own + "\" constraint=\"consistent\"/> to " + participantTag(to.name));
  }
}

void CouplingSchemeChecker::checkMeasure(const CouplingSchemeConfig &scheme, const ConvergenceMeasureConfig &measure) {
  const std::string what = "convergence measure of data " + quoted(measure.data) + " on mesh " + quoted(measure.mesh);
  if (!checkDataOnMesh(measure.where.line, what, measure.data, measure.mesh)) return;
  if (!isExchanged(scheme, measure.data, measure.mesh))
    _diagnostics.error(measure.where.line, what + ": the data is not exchanged on that mesh in this scheme",
                       "measure data that an <exchange data=\"" + measure.data + "\" mesh=\"" + measure.mesh +
                           "\" .../> of this scheme sends");
}

void CouplingSchemeChecker::checkAcceleration(const CouplingSchemeConfig &scheme,
                                              const AccelerationConfig &acceleration) {
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto &d : acceleration.data) {
    const int line = d.where.line;
    const std::string what = "acceleration <data name=\"" + d.data + "\" mesh=\"" + d.mesh + "\"/>";
    if (!checkDataOnMesh(line, what, d.data, d.mesh)) continue;
    if (!seen.insert({d.data, d.mesh}).second) {
      _diagnostics.error(line, what + " appears twice", "remove one of them");
      continue;
    }
    if (scheme.isSerial()) {
      const bool fromSecond = std::any_of(scheme.exchanges.begin(), scheme.exchanges.end(), [&](const ExchangeConfig &e) {
        return e.data == d.data && e.mesh == d.mesh && e.from == scheme.second && e.to == scheme.first;
      });
      if (!fromSecond)
        _diagnostics.error(line,
                           what + ": in a serial-implicit scheme only data sent from the second participant (" +
                               quoted(scheme.second) + ") to the first (" + quoted(scheme.first) + ") is accelerated",
                           "accelerate data of an <exchange ... from=\"" + scheme.second + "\" to=\"" + scheme.first +
                               "\"/>, or swap first and second in <participants>");
    } else if (!isExchanged(scheme, d.data, d.mesh)) {
      _diagnostics.error(line, what + ": the data is not exchanged on that mesh in this scheme",
                         "accelerate data that an <exchange .../> of this scheme sends");
    }
  }
  if (acceleration.type == AccelerationType::IQNIMVJ && acceleration.alwaysBuildJacobian &&
      acceleration.restartType != IMVJRestartType::NoRestart)
    _diagnostics.error(acceleration.where.line,
                       "<acceleration:IQN-IMVJ always-build-jacobian=\"true\"> cannot be combined with a restart mode",
                       "write <imvj-restart-mode type=\"no-restart\"/> or remove always-build-jacobian");
}

void CouplingSchemeChecker::checkSchemesPerParticipant() {
  std::map<std::set<std::string>, int> pairs;
  std::map<std::string, int> implicitSchemes;
  for (const auto &scheme : _config.couplingSchemes) {
    if (scheme.first.empty() || scheme.second.empty() || scheme.first == scheme.second) continue;
    const int line = scheme.where.line;
    auto [it, inserted] = pairs.emplace(std::set<std::string>{scheme.first, scheme.second}, line);
    if (!inserted)
      _diagnostics.error(line,
                         "a second coupling scheme couples " + quoted(scheme.first) + " and " + quoted(scheme.second) +
                             " (first at line " + std::to_string(it->second) + ")",
                         "put all exchanges of the two into one scheme");
    if (!scheme.isImplicit()) continue;
    for (const std::string *p : {&scheme.first, &scheme.second}) {
      auto [previous, first] = implicitSchemes.emplace(*p, line);
      if (!first && inserted)
        _diagnostics.error(line,
                           "participant " + quoted(*p) + " is in a second implicit coupling scheme (first at line " +
                               std::to_string(previous->second) + ")",
                           "make one of the schemes explicit");
    }
  }
}

void CouplingSchemeChecker::checkWrittenDataIsSent(const ParticipantConfig &participant) {
  for (const auto &w : participant.writeData) {
    if (w.data.empty() || w.mesh.empty() || !meshUsesData(_config, w.mesh, w.data)) continue;
    bool sent = false;
    for (const auto &scheme : _config.couplingSchemes)
      for (const auto &e : scheme.exchanges)
        sent = sent || (e.from == participant.name && e.data == w.data &&
                        (e.mesh == w.mesh || hasMapping(participant, MappingDirection::Write, w.mesh, e.mesh)));
    if (!sent)
      _diagnostics.error(w.where.line,
                         "participant " + quoted(participant.name) + " writes data " + quoted(w.data) + " on mesh " +
                             quoted(w.mesh) + ", but no coupling scheme sends it",
                         "add <exchange data=\"" + w.data + "\" mesh=\"" + w.mesh + "\" from=\"" + participant.name +
                             "\" to=\"...\"/> to a coupling scheme, or remove the <write-data>");
  }
}

void CouplingSchemeChecker::checkReadDataIsReceived(const ParticipantConfig &participant) {
  for (const auto &r : participant.readData) {
    if (r.data.empty() || r.mesh.empty() || !meshUsesData(_config, r.mesh, r.data)) continue;
    bool received = false;
    for (const auto &scheme : _config.couplingSchemes)
      for (const auto &e : scheme.exchanges)
        received = received || (e.to == participant.name && e.data == r.data &&
                                (e.mesh == r.mesh || hasMapping(participant, MappingDirection::Read, e.mesh, r.mesh)));
    if (!received)
      _diagnostics.error(r.where.line,
                         "participant " + quoted(participant.name) + " reads data " + quoted(r.data) + " on mesh " +
                             quoted(r.mesh) + ", but no coupling scheme sends it there",
                         "add <exchange data=\"" + r.data + "\" mesh=\"...\" from=\"...\" to=\"" + participant.name +
                             "\"/> (on this mesh or on a mesh mapped onto it), or remove the <read-data>");
  }
}

} // namespace couplet::config

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "coupling/CouplingScheme.hpp"

#include "com/ByteReader.hpp"
#include "com/ByteWriter.hpp"
#include "util/Check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace couplet::coupling {
namespace {

enum MessageKind : std::uint32_t { InitialData = 0, WindowData = 1, StartTime = 2 };
enum Verdict : std::uint32_t { MoveOn = 1, Converged = 2 };

bool reached(double time, double end) { return time > end || time::Waveform::sameTime(time, end); }

} // namespace

CouplingScheme::CouplingScheme(SchemeSettings settings, com::Channel &channel)
    : _settings(std::move(settings)), _channel(channel) {
  _windowSize = _settings.firstParticipantSetsWindow ? 0.0 : _settings.windowSize;
  if (_settings.startTime) startAt(*_settings.startTime);
}

void CouplingScheme::startAt(double t) {
  COUPLET_CHECK(std::isfinite(t) && t >= 0.0, "restart time " << t << " of participant '" << _settings.localName
                << "' is not a time >= 0; restart from a restart file the run wrote");
  COUPLET_CHECK(!_settings.firstParticipantSetsWindow && _windowSize > 0.0,
                "participant '" << _settings.localName << "' restarts at t = " << t << ", but the time windows "
                "are set by the first participant; a restart needs a fixed <time-window-size value=\"...\"/>");
  const double windows = t / _windowSize;
  const double done = std::round(windows);
  COUPLET_CHECK(std::abs(windows - done) <= 1e-6 * std::max(1.0, done),
                "participant '" << _settings.localName << "' restarts at t = " << t << ", which is not the end of "
                "a time window of " << _windowSize << " s; restart from a state written at the end of a window");
  COUPLET_CHECK(!_settings.maxTime || !reached(t, *_settings.maxTime),
                "participant '" << _settings.localName << "' restarts at t = " << t << ", at or after <max-time value=\""
                << *_settings.maxTime << "\"/>; raise max-time to go on");
  COUPLET_CHECK(!_settings.maxWindows || done < *_settings.maxWindows,
                "participant '" << _settings.localName << "' restarts after window " << done << ", at or after <max-time-windows value=\""
                << *_settings.maxWindows << "\"/>; raise max-time-windows to go on");
  _time = _windowStart = t;
  _window = _firstWindow = static_cast<int>(done) + 1;
}

void CouplingScheme::agreeOnStartTime() {
  // Both participants must start at the same time: a restart of one and not the other,
  // or from restart files of different times, would couple different instants.
  auto send = [&] {
    com::ByteWriter message;
    message.writeU32(StartTime).writeDouble(_time);
    _channel.send(message.bytes());
  };
  double peer = 0.0;
  auto receive = [&] {
    _channel.receiveWith([&](com::ByteReader &in) {
      COUPLET_CHECK(in.readU32() == StartTime, "participant '" << _settings.peerName << "' sent data where its "
                    "start time was expected; both participants must use the same Couplet version");
      peer = in.readDouble();
      in.expectEnd();
    });
  };
  if (_settings.isFirst) {
    send();
    receive();
  } else {
    receive();
    send();
  }
  auto describe = [](double t) {
    std::ostringstream s;
    s << "t = " << t << (t > 0.0 ? " (a restart)" : " (from the beginning)");
    return s.str();
  };
  COUPLET_CHECK(time::Waveform::sameTime(peer, _time),
                "participant '" << _settings.localName << "' starts at " << describe(_time) << " but '"
                << _settings.peerName << "' at " << describe(peer) << "; restart both participants from restart "
                "files of the same time (or start both from the beginning)");
}

void CouplingScheme::setAcceleration(std::unique_ptr<acceleration::Acceleration> acceleration,
                                     std::vector<CouplingData *> accelerated) {
  _acceleration = std::move(acceleration);
  _accelerated = std::move(accelerated);
}

bool CouplingScheme::sendsInitialData() const {
  return std::any_of(_send.begin(), _send.end(), [](const CouplingData *d) { return d->initialize(); });
}

void CouplingScheme::initialize() {
  COUPLET_ASSERT(!_initialized);
  _initialized = true;
  agreeOnStartTime();
  if (_settings.implicit) {
    std::vector<const ConvergenceMeasure *> measures;
    if (!_settings.isFirst)
      for (const auto &m : _measures) measures.push_back(m.get());
    _logs = std::make_unique<IterationLogs>(_settings.logDirectory, _settings.localName, measures,
                                            _acceleration != nullptr, _firstWindow);
    if (_firstWindow > 1) _totalIterations = _logs->totalIterationsBefore() + 1;
  }
  exchangeInitialData();
  setUpExtrapolation();
  if (!_settings.isFirst) storeIterations();
  if (!_pendingState.empty()) takeOverState();
  // The serial second receives the first's data of window 1 now; its measures compare
  // them with the initial values stored above.
  if (!_settings.isFirst && _settings.serial) receiveData(_receive);
  for (auto &m : _measures) m->newWindow();
  _writeCheckpoint = _settings.implicit;
  _windowClock.restart();
  _runClock.restart();
  if (_onReceive) _onReceive(-std::numeric_limits<double>::infinity());
}

void CouplingScheme::exchangeInitialData() {
  std::vector<CouplingData *> sendInit, receiveInit;
  for (auto *d : _send)
    if (d->initialize()) sendInit.push_back(d);
  for (auto *d : _receive)
    if (d->initialize()) receiveInit.push_back(d);
  auto sendInitial = [&] {
    if (sendInit.empty()) return;
    com::ByteWriter header;
    header.writeU32(InitialData).writeI32(0).writeI32(0).writeDouble(_windowSize).writeU32(0);
    sendMessage(std::move(header), sendInit);
  };
  auto receiveInitial = [&] {
    if (receiveInit.empty()) return;
    const util::Stopwatch clock;
    _channel.receiveWith([&](com::ByteReader &in) {
      COUPLET_CHECK(in.readU32() == InitialData && in.readI32() == 0 && in.readI32() == 0,
                    "participant '" << _settings.peerName << "' sent window data where initial data were "
                    "expected; both participants must use the same configuration");
      in.readDouble();
      in.readU32();
      for (auto *d : receiveInit) readSamples(in, *d);
      in.expectEnd();
    });
    _communicationSeconds += clock.seconds();
  };
  // The first sends before it receives, the second the other way round: never both
  // blocked in a large send.
  if (_settings.isFirst) {
    sendInitial();
    receiveInitial();
  } else {
    receiveInitial();
    sendInitial();
  }
}

std::vector<const time::Sample *> CouplingScheme::samplesToSend(const CouplingData &data) const {
  const auto &samples = data.waveform().samples();
  std::vector<const time::Sample *> chosen;
  for (const auto &s : samples)
    if (s.time > _windowStart && !time::Waveform::sameTime(s.time, _windowStart)) chosen.push_back(&s);
  if (chosen.empty()) chosen.push_back(&samples.back());  // initial data: the sample at t = 0
  if (!data.substeps()) chosen.erase(chosen.begin(), chosen.end() - 1);
  return chosen;
}

void CouplingScheme::sendMessage(com::ByteWriter header, const std::vector<CouplingData *> &list) {
  // Layout per data: u32 sample count, then per sample: f64 time, u64 value count, the
  // values. The values go from the waveform to the socket without an extra copy, so they
  // travel in host byte order; the wire format is little-endian.
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
                "sendMessage() sends doubles in host order; a big-endian host needs a byte-swapping copy here");
  std::vector<std::vector<const time::Sample *>> chosen;
  for (const auto *d : list) chosen.push_back(samplesToSend(*d));
  std::vector<com::ByteWriter> heads;  // the parts' pointers are taken only once all exist
  heads.push_back(std::move(header));
  std::vector<const time::Sample *> order;  // each sample's values follow heads[i] and precede heads[i + 1]
  for (std::size_t k = 0; k < list.size(); ++k) {
    heads.back().writeU32(static_cast<std::uint32_t>(chosen[k].size()));
    for (const auto *s : chosen[k]) {
      heads.back().writeDouble(s->time).writeU64(static_cast<std::uint64_t>(s->values.size()));
      order.push_back(s);
      heads.emplace_back();
    }
  }
  std::vector<com::ConstPart> parts;
  parts.push_back({heads[0].bytes().data(), heads[0].bytes().size()});
  for (std::size_t i = 0; i < order.size(); ++i) {
    parts.push_back({order[i]->values.data(), static_cast<std::size_t>(order[i]->values.size()) * sizeof(double)});
    parts.push_back({heads[i + 1].bytes().data(), heads[i + 1].bytes().size()});
  }
  const util::Stopwatch clock;
  _channel.sendParts(parts);
  _communicationSeconds += clock.seconds();
}

void CouplingScheme::readSamples(com::ByteReader &in, CouplingData &data) const {
  const std::uint32_t count = in.readU32();
  COUPLET_CHECK(count >= 1 && count <= 1000000, "malformed message from participant '"
                << _settings.peerName << "': " << count << " time samples for '" << data.label() << "'");
  auto &waveform = data.waveform();
  for (std::uint32_t i = 0; i < count; ++i) {
    const double t = in.readDouble();
    if (i == 0) waveform.trimAfter(std::min(t, _windowStart));
    Eigen::VectorXd values = waveform.acquire();
    in.readDoublesInto(values.data(), static_cast<std::size_t>(values.size()));
    waveform.setSample(t, std::move(values));
  }
}

void CouplingScheme::sendData(const std::vector<CouplingData *> &list, bool withVerdict, bool moveOn) {
  std::uint32_t verdict = 0;
  if (withVerdict) verdict = (moveOn ? MoveOn : 0u) | (_converged ? Converged : 0u);
  com::ByteWriter header;
  header.writeU32(WindowData).writeI32(_window).writeI32(_iteration).writeDouble(_windowSize).writeU32(verdict);
  sendMessage(std::move(header), list);
}

std::uint32_t CouplingScheme::receiveData(const std::vector<CouplingData *> &list) {
  std::uint32_t verdict = 0;
  const util::Stopwatch clock;
  _channel.receiveWith([&](com::ByteReader &in) {
    const std::uint32_t kind = in.readU32();
    const int window = in.readI32();
    const int iteration = in.readI32();
    COUPLET_CHECK(kind == WindowData && window == _window && iteration == _iteration,
                  "participant '" << _settings.peerName << "' is out of step: it sent data of time window "
                  << window << ", iteration " << iteration << " while '" << _settings.localName
                  << "' is in time window " << _window << ", iteration " << _iteration
                  << "; both participants must read the same configuration file");
    const double windowSize = in.readDouble();
    verdict = in.readU32();
    if (_settings.firstParticipantSetsWindow && !_settings.isFirst) {
      COUPLET_CHECK(windowSize > 0.0, "participant '" << _settings.peerName
                    << "' sent a non-positive time window size " << windowSize);
      _windowSize = windowSize;
    }
    for (auto *d : list) readSamples(in, *d);
    in.expectEnd();
  });
  _communicationSeconds += clock.seconds();
  return verdict;
}

double CouplingScheme::maxTimeStepSize() const {
  if (!_ongoing) return 0.0;
  double remaining = std::numeric_limits<double>::max();
  const bool windowOpen = _settings.firstParticipantSetsWindow && _settings.isFirst && _iteration == 1;
  if (!windowOpen) remaining = windowEnd() - _time;
  if (_settings.maxTime) remaining = std::min(remaining, *_settings.maxTime - _time);
  return remaining;
}

void CouplingScheme::advance(double dt) {
  COUPLET_ASSERT(_initialized);
  COUPLET_CHECK(_ongoing, "advance() was called after the coupling ended; check isCouplingOngoing() "
                          "before every time step");
  const double limit = maxTimeStepSize();
  COUPLET_CHECK(dt > 0.0, "advance(" << dt << "): the time step size must be positive");
  COUPLET_CHECK(dt <= limit || time::Waveform::sameTime(dt, limit),
                "advance(" << dt << ") goes past the end of time window " << _window << " (at most " << limit
                << " is left); use dt = min(solver dt, getMaxTimeStepSize())");
  _writeCheckpoint = _readCheckpoint = _windowComplete = false;
  _time += dt;
  if (_settings.firstParticipantSetsWindow && _settings.isFirst && _iteration == 1)
    _windowSize = _time - _windowStart;
  const bool atMaxTime = _settings.maxTime && reached(_time, *_settings.maxTime);
  if (!reached(_time, windowEnd()) && !atMaxTime) return;  // sub-cycling inside the window
  _time = atMaxTime ? std::min(*_settings.maxTime, windowEnd()) : windowEnd();
  completeWindow();
}

void CouplingScheme::completeWindow() {
  const double since = _windowStart;  // received data change only after this time
  bool moveOn = true;
  if (_settings.isFirst) {
    sendData(_send, false, false);
    const std::uint32_t verdict = receiveData(_receive);
    if (_settings.implicit) {
      moveOn = (verdict & MoveOn) != 0;
      _converged = (verdict & Converged) != 0;
    }
  } else {
    if (!_settings.serial) receiveData(_receive);
    if (_settings.implicit) moveOn = measureAndAccelerate();
    sendData(_send, _settings.implicit, moveOn);
  }
  if (moveOn) {
    moveToNextWindow();
    if (!_settings.isFirst && _settings.serial && _ongoing) receiveData(_receive);
  } else {
    repeatWindow();
    if (!_settings.isFirst && _settings.serial) receiveData(_receive);
  }
  if (_onReceive) _onReceive(since);
}

bool CouplingScheme::measureAndAccelerate() {
  const util::Stopwatch clock;
  struct AddOnExit {  // every return path, also the strict-measure error
    double &total;
    const util::Stopwatch &clock;
    ~AddOnExit() { total += clock.seconds(); }
  } add{_accelerationSeconds, clock};
  bool all = true, oneSuffices = false;
  for (auto &m : _measures) {
    m->measure(m->data().previousIteration(), m->data().waveform().last());
    all = all && m->converged();
    oneSuffices = oneSuffices || (m->converged() && m->suffices());
  }
  _logs->writeIteration(_window, _iteration);
  _converged = (all || oneSuffices) && _iteration >= _settings.minIterations;
  bool moveOn = _converged;
  if (!_converged && _iteration >= _settings.maxIterations) {
    std::ostringstream state;
    for (const auto &m : _measures) state << "\n  " << m->describe();
    for (const auto &m : _measures)
      COUPLET_CHECK(!m->strict() || m->converged(),
                    "time window " << _window << " did not converge in " << _settings.maxIterations
                    << " iterations and the measure on '" << m->data().label()
                    << "' is strict:" << state.str()
                    << "\nraise <max-iterations value=\"...\"/>, use an acceleration, or drop strict=\"true\"");
    COUPLET_WARN(_log, "time window " << _window << " did not converge in " << _settings.maxIterations
                       << " iterations; moving on:" << state.str());
    ++_nonConvergedWindows;
    moveOn = true;
  }
  if (_acceleration) {
    if (moveOn) _acceleration->windowConverged();
    else accelerate();
  }
  storeIterations();
  return moveOn;
}

void CouplingScheme::accelerate() {
  Eigen::Index n = 0;
  for (const auto *d : _accelerated) n += d->size();
  // Work vectors are members: no allocation of the (large) iteration vectors per call.
  _accX.resize(n);
  _accValues.resize(n);
  Eigen::Index offset = 0;
  for (const auto *d : _accelerated) {
    _accX.segment(offset, d->size()) = d->previousIteration();
    _accValues.segment(offset, d->size()) = d->waveform().last();
    offset += d->size();
  }
  _acceleration->accelerateInPlace(_accX, _accValues);
  offset = 0;
  for (auto *d : _accelerated) {
    // The window-end values take the accelerated values; substeps inside the window are
    // shifted by the same correction, scaled linearly from 0 at the window start.
    const auto next = _accValues.segment(offset, d->size());
    offset += d->size();
    auto &samples = d->waveform().samples();
    const Eigen::VectorXd &end = samples.back().values;
    for (auto &s : samples) {
      if (&s == &samples.back() || s.time <= _windowStart || time::Waveform::sameTime(s.time, _windowStart)) continue;
      const double w = _windowSize > 0.0 ? std::min(1.0, (s.time - _windowStart) / _windowSize) : 1.0;
      s.values += w * (next - end);
    }
    samples.back().values = next;
  }
}

void CouplingScheme::moveToNextWindow() {
  _windowComplete = true;
  if (_settings.implicit) {
    const acceleration::Statistics stats = _acceleration ? _acceleration->statistics() : acceleration::Statistics{};
    _logs->writeWindow(_window, _totalIterations, _iteration, _converged, stats);
  }
  const double seconds = _windowClock.seconds();
  std::ostringstream line;
  line << "time window " << _window;
  if (_settings.maxWindows) line << " of " << *_settings.maxWindows;
  line << " done, t = " << _time;
  if (_settings.implicit) {
    line << ", " << _iteration << (_iteration == 1 ? " iteration" : " iterations");
    if (!_settings.isFirst) {
      for (const auto &m : _measures) line << "; " << m->describe();
    }
  }
  line.precision(3);
  line << ", " << seconds << " s";
  double fraction = -1.0;
  // The share of this run's part done: a restarted run counts from its start.
  const double start = _settings.startTime.value_or(0.0);
  if (_settings.maxTime && *_settings.maxTime > start) fraction = (_time - start) / (*_settings.maxTime - start);
  if (_settings.maxWindows)
    fraction = std::max(fraction, double(_window - _firstWindow + 1) / (*_settings.maxWindows - _firstWindow + 1));
  if (fraction > 0.0 && fraction < 1.0 - 1e-9) line << ", about " << _runClock.seconds() * (1.0 - fraction) / fraction << " s left";
  COUPLET_INFO(_log, line.str());
  _windowClock.restart();

  // The previous-iteration values stored by the last measureAndAccelerate() are the
  // window-end values, i.e. the reference of the next window's first iteration.
  for (auto *d : _send) d->waveform().keepLastOnly();
  for (auto *d : _receive) d->waveform().keepLastOnly();
  for (auto &m : _measures) m->newWindow();
  _windowStart = _time;
  ++_window;
  _iteration = 1;
  ++_totalIterations;
  checkEnd();
  if (_ongoing) {
    extrapolateNextWindow();
  } else {  // the last window's values, for the coupling state a restart continues from
    for (auto &[data, extrapolation] : _extrapolated) extrapolation.record(data->waveform().last());
  }
  _writeCheckpoint = _settings.implicit && _ongoing;
}

void CouplingScheme::setUpExtrapolation() {
  if (!_settings.implicit || _settings.extrapolationOrder == 0) return;
  // The first participant starts a window on the data it received at the end of the last;
  // so does the parallel second, which also knows what the first starts on (its own sent
  // data) and needs that as the previous iteration of its measures and acceleration.
  std::vector<CouplingData *> inputs = _settings.isFirst ? _receive : _send;
  if (!_settings.isFirst && !_settings.serial) inputs.insert(inputs.end(), _receive.begin(), _receive.end());
  for (auto *d : inputs) _extrapolated.emplace_back(d, WindowExtrapolation(_settings.extrapolationOrder));
}

void CouplingScheme::extrapolateNextWindow() {
  // Called once the window has moved on: the waveforms hold the converged window-end
  // values only. Values at the start of the run (or of a restart) are not recorded: they
  // may be zeros that no participant wrote.
  for (auto &[data, extrapolation] : _extrapolated) {
    extrapolation.record(data->waveform().last());
    applyGuess(*data, extrapolation);
  }
}

void CouplingScheme::applyGuess(CouplingData &data, const WindowExtrapolation &extrapolation) {
  if (extrapolation.usableOrder() < 1) return;
  Eigen::VectorXd guess = extrapolation.predict();
  if (!_settings.isFirst) data.setPreviousIteration(guess);
  if (std::find(_receive.begin(), _receive.end(), &data) != _receive.end())
    data.waveform().setSample(windowEnd(), std::move(guess));
}

void CouplingScheme::storeIterations() {
  // Only the data that a measure or the acceleration compares need their previous values.
  for (auto *list : {&_send, &_receive})
    for (auto *d : *list) {
      const bool measured = std::any_of(_measures.begin(), _measures.end(),
                                        [d](const auto &m) { return &m->data() == d; });
      const bool accelerated = std::find(_accelerated.begin(), _accelerated.end(), d) != _accelerated.end();
      if (measured || accelerated) d->storeIteration();
    }
}

void CouplingScheme::checkEnd() {
  if (_settings.maxWindows && _window > *_settings.maxWindows) _ongoing = false;
  if (_settings.maxTime && reached(_time, *_settings.maxTime)) _ongoing = false;
}

void CouplingScheme::repeatWindow() {
  _time = _windowStart;
  ++_iteration;
  ++_totalIterations;
  _readCheckpoint = true;
  for (auto *d : _send) d->waveform().trimAfter(_windowStart);
}

void CouplingScheme::finalize() {
  if (_nonConvergedWindows > 0)
    COUPLET_WARN(_log, _nonConvergedWindows << " time window(s) reached max-iterations without converging");
  _channel.close();
}

} // namespace couplet::coupling

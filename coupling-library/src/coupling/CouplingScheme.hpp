// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// A two-participant coupling scheme: serial or parallel, explicit or implicit.
///
/// Protocol per time window (first = F, second = S):
///   F: send own data; receive S's data (+ convergence verdict if implicit)
///   S serial:   [implicit: measure + accelerate] send own data (+ verdict); receive F's next data
///   S parallel: receive F's data; [implicit: measure + accelerate both] send own data (+ verdict)
/// The serial second receives F's first data in initialize(). Convergence measures and
/// acceleration run on S only. F always sends before it receives, S receives before it
/// sends in parallel schemes, so large messages never block each other.
#include "acceleration/Acceleration.hpp"
#include "com/Channel.hpp"
#include "coupling/ConvergenceMeasure.hpp"
#include "coupling/CouplingData.hpp"
#include "coupling/IterationLogs.hpp"
#include "coupling/SchemeSettings.hpp"
#include "coupling/WindowExtrapolation.hpp"
#include "util/Logger.hpp"
#include "util/Stopwatch.hpp"

#include <functional>
#include <utility>
#include <memory>
#include <vector>

namespace couplet::com {
class ByteReader;
class ByteWriter;
} // namespace couplet::com

namespace couplet::coupling {

class CouplingScheme {
public:
  /// @param channel  connected to the peer; must outlive the scheme
  CouplingScheme(SchemeSettings settings, com::Channel &channel);

  void addSendData(CouplingData &data) { _send.push_back(&data); }
  void addReceiveData(CouplingData &data) { _receive.push_back(&data); }
  void addMeasure(std::unique_ptr<ConvergenceMeasure> measure) { _measures.push_back(std::move(measure)); }
  /// @param accelerated the data whose window-end values are accelerated, in block order
  void setAcceleration(std::unique_ptr<acceleration::Acceleration> acceleration,
                       std::vector<CouplingData *> accelerated);

  /// True if this participant sends data marked initialize="true".
  bool sendsInitialData() const;

  /// Exchanges initial data; the serial second also receives the first's first window.
  /// @pre send data with initialize="true" hold their sample at t = 0
  void initialize();

  /// Ends a time step of size dt. The participant has stored the write samples at
  /// time() + dt. If this completes the time window, data are exchanged.
  void advance(double dt);

  void finalize();

  /// Couplet extension, for restarts: appends what the next windows build on (the
  /// extrapolation's window-end values, the acceleration's history) to @p out.
  /// @pre initialized, at the start of a time window
  void writeState(com::ByteWriter &out) const;
  /// Before initialize() of a restarted run: the bytes of writeState() at the start time,
  /// taken over by initialize(), which throws couplet::Error if they do not fit this scheme.
  void restoreState(std::vector<std::uint8_t> state) { _pendingState = std::move(state); }

  /// Called whenever received data changed (received, accelerated or moved to the next
  /// window), so the participant can map them to the meshes it reads from. Samples at
  /// times up to the argument are unchanged since the previous call.
  void setOnReceive(std::function<void(double)> callback) { _onReceive = std::move(callback); }

  bool isCouplingOngoing() const { return _ongoing; }
  bool isTimeWindowComplete() const { return _windowComplete; }
  bool requiresWritingCheckpoint() const { return _writeCheckpoint; }
  bool requiresReadingCheckpoint() const { return _readCheckpoint; }
  double maxTimeStepSize() const;
  double time() const { return _time; }
  double windowStart() const { return _windowStart; }
  int windowIndex() const { return _window; }
  int nonConvergedWindows() const { return _nonConvergedWindows; }
  /// Wall seconds in communication (send, receive, waiting) and in measures + acceleration.
  double communicationSeconds() const { return _communicationSeconds; }
  double accelerationSeconds() const { return _accelerationSeconds; }

private:
  /// @param withVerdict append whether to move on and whether the window converged
  void sendData(const std::vector<CouplingData *> &list, bool withVerdict, bool moveOn);
  /// @return the verdict bits of the message (MoveOn, Converged), 0 if it has none
  std::uint32_t receiveData(const std::vector<CouplingData *> &list);
  std::vector<const time::Sample *> samplesToSend(const CouplingData &data) const;
  void sendMessage(com::ByteWriter header, const std::vector<CouplingData *> &list);
  void storeIterations();
  void readSamples(com::ByteReader &in, CouplingData &data) const;
  void exchangeInitialData();
  void completeWindow();
  bool measureAndAccelerate();
  void accelerate();
  void moveToNextWindow();
  void setUpExtrapolation();
  void extrapolateNextWindow();
  /// The extrapolated first guess of the window about to start, as the input of its first
  /// iteration (received data) and the previous iteration of the second's measures.
  void applyGuess(CouplingData &data, const WindowExtrapolation &extrapolation);
  void takeOverState();
  void repeatWindow();
  void checkEnd();
  double windowEnd() const { return _windowStart + _windowSize; }
  void startAt(double time);
  void agreeOnStartTime();

  util::Logger _log{"coupling::CouplingScheme"};
  SchemeSettings _settings;
  com::Channel &_channel;
  std::vector<CouplingData *> _send;
  std::vector<CouplingData *> _receive;
  std::vector<std::unique_ptr<ConvergenceMeasure>> _measures;
  std::unique_ptr<acceleration::Acceleration> _acceleration;
  std::vector<CouplingData *> _accelerated;
  /// The data this participant reads in a window's first iteration before the peer sends
  /// anything new, each with its extrapolation (<extrapolation-order/>; empty: none).
  std::vector<std::pair<CouplingData *, WindowExtrapolation>> _extrapolated;
  Eigen::VectorXd _accX;       ///< acceleration input of this iteration (work vector)
  Eigen::VectorXd _accValues;  ///< H(x) in, next input out (work vector)
  std::unique_ptr<IterationLogs> _logs;
  double _communicationSeconds = 0.0;
  double _accelerationSeconds = 0.0;

  double _time = 0.0;
  double _windowStart = 0.0;
  double _windowSize = 0.0;
  int _window = 1;
  int _firstWindow = 1;  ///< the first window of this run (> 1 after a restart)
  int _iteration = 1;
  int _totalIterations = 1;
  int _nonConvergedWindows = 0;
  bool _ongoing = true;
  bool _windowComplete = false;
  bool _writeCheckpoint = false;
  bool _readCheckpoint = false;
  bool _initialized = false;
  bool _converged = false;  ///< the last iteration met the measures (told to the first)
  std::vector<std::uint8_t> _pendingState;  ///< restoreState() until initialize()
  std::function<void(double)> _onReceive;
  util::Stopwatch _windowClock;
  util::Stopwatch _runClock;
};

} // namespace couplet::coupling

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <optional>
#include <string>

namespace couplet::coupling {

/// How one participant takes part in a two-participant coupling scheme.
struct SchemeSettings {
  bool serial = true;
  bool implicit = false;
  bool isFirst = true;                     ///< the `first` of <participants first= second=/>
  std::string localName;
  std::string peerName;
  double windowSize = -1.0;                ///< fixed window size; unused with firstParticipantSetsWindow
  bool firstParticipantSetsWindow = false; ///< <time-window-size method="first-participant"/>
  std::optional<double> maxTime;
  std::optional<int> maxWindows;
  int minIterations = 1;
  int maxIterations = 100;
  /// The first guess of each window's data: 0 the last window's values, 1 linear, 2
  /// quadratic extrapolation of the last windows' (WindowExtrapolation; implicit only).
  int extrapolationOrder = 0;
  std::string logDirectory = ".";          ///< where couplet-<participant>-*.log are written
  /// A run restarted at this time (the end of an earlier window): the coupling starts
  /// there, in the window that follows, and the logs continue the earlier run's.
  std::optional<double> startTime;
};

} // namespace couplet::coupling

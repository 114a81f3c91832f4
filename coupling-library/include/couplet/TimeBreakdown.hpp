// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// Where a participant's time inside the coupling library went (a Couplet extension of the
/// preCICE API: Participant::timeBreakdown()).

namespace couplet {

/// Wall seconds since the participant was constructed.
struct TimeBreakdown {
  double mapping = 0.0;       ///< computing the mappings and mapping data (write and read)
  double communication = 0.0; ///< sending and receiving, including waiting for the peer
  double acceleration = 0.0;  ///< convergence measures and acceleration
};

} // namespace couplet

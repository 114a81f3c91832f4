// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// The file of Participant::writeCouplingState() (a Couplet extension for restarts): a
/// header naming the participant and the time, then the coupling scheme's state bytes
/// (CouplingScheme::writeState: the extrapolation's window ends, the quasi-Newton columns).
/// Written to PATH.tmp and renamed, so a run stopped while writing leaves the last state.
#include <cstdint>
#include <string>
#include <vector>

namespace couplet::participant {

struct CouplingStateFile {
  std::string participant;
  double time = 0.0;
  std::vector<std::uint8_t> state;

  /// @throws couplet::Error naming the file if it cannot be written
  void write(const std::string &path) const;
  /// @throws couplet::Error naming the file if it is missing, not a coupling state or truncated
  static CouplingStateFile read(const std::string &path);
};

} // namespace couplet::participant

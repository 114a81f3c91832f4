// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "restart/ModelFingerprint.hpp"
#include "restart/RestartData.hpp"

#include <filesystem>
#include <istream>

namespace couplet::solid::restart {

/// The restart file of a `couplet-solid` job (`<job>.restart` next to the deck, written
/// at *RESTART, WRITE, FREQUENCY=N): one RestartData with the fingerprint of the model it
/// belongs to, so that `couplet-solid JOB --restart` continues the step where it stopped
/// and gives the same numbers, bit for bit, as the run that went on without stopping.
///
/// Format (native little-endian, version 1): the 8 bytes `CPLSRS01`; the fingerprint
/// (hash, nodes, dofs, elements); the step index, procedure flags (dynamic, NLGEOM,
/// hasAcceleration) and HHT alpha; step time, total time, increment, the next increment
/// size, the quick-increment count and the step's Newton iterations; the arrays
/// displacement, velocity, acceleration, internalForce, externalForce and
/// stepStartDisplacement, each as its name, length and IEEE doubles; the output files
/// (name, bytes); the 8 bytes `CPLSREND`. The file is written to PATH.tmp and renamed,
/// so that a run killed while writing keeps the previous restart file.
class RestartFile final {
public:
  /// @throws SolidError naming @p path when it cannot be written.
  static void write(const std::filesystem::path &path, const RestartData &data, const ModelFingerprint &model);

  /// Reads a file written by write() for the model @p model.
  /// @throws SolidError naming @p path when it cannot be read, is not a restart file of
  ///         this version, is cut short, or belongs to another model (counts or hash),
  ///         with what to do about it.
  static RestartData read(const std::filesystem::path &path, const ModelFingerprint &model);

private:
  static RestartData read(std::istream &in, const std::filesystem::path &path, const ModelFingerprint &model);
};

} // namespace couplet::solid::restart

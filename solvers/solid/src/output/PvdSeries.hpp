// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace couplet::solid::output {

/// A ParaView collection (.pvd) of (time, file) entries, rewritten whole (AtomicFile)
/// after every add(), so that the file is valid at any moment: ParaView can follow a
/// running job, and a killed run leaves a series of the frames it finished.
class PvdSeries final {
public:
  /// Nothing is written before the first add().
  explicit PvdSeries(std::string path) : _path(std::move(path)) {}

  const std::string &path() const { return _path; }
  const std::vector<std::pair<double, std::string>> &entries() const { return _entries; }

  /// @param time the timestep attribute (total time; the mode number for mode shapes)
  /// @param file the dataset, relative to the .pvd's directory (usually its file name)
  /// @throws SolidError when the file cannot be written.
  void add(double time, const std::string &file);

private:
  std::string _path;
  std::vector<std::pair<double, std::string>> _entries;
};

} // namespace couplet::solid::output

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "config/Configuration.hpp"
#include "coupling/CouplingScheme.hpp"
#include "io/MeshFields.hpp"
#include "io/VtuExporter.hpp"
#include "io/WatchPoint.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace couplet::participant {

/// The <export:vtu/> and <watch-point/> output of one participant: written at
/// initialization, after every completed window (or every n-th), and after every
/// iteration where every-iteration="true".
class ParticipantOutput {
public:
  /// @param meshes       every mesh of the participant with its data fields; must outlive this
  /// @param restartTime  a restarted run: the watch-point logs keep the rows before it
  ParticipantOutput(const config::ParticipantConfig &participant, std::vector<io::MeshFields> meshes,
                    std::optional<double> restartTime = std::nullopt);

  /// Writes the initial state (t = 0, or the restart time).
  void writeInitial(double time);

  /// Called after each advance(): writes what the scheme's new state asks for.
  void afterAdvance(const coupling::CouplingScheme &scheme);

private:
  void writeAll(io::VtuExporter &exporter, const std::string &label, double time);

  std::vector<io::MeshFields> _meshes;
  std::vector<std::unique_ptr<io::VtuExporter>> _exporters;
  std::vector<std::unique_ptr<io::WatchPoint>> _watchPoints;
  int _iterationsInWindow = 0;
};

} // namespace couplet::participant

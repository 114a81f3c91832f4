// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "io/MeshFields.hpp"
#include "util/TableWriter.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace couplet::io {

/// <watch-point name= mesh= coordinate=/>: writes the coordinates and all data of the
/// mesh vertex nearest to the given point to couplet-<participant>-watchpoint-<name>.log
/// after every time window, in the columns of preCICE's watch-point files
/// (Time, Coordinate0.., <Data>0..). Couplet watches the nearest vertex; preCICE
/// interpolates on the nearest element, which coincides at vertices.
class WatchPoint {
public:
  WatchPoint(std::string name, std::vector<double> coordinate, std::string directory, std::string participant);

  /// Chooses the vertex and opens the log. @pre the mesh has vertices
  /// @param restartTime  a run restarted at this time keeps the earlier run's rows before it
  void initialize(const MeshFields &meshFields, std::optional<double> restartTime = std::nullopt);
  void write(double time);

private:
  std::string _name;
  std::vector<double> _coordinate;
  std::string _path;
  MeshFields _meshFields;
  int _vertex = -1;
  std::unique_ptr<util::TableWriter> _table;
  std::optional<double> _skipTime;  ///< a restart time whose row the earlier run wrote
};

} // namespace couplet::io

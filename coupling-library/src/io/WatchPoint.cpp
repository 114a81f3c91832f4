// SPDX-License-Identifier: LGPL-3.0-or-later
#include "io/WatchPoint.hpp"

#include "mesh/SpatialIndex.hpp"
#include "util/Check.hpp"

#include <algorithm>
#include <cmath>

namespace couplet::io {

WatchPoint::WatchPoint(std::string name, std::vector<double> coordinate, std::string directory,
                       std::string participant)
    : _name(std::move(name)), _coordinate(std::move(coordinate)),
      _path(directory + "/couplet-" + participant + "-watchpoint-" + _name + ".log") {}

void WatchPoint::initialize(const MeshFields &meshFields, std::optional<double> restartTime) {
  _meshFields = meshFields;
  const mesh::Mesh &m = *meshFields.mesh;
  COUPLET_CHECK(m.vertexCount() > 0, "<watch-point name=\"" << _name << "\" mesh=\"" << m.name()
                                     << "\"/>: the mesh has no vertices to watch");
  COUPLET_CHECK(static_cast<int>(_coordinate.size()) == m.dimensions(),
                "<watch-point name=\"" << _name << "\"/> has " << _coordinate.size()
                << " coordinates but mesh '" << m.name() << "' is " << m.dimensions() << "D");
  _vertex = m.index().nearest(_coordinate.data());
  std::vector<util::TableWriter::Column> columns{{"Time", util::TableWriter::Kind::Double}};
  for (int d = 0; d < m.dimensions(); ++d)
    columns.push_back({"Coordinate" + std::to_string(d), util::TableWriter::Kind::Double});
  for (const auto &f : meshFields.fields) {
    if (f.components == 1) columns.push_back({f.name, util::TableWriter::Kind::Double});
    else
      for (int c = 0; c < f.components; ++c)
        columns.push_back({f.name + std::to_string(c), util::TableWriter::Kind::Double});
  }
  // A restarted run keeps the earlier run's rows up to the restart time, that of the
  // restart time included (the converged values; the restarted run has only its initial
  // data there), allowing for round-off (the earlier run summed window sizes).
  std::optional<double> keepBefore;
  if (restartTime) keepBefore = *restartTime + 1e-9 * std::max(1.0, std::abs(*restartTime));
  _table = std::make_unique<util::TableWriter>(_path, columns, keepBefore);
  const auto &last = _table->lastKeptRow();
  if (restartTime && !last.empty() && *keepBefore - last.front() < 2e-9 * std::max(1.0, std::abs(*restartTime)))
    _skipTime = last.front();
}

void WatchPoint::write(double time) {
  if (_skipTime) {  // the row of the restart time, kept from the earlier run
    const bool same = std::abs(time - *_skipTime) < 2e-9 * std::max(1.0, std::abs(time));
    _skipTime.reset();
    if (same) return;
  }
  const mesh::Mesh &m = *_meshFields.mesh;
  std::vector<double> row{time};
  const double *x = m.vertex(_vertex);
  row.insert(row.end(), x, x + m.dimensions());
  for (const auto &f : _meshFields.fields) {
    const Eigen::VectorXd values = f.values(time);
    for (int c = 0; c < f.components; ++c) row.push_back(values[static_cast<Eigen::Index>(_vertex) * f.components + c]);
  }
  _table->writeRow(row);
}

} // namespace couplet::io

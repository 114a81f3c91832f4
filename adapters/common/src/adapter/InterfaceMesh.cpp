// SPDX-License-Identifier: LGPL-3.0-or-later
#include "adapter/InterfaceMesh.hpp"

#include "adapter/AdapterError.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace couplet::adapter {

InterfaceMesh::InterfaceMesh(Participant &participant, const InterfaceConfig &config,
                             const std::vector<Eigen::Vector3d> &items)
    : _config(config)
{
  if (items.empty())
    throw AdapterError(config.where + ": interface '" + config.mesh + "' on '" + config.patch +
                       "' has no " + (config.location == Location::Points ? "points" : "faces"));
  try {
    _dimensions = participant.getMeshDimensions(config.mesh);
  } catch (const Error &e) {
    throw AdapterError(config.where + ": mesh '" + config.mesh + "': " + e.what());
  }
  if (_dimensions != 2 && _dimensions != 3)
    throw AdapterError(config.where + ": mesh '" + config.mesh + "' has " + std::to_string(_dimensions) +
                       " dimensions; the adapters couple 2D and 3D meshes");

  // Vertices: every item in 3D; in 2D the distinct (x, y), merged within a round-off
  // distance of the interface's size.
  Eigen::Vector3d lo = items.front(), hi = items.front();
  for (const Eigen::Vector3d &x : items) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double tolerance = 1e-9 * std::max((hi - lo).head<2>().norm(), 1e-30);
  std::vector<double> coordinates;
  _group.resize(items.size());
  std::map<std::pair<long long, long long>, std::size_t> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (_dimensions == 3) {
      _group[i] = _groupSize.size();
      _groupSize.push_back(1);
      coordinates.insert(coordinates.end(), {items[i].x(), items[i].y(), items[i].z()});
      continue;
    }
    const auto key = std::make_pair(std::llround((items[i].x() - lo.x()) / tolerance),
                                    std::llround((items[i].y() - lo.y()) / tolerance));
    const auto [it, fresh] = seen.emplace(key, _groupSize.size());
    if (fresh) {
      _groupSize.push_back(0);
      coordinates.insert(coordinates.end(), {items[i].x(), items[i].y()});
    }
    _group[i] = it->second;
    ++_groupSize[it->second];
  }
  _ids.resize(_groupSize.size());
  try {
    participant.setMeshVertices(config.mesh, coordinates, _ids);
  } catch (const Error &e) { // e.g. a mesh the participant receives instead of providing
    throw AdapterError(config.where + ": mesh '" + config.mesh + "': " + e.what());
  }
}

void InterfaceMesh::write(Participant &participant, const std::string &data,
                          const std::vector<Eigen::Vector3d> &values, Combine combine) const
{
  std::vector<double> buffer(_ids.size() * _dimensions, 0.0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double w = combine == Combine::Mean ? 1.0 / _groupSize[_group[i]] : 1.0;
    for (int d = 0; d < _dimensions; ++d)
      buffer[_group[i] * _dimensions + d] += w * values[i][d];
  }
  participant.writeData(_config.mesh, data, _ids, buffer);
}

std::vector<Eigen::Vector3d> InterfaceMesh::read(const Participant &participant, const std::string &data,
                                                 double relativeTime, Spread spread) const
{
  std::vector<double> buffer(_ids.size() * _dimensions, 0.0);
  participant.readData(_config.mesh, data, _ids, relativeTime, buffer);
  std::vector<Eigen::Vector3d> values(_group.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < _group.size(); ++i) {
    const double w = spread == Spread::Split ? 1.0 / _groupSize[_group[i]] : 1.0;
    for (int d = 0; d < _dimensions; ++d)
      values[i][d] = w * buffer[_group[i] * _dimensions + d];
  }
  return values;
}

} // namespace couplet::adapter

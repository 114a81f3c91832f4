// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "adapter/AdapterConfig.hpp"

#include <couplet/Participant.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace couplet::adapter {

/// The vertices of one coupling mesh, made from the solver's interface items (face centres
/// or points/nodes, in the solver's order), and the data between the two.
///
/// On a 3D coupling mesh each item is a vertex. On a 2D one (`dimensions="2"`, for
/// one-cell-thick fluid meshes and one-element-thick solids), items with the same (x, y)
/// are one vertex: a fluid patch's front and back points, a solid's nodes through the
/// depth. Writing combines an item group (mean or sum), reading gives each item of the
/// group the vertex's value (whole, or split equally for forces), with z = 0.
class InterfaceMesh {
public:
  enum class Combine { Mean, Sum };
  enum class Spread { Copy, Split };

  /// Registers the vertices with @p participant (before initialize()).
  /// @throws AdapterError when the mesh is not the participant's, has no items, or its
  ///         dimensions are neither 2 nor 3.
  InterfaceMesh(Participant &participant, const InterfaceConfig &config, const std::vector<Eigen::Vector3d> &items);

  const InterfaceConfig &config() const { return _config; }
  int dimensions() const { return _dimensions; }
  std::size_t itemCount() const { return _group.size(); }
  std::size_t vertexCount() const { return _ids.size(); }
  /// Number of items that share each item's vertex.
  int groupSize(std::size_t item) const { return _groupSize[_group[item]]; }

  void write(Participant &participant, const std::string &data, const std::vector<Eigen::Vector3d> &values,
             Combine combine) const;
  std::vector<Eigen::Vector3d> read(const Participant &participant, const std::string &data, double relativeTime,
                                    Spread spread) const;

private:
  InterfaceConfig _config;
  int _dimensions = 3;
  std::vector<VertexID> _ids;
  std::vector<std::size_t> _group; ///< item -> vertex
  std::vector<int> _groupSize;     ///< vertex -> number of items
};

} // namespace couplet::adapter

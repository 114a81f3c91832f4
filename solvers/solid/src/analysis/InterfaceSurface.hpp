// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "model/Model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace couplet::solid::analysis {

/// A named *SURFACE as a coupling interface sees it: its nodes (each once, in order of
/// first appearance) with reference coordinates, and its faces with their node ids in the
/// face's node order (outward normal by the right-hand rule, corners first).
struct InterfaceSurface {
  struct Face {
    int element = 0;
    int face = 0;           ///< ccx face number (S1..S6 -> 1..6)
    std::vector<int> nodes; ///< node ids
  };
  std::string name;
  std::vector<int> nodes;
  Eigen::Matrix<double, Eigen::Dynamic, 3> coordinates; ///< one row per entry of nodes
  std::vector<Face> faces;

  /// The *SURFACE @p name (case-insensitive) of @p model.
  /// @throws SolidError listing the defined surfaces when @p name is not one.
  static InterfaceSurface of(const model::Model &model, const std::string &name);
};

} // namespace couplet::solid::analysis

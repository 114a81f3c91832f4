// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "meshio/FoamTokenizer.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace couplet::fluid::meshio {

/// Readers of the OpenFOAM ASCII list forms found in polyMesh files:
/// `N ( a b ... )` (one line or many), `( a b ... )` without a size, `N{a}` (N copies of
/// a), an optional leading type word such as List<label>, and for faces the compact
/// entries `4(0 1 2 3)`. Each throws FluidError at file:line naming the entry expected
/// ("owner entry 12 of 55").
class FoamLists final {
public:
  /// A labelList; @p what names an entry in messages ("owner").
  static std::vector<int> labels(FoamTokenizer &tokens, const std::string &what);
  /// A vectorField of `(x y z)` entries.
  static std::vector<Eigen::Vector3d> vectors(FoamTokenizer &tokens, const std::string &what);
  /// A faceList of `n(p0 p1 ...)` entries, into compressed rows (offsets of size faces + 1).
  static void faces(FoamTokenizer &tokens, std::vector<int> &offsets, std::vector<int> &points);
};

} // namespace couplet::fluid::meshio

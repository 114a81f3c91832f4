// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "mesh/PolyMesh.hpp"
#include "meshio/FoamFile.hpp"

#include <vector>

namespace couplet::fluid::meshio {

/// Reads the polyBoundaryMesh list of constant/polyMesh/boundary:
///
///     3 ( movingWall { type wall; inGroups 1(wall); nFaces 4; startFace 17; } ... )
///
/// Each patch needs `type`, `nFaces` and `startFace`; `inGroups`, `physicalType` and any
/// other entry are skipped. Types: patch, wall, empty, symmetryPlane and symmetry; any
/// other (cyclic, processor, wedge, ...) is refused at file:line with the supported list.
class FoamBoundary final {
public:
  static std::vector<mesh::Patch> read(FoamFile &file);
};

} // namespace couplet::fluid::meshio

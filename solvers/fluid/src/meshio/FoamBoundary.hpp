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
/// The patches must follow one another from the first boundary face to the last, checked
/// here so that the message names the patch's line.
class FoamBoundary final {
public:
  /// @param faceCount, internalFaceCount of the faces and neighbour files
  static std::vector<mesh::Patch> read(FoamFile &file, int faceCount, int internalFaceCount);
};

} // namespace couplet::fluid::meshio

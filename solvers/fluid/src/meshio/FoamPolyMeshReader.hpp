// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "mesh/PolyMesh.hpp"

#include <filesystem>

namespace couplet::fluid::meshio {

/// Reads an OpenFOAM mesh folder, constant/polyMesh/{points, faces, owner, neighbour,
/// boundary}, in ASCII as OpenFOAM (v1912 and the like) writes it: blockMesh,
/// gmshToFoam, snappyHexMesh output. faces may be a faceList or a faceCompactList
/// (offsets then point indices); labelLists may be uniform (`N{v}`); a neighbour list
/// padded with -1 to the face count (old OpenFOAM) is trimmed.
///
/// Refused, with a FluidError naming file:line and the fix: binary or compressed files,
/// patch types other than patch/wall/empty/symmetryPlane/symmetry, lists of the wrong
/// size, and any invariant PolyMesh checks.
class FoamPolyMeshReader final {
public:
  /// @param directory a case folder (holding constant/polyMesh) or a polyMesh folder
  static mesh::PolyMesh read(const std::filesystem::path &directory);
};

} // namespace couplet::fluid::meshio

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "mesh/PolyMesh.hpp"

#include <map>
#include <string>

namespace couplet::fluid::meshio {

/// Reads a Gmsh mesh (.msh format 2.2 or 4.1, ASCII or binary) into a PolyMesh: the 3D
/// elements (first-order tetrahedra, hexahedra, prisms, pyramids) become cells, each 2D
/// physical group (Physical Surface) a patch named after its $PhysicalNames name, ordered by
/// physical tag. Every boundary face must be in exactly one physical surface. See
/// GmshFileReader for the file, GmshPolyMeshBuilder for the numbering.
///
/// Example (.geo of a 2D channel extruded one cell thick):
/// @code
/// Extrude {0, 0, 0.1} { Surface{1}; Layers{1}; Recombine; }
/// Physical Surface("frontAndBack") = {1, 26};  Physical Volume("fluid") = {1};
/// @endcode
/// @code
/// auto mesh = readGmshMesh("channel.msh", {{"frontAndBack", PatchType::Empty},
///                                          {"walls", PatchType::Wall}});
/// @endcode
/// @param patchTypes the type of named patches (from the case file); others are Patch
/// @throws FluidError naming the file, line or byte offset and the fix (see the readers)
mesh::PolyMesh readGmshMesh(const std::string &path,
                            const std::map<std::string, mesh::PatchType> &patchTypes = {});

} // namespace couplet::fluid::meshio

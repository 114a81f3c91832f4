// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "meshio/GmshFile.hpp"
#include "mesh/PolyMesh.hpp"

#include <map>
#include <string>

namespace couplet::fluid::meshio {

/// Builds a PolyMesh from the volume and boundary elements of a Gmsh file:
/// - cells: the 3D elements (tetrahedra, hexahedra, prisms, pyramids) ordered by their
///   sorted node tags (lexicographically: first by the lowest node tag), an element listed
///   in several physical volumes once. Not by element tag: format 2.2 renumbers elements
///   type by type, 4.1 does not, while both keep the node tags; so the same mesh written as
///   2.2 or 4.1, text or binary, gives the same PolyMesh, and the cells follow Gmsh's
///   node numbering (bandwidth-reduced by default, Mesh.Renumber);
/// - points: the nodes used by cells, in ascending node tag; others are dropped;
/// - faces: the cell faces of gmshCellFaces() (outward), matched by their sorted point set;
///   a face of two cells is internal, owned by the lower cell with the owner's point order;
///   internal faces sorted by owner, then neighbour (upper-triangular order);
/// - patches: one per 2D physical group (Physical Surface), named after $PhysicalNames,
///   ordered by physical tag (a group named in $PhysicalNames without elements gives an
///   empty patch); its faces are the cell faces that match its triangles and
///   quadrangles, sorted by owner cell, with the cell's (outward) point order.
/// A 2D case meshed one cell thick (Extrude {...} { Layers{1}; Recombine; }) is read as
/// any other: its front and back are patches like the others.
class GmshPolyMeshBuilder {
public:
  /// @param patchTypes type of each named patch; patches not named are PatchType::Patch
  ///        (names mean nothing by themselves: "frontAndBack" is Empty only if told so)
  /// @throws FluidError with the count, one example and the fix for: boundary faces in no
  ///         physical surface, boundary elements that match no cell face or an internal one,
  ///         a face in two physical surfaces, faces shared by three cells, a 2D physical
  ///         group without a name, two groups with one name, a @p patchTypes name that is
  ///         no patch, elements naming nodes $Nodes lacks, a file without 3D elements.
  static mesh::PolyMesh build(const GmshFile &file,
                              const std::map<std::string, mesh::PatchType> &patchTypes);
};

} // namespace couplet::fluid::meshio

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

namespace couplet::fluid::meshio {

/// The Gmsh element types the mesh reader accepts (numbers as in the Gmsh manual, section
/// "MSH file format"), with their node count and dimension. Node orderings, from the manual
/// (reference coordinates in brackets):
/// - 15 point: 0;  1 line: 0 1;
/// - 2 triangle: 0 [0,0] 1 [1,0] 2 [0,1];  3 quadrangle: 0 [-1,-1] 1 [1,-1] 2 [1,1] 3 [-1,1];
/// - 4 tetrahedron: 0 [0,0,0] 1 [1,0,0] 2 [0,1,0] 3 [0,0,1];
/// - 5 hexahedron: 0 [-1,-1,-1] 1 [1,-1,-1] 2 [1,1,-1] 3 [-1,1,-1], then 4..7 the same at
///   z = +1 (the bottom quad 0 1 2 3 turns counter-clockwise seen from the top 4 5 6 7);
/// - 6 prism: 0 [0,0,-1] 1 [1,0,-1] 2 [0,1,-1], then 3 4 5 the same at z = +1;
/// - 7 pyramid: base 0 [-1,-1,0] 1 [1,-1,0] 2 [1,1,0] 3 [-1,1,0], apex 4 [0,0,1].
/// Every other type (second and higher order, polygons, ...) is refused by the readers.
struct GmshElementType {
  int type = 0;
  int dim = 0;
  int nodeCount = 0;
  const char *name = "";

  /// The accepted type @p type, or nullptr.
  static const GmshElementType *find(int type);
  /// "10-node second-order tetrahedron (type 11)" for the types Gmsh writes, or
  /// "element type N" for others; used in messages about refused types.
  static std::string describe(int type);
  /// The fix for a refused type (first order for higher-order ones).
  static std::string fixFor(int type);
};

/// The faces of a volume cell type, each an ordered list of local node indices whose
/// right-hand-rule normal points out of the cell (for positively oriented Gmsh elements):
/// - tetrahedron: (0 2 1) (0 1 3) (0 3 2) (1 2 3);
/// - hexahedron: (0 3 2 1) (4 5 6 7) (0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7);
/// - prism: (0 2 1) (3 4 5) (0 1 4 3) (1 2 5 4) (2 0 3 5);
/// - pyramid: (0 3 2 1) (0 1 4) (1 2 4) (2 3 4) (3 0 4).
/// @pre @p type is 4, 5, 6 or 7.
const std::vector<std::vector<int>> &gmshCellFaces(int type);

} // namespace couplet::fluid::meshio

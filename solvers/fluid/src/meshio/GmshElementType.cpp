// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/GmshElementType.hpp"

#include <array>

namespace couplet::fluid::meshio {

namespace {

const std::array<GmshElementType, 8> accepted{{
    {15, 0, 1, "point"},
    {1, 1, 2, "line"},
    {2, 2, 3, "triangle"},
    {3, 2, 4, "quadrangle"},
    {4, 3, 4, "tetrahedron"},
    {5, 3, 8, "hexahedron"},
    {6, 3, 6, "prism"},
    {7, 3, 5, "pyramid"},
}};

struct Refused {
  int type;
  const char *name;
};

// Higher-order types Gmsh writes for Mesh.ElementOrder = 2 (and the incomplete
// "serendipity" ones of Mesh.SecondOrderIncomplete = 1), named for messages.
const std::array<Refused, 12> higherOrder{{
    {8, "3-node second-order line"},
    {9, "6-node second-order triangle"},
    {10, "9-node second-order quadrangle"},
    {11, "10-node second-order tetrahedron"},
    {12, "27-node second-order hexahedron"},
    {13, "18-node second-order prism"},
    {14, "14-node second-order pyramid"},
    {16, "8-node second-order quadrangle"},
    {17, "20-node second-order hexahedron"},
    {18, "15-node second-order prism"},
    {19, "13-node second-order pyramid"},
    {29, "20-node third-order tetrahedron"},
}};

} // namespace

const GmshElementType *GmshElementType::find(int type)
{
  for (const auto &t : accepted)
    if (t.type == type)
      return &t;
  return nullptr;
}

std::string GmshElementType::describe(int type)
{
  for (const auto &r : higherOrder)
    if (r.type == type)
      return std::string(r.name) + " (type " + std::to_string(type) + ")";
  return "element type " + std::to_string(type);
}

std::string GmshElementType::fixFor(int type)
{
  for (const auto &r : higherOrder)
    if (r.type == type)
      return "the fluid solver takes first-order cells only: re-mesh with "
             "`Mesh.ElementOrder = 1;` in the .geo (or `gmsh -3 -order 1 ...`)";
  return "the fluid solver takes tetrahedra, hexahedra, prisms and pyramids (types 4-7) "
         "bounded by triangles and quadrangles (types 2, 3); re-mesh with first-order "
         "3D elements of these types";
}

const std::vector<std::vector<int>> &gmshCellFaces(int type)
{
  static const std::vector<std::vector<int>> tet{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  static const std::vector<std::vector<int>> hex{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  static const std::vector<std::vector<int>> prism{
      {0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  static const std::vector<std::vector<int>> pyramid{
      {0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  switch (type) {
  case 4:
    return tet;
  case 5:
    return hex;
  case 6:
    return prism;
  default:
    return pyramid;
  }
}

} // namespace couplet::fluid::meshio

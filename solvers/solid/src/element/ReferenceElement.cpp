// SPDX-License-Identifier: LGPL-3.0-or-later
#include "element/ReferenceElement.hpp"

namespace couplet::solid::element {

namespace {

// Faces in CalculiX numbering (S1 first), 1-based node numbers as in the manual, listed
// counter-clockwise seen from outside: corners, then the mid-edge nodes of the edges
// corner1-corner2, corner2-corner3, ... For the linear cells only the corners are used.
constexpr int hexFaces[6][8] = {{1, 4, 3, 2, 12, 11, 10, 9},  {5, 6, 7, 8, 13, 14, 15, 16},
                                {1, 2, 6, 5, 9, 18, 13, 17},  {2, 3, 7, 6, 10, 19, 14, 18},
                                {3, 4, 8, 7, 11, 20, 15, 19}, {4, 1, 5, 8, 12, 17, 16, 20}};
constexpr int tetFaces[4][6] = {
    {1, 3, 2, 7, 6, 5}, {1, 2, 4, 5, 9, 8}, {2, 3, 4, 6, 10, 9}, {3, 1, 4, 7, 8, 10}};

QuadratureRule volumeRule(ElementType type)
{
  switch (type) {
  case ElementType::C3D4: return QuadratureRule::tetrahedron(1);
  case ElementType::C3D10: return QuadratureRule::tetrahedron(4);
  case ElementType::C3D20: return QuadratureRule::hexahedron(3);
  case ElementType::C3D8:
  case ElementType::C3D8I:
  case ElementType::C3D20R: return QuadratureRule::hexahedron(2);
  }
  return QuadratureRule::hexahedron(2);
}

QuadratureRule massRuleOf(ElementType type)
{
  switch (type) {
  case ElementType::C3D4:
  case ElementType::C3D10: return QuadratureRule::collapsedTetrahedron(4);
  case ElementType::C3D8:
  case ElementType::C3D8I:
  case ElementType::C3D20:
  case ElementType::C3D20R: return QuadratureRule::hexahedron(3);
  }
  return QuadratureRule::hexahedron(3);
}

QuadratureRule faceRuleOf(ElementType type)
{
  switch (type) {
  case ElementType::C3D4: return QuadratureRule::triangle(1);
  case ElementType::C3D10: return QuadratureRule::triangle(3);
  case ElementType::C3D20: return QuadratureRule::quadrilateral(3);
  case ElementType::C3D8:
  case ElementType::C3D8I:
  case ElementType::C3D20R: return QuadratureRule::quadrilateral(2);
  }
  return QuadratureRule::quadrilateral(2);
}

template <int Width>
std::vector<ElementFace> makeFaces(const int (*table)[Width], int faces, int nodesPerFace)
{
  std::vector<ElementFace> result(faces);
  for (int f = 0; f < faces; ++f) {
    result[f].number = f + 1;
    result[f].nodeCount = nodesPerFace;
    for (int k = 0; k < nodesPerFace; ++k)
      result[f].nodes[k] = table[f][k] - 1;
  }
  return result;
}

} // namespace

CellType volumeCell(ElementType type)
{
  switch (type) {
  case ElementType::C3D4: return CellType::Tet4;
  case ElementType::C3D10: return CellType::Tet10;
  case ElementType::C3D8:
  case ElementType::C3D8I: return CellType::Hex8;
  case ElementType::C3D20:
  case ElementType::C3D20R: return CellType::Hex20;
  }
  return CellType::Hex8;
}

CellType faceCell(ElementType type)
{
  switch (volumeCell(type)) {
  case CellType::Tet4: return CellType::Tri3;
  case CellType::Tet10: return CellType::Tri6;
  case CellType::Hex8: return CellType::Quad4;
  default: return CellType::Quad8;
  }
}

ReferenceElement::ReferenceElement(ElementType type)
    : _type(type), _shape(volumeCell(type)), _rule(volumeRule(type)), _massRule(massRuleOf(type)), _faceShape(faceCell(type)),
      _faceRule(faceRuleOf(type))
{
  for (int q = 0; q < _rule.size(); ++q) {
    _values.emplace_back();
    _gradients.emplace_back();
    _shape.values(_rule.point(q), _values.back());
    _shape.gradients(_rule.point(q), _gradients.back());
  }
  for (int q = 0; q < _faceRule.size(); ++q) {
    _faceValues.emplace_back();
    _faceGradients.emplace_back();
    _faceShape.values(_faceRule.point(q), _faceValues.back());
    _faceShape.gradients(_faceRule.point(q), _faceGradients.back());
  }
  if (isSimplex(_shape.cell()))
    _faces = makeFaces<6>(tetFaces, 4, _faceShape.nodeCount());
  else
    _faces = makeFaces<8>(hexFaces, 6, _faceShape.nodeCount());
}

const ReferenceElement &ReferenceElement::of(ElementType type)
{
  // Function-local statics: built once on first use, thread-safe since C++11.
  static const ReferenceElement c3d4(ElementType::C3D4);
  static const ReferenceElement c3d10(ElementType::C3D10);
  static const ReferenceElement c3d8(ElementType::C3D8);
  static const ReferenceElement c3d8i(ElementType::C3D8I);
  static const ReferenceElement c3d20(ElementType::C3D20);
  static const ReferenceElement c3d20r(ElementType::C3D20R);
  switch (type) {
  case ElementType::C3D4: return c3d4;
  case ElementType::C3D10: return c3d10;
  case ElementType::C3D8: return c3d8;
  case ElementType::C3D8I: return c3d8i;
  case ElementType::C3D20: return c3d20;
  case ElementType::C3D20R: return c3d20r;
  }
  return c3d8;
}

} // namespace couplet::solid::element

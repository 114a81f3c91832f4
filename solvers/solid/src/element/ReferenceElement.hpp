// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "element/QuadratureRule.hpp"
#include "element/ShapeFunctions.hpp"
#include "model/ElementType.hpp"

#include <array>
#include <vector>

namespace couplet::solid::element {

/// The element types are those of the model (*ELEMENT, TYPE=...); this module adds their
/// interpolation, integration and faces.
using ElementType = model::ElementType;

/// The interpolation cell of the element's volume (Hex8 for C3D8I: the incompatible
/// modes are element-internal and are provided by IncompatibleModes).
CellType volumeCell(ElementType type);

/// The interpolation cell of the element's faces (Tri3, Tri6, Quad4, Quad8).
CellType faceCell(ElementType type);

/// One face of an element, as addressed by *DLOAD (P1..P6) and *SURFACE (S1..S6).
struct ElementFace {
  /// CalculiX face number, 1-based: S1..S6 for bricks, S1..S4 for tetrahedra.
  int number = 0;
  /// Local (0-based) element node indices, corners first, then for quadratic faces the
  /// mid-edge node of each corner-to-next-corner edge. Ordered counter-clockwise seen
  /// from outside, so that dX/du x dX/dv of the face cell points out of the element.
  /// (The manual lists the same node sets in the opposite sense, e.g. S1 = 1-2-3-4; ccx's
  /// element routine uses this outward sense.)
  std::array<int, 8> nodes{};
  int nodeCount = 0;
};

/// Everything about an element type that does not depend on its coordinates: shape
/// functions, integration scheme (as in ccx), faces with their face cell and face rule,
/// and the shape functions tabulated at the integration points.
///
/// Integration schemes (ccx): C3D4 1 point, C3D10 4 points, C3D8 and C3D8I 2x2x2,
/// C3D20 3x3x3, C3D20R 2x2x2. Face rules for pressure: C3D4 1 point, C3D10 3 points,
/// C3D8/C3D8I/C3D20R 2x2, C3D20 3x3.
///
/// Instances are immutable and shared: ReferenceElement::of(type) returns the one
/// instance per type (built on first use, thread-safe).
class ReferenceElement final {
public:
  static const ReferenceElement &of(ElementType type);

  ElementType type() const { return _type; }
  int nodeCount() const { return _shape.nodeCount(); }

  /// Volume interpolation (Hex8 for C3D8I; its bubble modes are in IncompatibleModes).
  const ShapeFunctions &shape() const { return _shape; }
  const QuadratureRule &rule() const { return _rule; }
  /// The rule for mass matrices: full integration as ccx uses for implicit dynamics
  /// (hexahedra 3x3x3, tetrahedra exact to degree 5), since the reduced 2x2x2 rule of
  /// C3D20R leaves the mass matrix singular.
  const QuadratureRule &massRule() const { return _massRule; }
  /// N and dN/dxi at integration point q of rule().
  const ShapeValues &values(int q) const { return _values[q]; }
  const ShapeGradients &gradients(int q) const { return _gradients[q]; }

  int faceCount() const { return static_cast<int>(_faces.size()); }
  /// @param number CalculiX face number, 1..faceCount()
  const ElementFace &face(int number) const { return _faces[number - 1]; }
  /// Interpolation on a face, in the node order of ElementFace::nodes.
  const ShapeFunctions &faceShape() const { return _faceShape; }
  const QuadratureRule &faceRule() const { return _faceRule; }
  /// Face N and dN/du at point q of faceRule().
  const ShapeValues &faceValues(int q) const { return _faceValues[q]; }
  const ShapeGradients &faceGradients(int q) const { return _faceGradients[q]; }

  /// True for C3D8I.
  bool hasIncompatibleModes() const { return _type == ElementType::C3D8I; }

private:
  explicit ReferenceElement(ElementType type);

  ElementType _type;
  ShapeFunctions _shape;
  QuadratureRule _rule;
  QuadratureRule _massRule;
  std::vector<ShapeValues> _values;
  std::vector<ShapeGradients> _gradients;
  std::vector<ElementFace> _faces;
  ShapeFunctions _faceShape;
  QuadratureRule _faceRule;
  std::vector<ShapeValues> _faceValues;
  std::vector<ShapeGradients> _faceGradients;
};

} // namespace couplet::solid::element

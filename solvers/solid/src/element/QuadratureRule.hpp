// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include <vector>

namespace couplet::solid::element {

/// A quadrature rule on a reference cell (see ShapeFunctions for the cells): points in
/// natural coordinates (third component 0 on faces) and weights that sum to the cell's
/// measure (8 for the hexahedron, 4 for the quadrilateral, 1/6 for the tetrahedron, 1/2 for
/// the triangle). The points are ordered as in ccx (first coordinate fastest for the
/// Gauss-Legendre products), so that integration-point output can be compared with ccx.
class QuadratureRule final {
public:
  /// n x n x n Gauss-Legendre points on [-1,1]^3, n in 1..4; exact for polynomials of
  /// degree 2n-1 in each coordinate.
  static QuadratureRule hexahedron(int n);
  /// n x n Gauss-Legendre points on [-1,1]^2, n in 1..3.
  static QuadratureRule quadrilateral(int n);
  /// n^3 points on the unit tetrahedron: Gauss-Legendre in the cube mapped by the Duffy
  /// collapse, exact for total degree 2n - 3 (n = 4: degree 5, as the 15-point rule ccx
  /// uses for tetrahedral mass matrices), n in 1..4.
  static QuadratureRule collapsedTetrahedron(int n);
  /// 1 point (centroid, exact for degree 1) or 4 points (exact for degree 2) on the unit
  /// tetrahedron.
  static QuadratureRule tetrahedron(int points);
  /// 1 point (centroid, degree 1) or 3 points at (1/6,1/6), (2/3,1/6), (1/6,2/3) (degree 2)
  /// on the unit triangle.
  static QuadratureRule triangle(int points);

  int size() const { return static_cast<int>(_weights.size()); }
  const Eigen::Vector3d &point(int q) const { return _points[q]; }
  double weight(int q) const { return _weights[q]; }
  /// Total polynomial degree integrated exactly (for a tensor rule: the degree in each
  /// coordinate separately).
  int degree() const { return _degree; }

private:
  QuadratureRule() = default;
  void add(double x, double y, double z, double w);

  std::vector<Eigen::Vector3d> _points;
  std::vector<double> _weights;
  int _degree = 0;
};

} // namespace couplet::solid::element

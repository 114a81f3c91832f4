// SPDX-License-Identifier: LGPL-3.0-or-later
// Quadrature: the rule of each element type as in ccx, exactness for monomials up to the
// stated degree (and not beyond, so the stated degree is the true one), and exact volumes
// of distorted elements.
#include "ElementTestSupport.hpp"

#include "element/ElementGeometry.hpp"
#include "element/QuadratureRule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace couplet::solid::element {
namespace {

using testing::affineNodes;
using testing::allElementTypes;
using testing::distortionMatrix;

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

// Exact integral of xi^a eta^b zeta^c over the reference cell.
double exactMonomial(CellType cell, int a, int b, int c)
{
  auto line = [](int p) { return p % 2 == 1 ? 0.0 : 2.0 / (p + 1); };
  switch (cell) {
  case CellType::Hex8: return line(a) * line(b) * line(c);
  case CellType::Quad4: return line(a) * line(b);
  case CellType::Tet4: return factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3);
  case CellType::Tri3: return factorial(a) * factorial(b) / factorial(a + b + 2);
  default: return NAN;
  }
}

double integrateMonomial(const QuadratureRule &rule, int a, int b, int c)
{
  double sum = 0.0;
  for (int q = 0; q < rule.size(); ++q) {
    const Eigen::Vector3d &x = rule.point(q);
    sum += rule.weight(q) * std::pow(x(0), a) * std::pow(x(1), b) * std::pow(x(2), c);
  }
  return sum;
}

struct RuleCase {
  const char *name;
  std::function<QuadratureRule()> make;
  CellType cell; // Hex8/Quad4/Tet4/Tri3: selects the domain
  int points;
  int degree;
};

class QuadratureRuleTest : public ::testing::TestWithParam<RuleCase> {};

TEST_P(QuadratureRuleTest, ExactUpToDegreeAndNotBeyond)
{
  const RuleCase &rc = GetParam();
  const QuadratureRule rule = rc.make();
  ASSERT_EQ(rule.size(), rc.points);
  ASSERT_EQ(rule.degree(), rc.degree);
  const bool tensor = !isSimplex(rc.cell);
  const int dim = cellDimension(rc.cell);
  bool someInexactAbove = false;
  for (int a = 0; a <= rc.degree + 1; ++a)
    for (int b = 0; b <= (dim >= 2 ? rc.degree + 1 : 0); ++b)
      for (int c = 0; c <= (dim == 3 ? rc.degree + 1 : 0); ++c) {
        // Tensor rules are exact per coordinate, simplex rules in total degree.
        const bool within = tensor ? (a <= rc.degree && b <= rc.degree && c <= rc.degree)
                                   : (a + b + c <= rc.degree);
        const double error =
            std::abs(integrateMonomial(rule, a, b, c) - exactMonomial(rc.cell, a, b, c));
        if (within)
          EXPECT_LT(error, 1e-14) << "xi^" << a << " eta^" << b << " zeta^" << c;
        else if (a + b + c == rc.degree + 1 && error > 1e-6)
          someInexactAbove = true;
      }
  EXPECT_TRUE(someInexactAbove) << "the rule is exact beyond its stated degree";
}

INSTANTIATE_TEST_SUITE_P(
    Rules, QuadratureRuleTest,
    ::testing::Values(
        RuleCase{"Hex1", [] { return QuadratureRule::hexahedron(1); }, CellType::Hex8, 1, 1},
        RuleCase{"Hex2", [] { return QuadratureRule::hexahedron(2); }, CellType::Hex8, 8, 3},
        RuleCase{"Hex3", [] { return QuadratureRule::hexahedron(3); }, CellType::Hex8, 27, 5},
        RuleCase{"Quad2", [] { return QuadratureRule::quadrilateral(2); }, CellType::Quad4, 4, 3},
        RuleCase{"Quad3", [] { return QuadratureRule::quadrilateral(3); }, CellType::Quad4, 9, 5},
        RuleCase{"Tet1", [] { return QuadratureRule::tetrahedron(1); }, CellType::Tet4, 1, 1},
        RuleCase{"Tet4", [] { return QuadratureRule::tetrahedron(4); }, CellType::Tet4, 4, 2},
        RuleCase{"Hex4", [] { return QuadratureRule::hexahedron(4); }, CellType::Hex8, 64, 7},
        RuleCase{"TetCollapsed3", [] { return QuadratureRule::collapsedTetrahedron(3); },
                 CellType::Tet4, 27, 3},
        RuleCase{"TetCollapsed4", [] { return QuadratureRule::collapsedTetrahedron(4); },
                 CellType::Tet4, 64, 5},
        RuleCase{"Tri1", [] { return QuadratureRule::triangle(1); }, CellType::Tri3, 1, 1},
        RuleCase{"Tri3", [] { return QuadratureRule::triangle(3); }, CellType::Tri3, 3, 2}),
    [](const auto &info) { return std::string(info.param.name); });

TEST(QuadratureRule, PointOrderAsInCcx)
{
  // ccx: first coordinate fastest.
  const QuadratureRule rule = QuadratureRule::hexahedron(2);
  const double a = 1.0 / std::sqrt(3.0);
  EXPECT_LT((rule.point(0) - Eigen::Vector3d(-a, -a, -a)).norm(), 1e-15);
  EXPECT_LT((rule.point(1) - Eigen::Vector3d(a, -a, -a)).norm(), 1e-15);
  EXPECT_LT((rule.point(2) - Eigen::Vector3d(-a, a, -a)).norm(), 1e-15);
  EXPECT_LT((rule.point(4) - Eigen::Vector3d(-a, -a, a)).norm(), 1e-15);
}

TEST(ReferenceElement, IntegrationSchemesOfCcx)
{
  struct Expected {
    ElementType type;
    int volumePoints;
    int facePoints;
  };
  for (const Expected &e :
       {Expected{ElementType::C3D4, 1, 1}, Expected{ElementType::C3D10, 4, 3},
        Expected{ElementType::C3D8, 8, 4}, Expected{ElementType::C3D8I, 8, 4},
        Expected{ElementType::C3D20, 27, 9}, Expected{ElementType::C3D20R, 8, 4}}) {
    const ReferenceElement &ref = ReferenceElement::of(e.type);
    EXPECT_EQ(ref.rule().size(), e.volumePoints) << model::elementTypeName(e.type);
    EXPECT_EQ(ref.faceRule().size(), e.facePoints) << model::elementTypeName(e.type);
  }
}

double volume(const ReferenceElement &ref, const NodeCoordinates &X)
{
  double v = 0.0;
  PointGeometry g;
  for (int q = 0; q < ref.rule().size(); ++q) {
    ElementGeometry::evaluate({ref.type(), 1}, ref.gradients(q), X, ref.rule().point(q), g);
    v += ref.rule().weight(q) * g.detJ;
  }
  return v;
}

class ElementVolumeTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(ElementVolumeTest, AffineDistortedVolumeIsExact)
{
  const ReferenceElement &ref = ReferenceElement::of(GetParam());
  const Eigen::Matrix3d A = distortionMatrix();
  const NodeCoordinates X = affineNodes(ref.shape(), A, Eigen::Vector3d(3.0, -1.0, 2.0));
  const double referenceVolume = isSimplex(ref.shape().cell()) ? 1.0 / 6.0 : 8.0;
  EXPECT_NEAR(volume(ref, X), A.determinant() * referenceVolume, 1e-13);
}

class BrickVolumeTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(BrickVolumeTest, TrilinearDistortedVolumeIsExact)
{
  // A brick with straight edges but non-planar faces: det J is of degree 2 in each
  // coordinate, which every brick rule (2x2x2 and up) integrates exactly, so the element
  // rule agrees with a 3x3x3 rule.
  const ReferenceElement &ref = ReferenceElement::of(GetParam());
  NodeCoordinates X = testing::referenceNodes(ref.shape());
  const Eigen::Vector3d corner7(1.4, 1.2, 1.3), corner5(-1.1, -0.8, 1.2);
  X.row(6) = corner7.transpose();
  X.row(4) = corner5.transpose();
  // Quadratic nodes stay at the middle of their (moved) edges.
  const ShapeFunctions hex8(CellType::Hex8);
  for (int a = 8; a < X.rows(); ++a) {
    ShapeValues N;
    hex8.values(ref.shape().nodeCoordinates(a), N);
    X.row(a) = N.transpose() * X.topRows(8);
  }
  const QuadratureRule fine = QuadratureRule::hexahedron(3);
  double exact = 0.0;
  PointGeometry g;
  for (int q = 0; q < fine.size(); ++q) {
    ShapeGradients dN;
    ref.shape().gradients(fine.point(q), dN);
    ElementGeometry::evaluate({ref.type(), 1}, dN, X, fine.point(q), g);
    exact += fine.weight(q) * g.detJ;
  }
  EXPECT_NEAR(volume(ref, X), exact, 1e-13);
  EXPECT_GT(std::abs(exact - 8.0), 0.1);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, ElementVolumeTest, ::testing::ValuesIn(allElementTypes),
                         [](const auto &info) {
                           return std::string(model::elementTypeName(info.param));
                         });
INSTANTIATE_TEST_SUITE_P(Bricks, BrickVolumeTest, ::testing::ValuesIn(testing::brickElementTypes),
                         [](const auto &info) {
                           return std::string(model::elementTypeName(info.param));
                         });

} // namespace
} // namespace couplet::solid::element

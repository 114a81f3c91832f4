// SPDX-License-Identifier: LGPL-3.0-or-later
// Element stresses and strains (fe::ElementStress) and their nodal averages
// (output::NodalStress): the extrapolation matrices against ccx's tabulated ones, patch
// tests on distorted elements and meshes, the total-Lagrangian measures against closed
// forms (uniaxial stretch, rigid rotation, rotated stretch), and C3D8I's modes.
#include "ElementTestSupport.hpp"
#include "StaticRun.hpp"
#include "StaticTestSupport.hpp"

#include "fe/ElementStress.hpp"
#include "fe/LinearElasticMaterial.hpp"
#include "inp/InpReader.hpp"
#include "model/ModelBuilder.hpp"
#include "output/NodalStress.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <string>

namespace couplet::solid::fe {
namespace {

using element::ElementType;
using element::NodeCoordinates;
using Row6 = Eigen::Matrix<double, 1, 6>;

constexpr double kE = 1000.0;
constexpr double kNu = 0.3;

const Matrix6d &elasticity()
{
  static const LinearElasticMaterial material(kE, kNu);
  return material.elasticity();
}

/// The 6 tensor components of a symmetric 3x3 matrix (xx, yy, zz, xy, yz, xz).
Row6 components(const Eigen::Matrix3d &t)
{
  Row6 v;
  v << t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(0, 2);
  return v;
}

/// sigma = D eps for the small strain of the displacement gradient H.
Row6 smallStrainStress(const Eigen::Matrix3d &H)
{
  const Eigen::Matrix3d e = 0.5 * (H + H.transpose());
  Eigen::Matrix<double, 6, 1> v;
  v << e(0, 0), e(1, 1), e(2, 2), 2 * e(0, 1), 2 * e(1, 2), 2 * e(0, 2);
  return (elasticity() * v).transpose();
}

/// An affinely mapped element with every node (mid-side ones too) moved a little: its
/// edges are curved, yet a linear displacement field stays in the element space.
NodeCoordinates distortedNodes(ElementType type)
{
  const element::ShapeFunctions &shape = element::ReferenceElement::of(type).shape();
  NodeCoordinates X = element::testing::affineNodes(shape, element::testing::distortionMatrix(),
                                                    Eigen::Vector3d(0.5, -1.0, 2.0));
  for (int a = 0; a < X.rows(); ++a) {
    for (int c = 0; c < 3; ++c) {
      X(a, c) += 0.04 * std::sin(1.7 * a + 2.3 * c + 0.4);
    }
  }
  return X;
}

/// u_a = H X_a + c for every node.
Eigen::VectorXd linearField(const NodeCoordinates &X, const Eigen::Matrix3d &H)
{
  Eigen::VectorXd u(3 * X.rows());
  for (Eigen::Index a = 0; a < X.rows(); ++a) {
    u.segment<3>(3 * a) = H * X.row(a).transpose() + Eigen::Vector3d(0.01, -0.02, 0.03);
  }
  return u;
}

Eigen::Matrix3d sampleGradient()
{
  Eigen::Matrix3d H;
  H << 1.0e-3, 2.0e-4, -3.0e-4, //
      -1.0e-4, -5.0e-4, 4.0e-4, //
      2.5e-4, 1.5e-4, 7.0e-4;
  return H;
}

// 1. The extrapolation reproduces ccx's tabulated matrices (extrapolate.f: a8 for the
// 2x2x2 bricks, a4 for C3D10, a27 for C3D20), printed there to 4-5 digits.
TEST(Extrapolation, MatchesCcxTables)
{
  const ExtrapolationMatrix &a8 = ElementStress::extrapolation(ElementType::C3D8);
  ASSERT_EQ(a8.rows(), 8);
  ASSERT_EQ(a8.cols(), 8);
  // Node 1 from the point nearest to it (point 1), its neighbours along one, two and
  // three coordinates: (1 + sqrt 3)^3 / 8, ... (ccx: 2.549, -.683, .183, -.04904).
  EXPECT_NEAR(a8(0, 0), 2.549038, 1e-6);
  EXPECT_NEAR(a8(0, 1), -0.683013, 1e-6);
  EXPECT_NEAR(a8(0, 3), 0.183013, 1e-6);
  EXPECT_NEAR(a8(0, 7), -0.049038, 1e-6);
  const ExtrapolationMatrix &a4 = ElementStress::extrapolation(ElementType::C3D10);
  ASSERT_EQ(a4.rows(), 10);
  EXPECT_NEAR(a4(0, 0), 1.92705, 1e-5);
  EXPECT_NEAR(a4(0, 1), -0.30902, 1e-5);
  const ExtrapolationMatrix &a27 = ElementStress::extrapolation(ElementType::C3D20);
  ASSERT_EQ(a27.rows(), 20);
  ASSERT_EQ(a27.cols(), 27);
  EXPECT_NEAR(a27(0, 0), 2.37499, 1e-5);
  EXPECT_NEAR(a27(1, 0), -0.12559, 1e-5);
  EXPECT_NEAR(a27(8, 0), 0.32628, 1e-5);
  EXPECT_NEAR(a27(6, 0), 0.11575, 1e-5);
}

TEST(Extrapolation, MidEdgeNodesAreTheMeanOfTheirCorners)
{
  // C3D20R node 9 lies on edge 1-2, node 17 on edge 1-5; C3D10 node 5 on edge 1-2.
  const ExtrapolationMatrix &r = ElementStress::extrapolation(ElementType::C3D20R);
  EXPECT_LT((r.row(8) - 0.5 * (r.row(0) + r.row(1))).norm(), 1e-14);
  EXPECT_LT((r.row(16) - 0.5 * (r.row(0) + r.row(4))).norm(), 1e-14);
  const ExtrapolationMatrix &t = ElementStress::extrapolation(ElementType::C3D10);
  EXPECT_LT((t.row(4) - 0.5 * (t.row(0) + t.row(1))).norm(), 1e-14);
}

class ElementStressTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(ElementStressTest, ConstantsAreReproducedAtTheNodes)
{
  const ExtrapolationMatrix &E = ElementStress::extrapolation(GetParam());
  EXPECT_LT((E.rowwise().sum() - Eigen::VectorXd::Ones(E.rows())).norm(), 1e-12);
}

// 2. Patch test on one distorted element: u = H X + c gives the uniform small-strain
// stress D eps(H) at every integration point and, after extrapolation, every node.
TEST_P(ElementStressTest, UniformStrainIsExactAtPointsAndNodes)
{
  const NodeCoordinates X = distortedNodes(GetParam());
  const Eigen::Matrix3d H = sampleGradient();
  const StressStrain r =
      ElementStress::compute({GetParam(), 7}, X, linearField(X, H), elasticity(), false);
  const Row6 sigma = smallStrainStress(H);
  const Row6 eps = components(0.5 * (H + H.transpose()));
  ASSERT_EQ(r.stress.rows(), element::ReferenceElement::of(GetParam()).rule().size());
  for (Eigen::Index q = 0; q < r.stress.rows(); ++q) {
    EXPECT_LT((r.stress.row(q) - sigma).norm(), 1e-12 * sigma.norm()) << "point " << q + 1;
    EXPECT_LT((r.strain.row(q) - eps).norm(), 1e-12 * eps.norm()) << "point " << q + 1;
  }
  const NodeTensors nodal = ElementStress::toNodes(GetParam(), r.stress);
  for (Eigen::Index a = 0; a < nodal.rows(); ++a) {
    EXPECT_LT((nodal.row(a) - sigma).norm(), 1e-11 * sigma.norm()) << "node " << a + 1;
  }
}

// 3. Uniaxial stretch F = diag(l1, l2, l2) with S_yy = S_zz = 0 (E_22 = -nu E_11 for
// St. Venant-Kirchhoff): S_11 = E E_11 and Cauchy sigma_11 = l1 S_11 / l2^2, all other
// components 0. For l1 = 1.2 (nu = 0.3): sigma_11 = 1.2 * 220 / 0.868 = 304.147; ccx 2.20
// prints 304.135 for this case (its C3D8 extrapolation rows sum to 0.99996).
TEST_P(ElementStressTest, UniaxialStretchGivesTheClosedFormCauchyStress)
{
  const double l1 = 1.2;
  const double E11 = 0.5 * (l1 * l1 - 1.0);
  const double E22 = -kNu * E11;
  const double l2 = std::sqrt(1.0 + 2.0 * E22);
  const Eigen::Matrix3d F = Eigen::Vector3d(l1, l2, l2).asDiagonal();
  const NodeCoordinates X = distortedNodes(GetParam());
  const StressStrain r = ElementStress::compute({GetParam(), 7}, X,
                                                linearField(X, F - Eigen::Matrix3d::Identity()),
                                                elasticity(), true);
  const double sigma11 = l1 * kE * E11 / (l2 * l2);
  EXPECT_NEAR(sigma11, 304.147, 1e-3);
  for (Eigen::Index q = 0; q < r.stress.rows(); ++q) {
    EXPECT_NEAR(r.stress(q, 0), sigma11, 1e-10 * sigma11);
    for (int c = 1; c < 6; ++c) {
      EXPECT_NEAR(r.stress(q, c), 0.0, 1e-10 * sigma11) << "component " << c;
    }
    EXPECT_NEAR(r.strain(q, 0), E11, 1e-14);
    EXPECT_NEAR(r.strain(q, 1), E22, 1e-14);
    EXPECT_NEAR(r.strain(q, 2), E22, 1e-14);
  }
}

// 4. A rigid rotation is stress-free with the nonlinear measure; the small-strain one
// sees a spurious stress (why NLGEOM output must use the nonlinear measure).
TEST_P(ElementStressTest, RigidRotationIsStressFreeWithTheNonlinearMeasure)
{
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.6, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const NodeCoordinates X = distortedNodes(GetParam());
  const Eigen::VectorXd u = linearField(X, R - Eigen::Matrix3d::Identity());
  const StressStrain nonlinear = ElementStress::compute({GetParam(), 7}, X, u, elasticity(), true);
  const StressStrain linear = ElementStress::compute({GetParam(), 7}, X, u, elasticity(), false);
  EXPECT_LT(nonlinear.stress.cwiseAbs().maxCoeff(), 1e-11 * kE);
  EXPECT_LT(nonlinear.strain.cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_GT(linear.stress.cwiseAbs().maxCoeff(), 0.1 * kE);
}

// 5. Objectivity: stretching, then rotating, rotates the Cauchy stress: sigma(R U) =
// R sigma(U) R^T.
TEST_P(ElementStressTest, RotatedStretchRotatesTheCauchyStress)
{
  Eigen::Matrix3d U;
  U << 1.1, 0.05, 0.02, //
      0.05, 0.95, -0.03, //
      0.02, -0.03, 1.04;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.3, -1.0, 0.8).normalized()).toRotationMatrix();
  const NodeCoordinates X = distortedNodes(GetParam());
  auto cauchy = [&](const Eigen::Matrix3d &F) {
    return ElementStress::compute({GetParam(), 7}, X, linearField(X, F - Eigen::Matrix3d::Identity()),
                                  elasticity(), true)
        .stress.row(0)
        .eval();
  };
  const Row6 s = cauchy(U);
  Eigen::Matrix3d S;
  S << s(0), s(3), s(5), s(3), s(1), s(4), s(5), s(4), s(2);
  const Row6 expected = components(R * S * R.transpose());
  EXPECT_LT((cauchy(R * U) - expected).norm(), 1e-10 * expected.norm());
}

INSTANTIATE_TEST_SUITE_P(Elements, ElementStressTest,
                         ::testing::ValuesIn(element::testing::allElementTypes),
                         [](const auto &info) { return model::elementTypeName(info.param); });

// 6. C3D8I: the nodal values of pure bending, u = (-k x y, k (x^2 + nu (y^2 - z^2)) / 2,
// nu k y z), on a rectangular brick. The condensed modes recover the quadratic part, so
// sigma_xx = -E k y exactly and no shear; C3D8 (no modes) shows the spurious shear of
// shear locking with the same nodal values.
TEST(IncompatibleModes, PureBendingIsExactWithTheModes)
{
  const double k = 1.0e-3;
  const element::ShapeFunctions hex(element::CellType::Hex8);
  NodeCoordinates X(8, 3);
  Eigen::VectorXd u(24);
  for (int a = 0; a < 8; ++a) {
    const Eigen::Vector3d p = hex.nodeCoordinates(a).cwiseProduct(Eigen::Vector3d(2.0, 0.5, 0.4));
    X.row(a) = p.transpose();
    const double x = p(0), y = p(1), z = p(2);
    u.segment<3>(3 * a) << -k * x * y, 0.5 * k * (x * x + kNu * (y * y - z * z)), kNu * k * y * z;
  }
  const StressStrain c3d8i = ElementStress::compute({ElementType::C3D8I, 1}, X, u, elasticity(), false);
  const StressStrain c3d8 = ElementStress::compute({ElementType::C3D8, 1}, X, u, elasticity(), false);
  const element::ReferenceElement &ref = element::ReferenceElement::of(ElementType::C3D8I);
  double spurious = 0.0;
  for (int q = 0; q < ref.rule().size(); ++q) {
    const double y = 0.5 * ref.rule().point(q)(1);
    EXPECT_NEAR(c3d8i.stress(q, 0), -kE * k * y, 1e-12);
    for (int c = 1; c < 6; ++c) {
      EXPECT_NEAR(c3d8i.stress(q, c), 0.0, 1e-12) << "point " << q + 1 << " component " << c;
    }
    spurious = std::max(spurious, std::abs(c3d8.stress(q, 3)));
  }
  EXPECT_GT(spurious, 0.1 * kE * k);
}

TEST(VonMises, UniaxialAndPureShear)
{
  Row6 s;
  s << 5.0, 0, 0, 0, 0, 0;
  EXPECT_DOUBLE_EQ(ElementStress::vonMises(s), 5.0);
  s << 1.0, 1.0, 1.0, 0, 0, 0; // hydrostatic
  EXPECT_NEAR(ElementStress::vonMises(s), 0.0, 1e-15);
  s << 0, 0, 0, 0, 2.0, 0;
  EXPECT_DOUBLE_EQ(ElementStress::vonMises(s), std::sqrt(3.0) * 2.0);
}

// 7. Whole models (output::NodalStress): distorted 2x2x2 box meshes.
model::Model boxModel(const testing::BoxMesh &mesh, const std::string &extra)
{
  std::ostringstream s;
  s << "*HEADING\nnodal stress test\n" << mesh.deck() << "*MATERIAL, NAME=M\n*ELASTIC\n" << kE
    << ", " << kNu << "\n*SOLID SECTION, ELSET=EALL, MATERIAL=M\n" << extra;
  return model::ModelBuilder::build(inp::InpReader::readString(s.str(), "test.inp"));
}

class NodalStressTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(NodalStressTest, UniformStrainIsExactAtEveryNode)
{
  const testing::BoxMesh mesh(GetParam(), {2, 2, 2}, {1.0, 1.0, 1.0}, 0.1);
  const model::Model model = boxModel(mesh, "*STEP\n*STATIC\n*END STEP\n");
  const Eigen::Matrix3d H = sampleGradient();
  Eigen::VectorXd u(3 * static_cast<Eigen::Index>(model.nodes.size()));
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const auto &x = model.nodes[i].x;
    u.segment<3>(3 * static_cast<Eigen::Index>(i)) = H * Eigen::Vector3d(x[0], x[1], x[2]);
  }
  const output::NodalStress r = output::NodalStress::compute(model, u, false);
  const Row6 sigma = smallStrainStress(H);
  for (Eigen::Index i = 0; i < r.stress.rows(); ++i) {
    EXPECT_LT((r.stress.row(i) - sigma).norm(), 1e-11 * sigma.norm()) << "node " << model.nodes[i].id;
    EXPECT_NEAR(r.mises(i), ElementStress::vonMises(sigma), 1e-11 * sigma.norm());
  }
}

// Through the linear solver: uniaxial tension 1 on the distorted mesh (the patch test of
// LinearStaticTest) gives sigma_xx = 1 and nothing else at every node; C3D8I through its
// condensed modes.
TEST_P(NodalStressTest, SolvedUniaxialTensionPatch)
{
  const testing::BoxMesh mesh(GetParam(), {2, 2, 2}, {1.0, 1.0, 1.0}, 0.1);
  std::ostringstream deck;
  deck << "*BOUNDARY\n";
  auto fix = [&](int axis) {
    for (int n : mesh.nodesWhere([axis](const testing::Lattice &L) { return L[axis] == 0; })) {
      deck << n << ", " << axis + 1 << ", " << axis + 1 << "\n";
    }
  };
  fix(0);
  fix(1);
  fix(2);
  deck << "*STEP\n*STATIC\n*DLOAD\n";
  for (const auto &[e, f] : mesh.facesWhere([](const testing::Lattice &L) { return L[0] == 4; })) {
    deck << e << ", P" << f << ", -1.\n";
  }
  deck << "*END STEP\n";
  const model::Model model = boxModel(mesh, deck.str());
  const testing::StaticSolution sol = testing::StaticRun(model).solve(0);
  const output::NodalStress r = output::NodalStress::compute(model, sol.displacement, false);
  for (Eigen::Index i = 0; i < r.stress.rows(); ++i) {
    EXPECT_NEAR(r.stress(i, 0), 1.0, 1e-9) << "node " << model.nodes[i].id;
    for (int c = 1; c < 6; ++c) {
      EXPECT_NEAR(r.stress(i, c), 0.0, 1e-9) << "node " << model.nodes[i].id << " component " << c;
    }
    EXPECT_NEAR(r.strain(i, 0), 1.0 / kE, 1e-12);
    EXPECT_NEAR(r.strain(i, 1), -kNu / kE, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, NodalStressTest,
                         ::testing::ValuesIn(element::testing::allElementTypes),
                         [](const auto &info) { return model::elementTypeName(info.param); });

} // namespace
} // namespace couplet::solid::fe

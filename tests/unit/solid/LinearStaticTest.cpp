// SPDX-License-Identifier: LGPL-3.0-or-later
// Linear static analysis (modules fe, analysis) through the real input path: decks written as .inp
// text, read by InpReader and checked by ModelBuilder. Patch tests on distorted meshes,
// the rigid-body error, a cantilever against Timoshenko beam theory, consistent pressure
// loads and gravity.
#include "StaticRun.hpp"
#include "StaticTestSupport.hpp"

#include "inp/InpReader.hpp"
#include "model/ModelBuilder.hpp"
#include "util/SolidError.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

namespace couplet::solid::fe {
namespace {

using model::ElementType;
using testing::BoxMesh;
using testing::Lattice;
using testing::boundaryLines;
using testing::StaticRun;
using testing::StaticSolution;

constexpr double kE = 1000.0;
constexpr double kNu = 0.3;

/// Mesh, material (E, nu, density 2) and section; the caller adds boundaries and a step.
std::string meshAndMaterial(const BoxMesh &mesh)
{
  std::ostringstream s;
  s << "*HEADING\nlinear static test\n" << mesh.deck() << "*MATERIAL, NAME=M\n*ELASTIC\n"
    << kE << ", " << kNu << "\n*DENSITY\n2.\n*SOLID SECTION, ELSET=EALL, MATERIAL=M\n";
  return s.str();
}

model::Model build(const std::string &deck)
{
  return model::ModelBuilder::build(inp::InpReader::readString(deck, "test.inp"));
}

double component(const Eigen::VectorXd &v, const StaticRun &solver, int node, int c)
{
  return v(solver.dofs().dofOfNode(node, c));
}

// 1. Patch test: uniform tension sigma_xx = s on a distorted 2x2x2 mesh of the unit cube,
// held on three symmetry planes. The exact solution u = (s/E x, -nu s/E y, -nu s/E z) is
// in the element space, so every node must reproduce it to round-off.
class PatchTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(PatchTest, UniformTensionIsExact)
{
  const BoxMesh mesh(GetParam(), {2, 2, 2}, {1.0, 1.0, 1.0}, 0.1);
  const double s = 1.0;
  std::ostringstream deck;
  deck << meshAndMaterial(mesh) << "*BOUNDARY\n"
       << boundaryLines(mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; }), 1, 1)
       << boundaryLines(mesh.nodesWhere([](const Lattice &L) { return L[1] == 0; }), 2, 2)
       << boundaryLines(mesh.nodesWhere([](const Lattice &L) { return L[2] == 0; }), 3, 3)
       << "*STEP\n*STATIC\n*DLOAD\n";
  for (const auto &[e, f] : mesh.facesWhere([](const Lattice &L) { return L[0] == 4; })) {
    deck << e << ", P" << f << ", " << -s << "\n"; // negative pressure = tension
  }
  deck << "*END STEP\n";
  const model::Model model = build(deck.str());
  const StaticRun solver(model);
  const StaticSolution sol = solver.solve(0);

  double reactionX = 0.0;
  for (const auto &[id, L] : mesh.nodes()) {
    const auto X = mesh.position(L);
    const double exact[3] = {s / kE * X[0], -kNu * s / kE * X[1], -kNu * s / kE * X[2]};
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(component(sol.displacement, solver, id, c), exact[c], 1e-10)
          << "node " << id << " component " << c;
    }
    reactionX += component(sol.reaction, solver, id, 0);
  }
  EXPECT_NEAR(reactionX, -s * 1.0, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Elements, PatchTest,
                         ::testing::Values(ElementType::C3D8, ElementType::C3D8I,
                                           ElementType::C3D20, ElementType::C3D20R,
                                           ElementType::C3D4, ElementType::C3D10),
                         [](const auto &info) { return model::elementTypeName(info.param); });

// 2. Without *BOUNDARY the stiffness matrix is singular; the message says how to fix it.
TEST(LinearStatic, RigidBodyMotionIsAnError)
{
  const BoxMesh mesh(ElementType::C3D8, {1, 1, 1}, {1.0, 1.0, 1.0});
  const model::Model model =
      build(meshAndMaterial(mesh) + "*STEP\n*STATIC\n*CLOAD\n7, 3, 1.\n*END STEP\n");
  const StaticRun solver(model);
  try {
    solver.solve(0);
    FAIL() << "expected a SolidError";
  } catch (const SolidError &e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.inp:"), std::string::npos) << m;
    EXPECT_NE(m.find("singular"), std::string::npos) << m;
    EXPECT_NE(m.find("rigid-body"), std::string::npos) << m;
    EXPECT_NE(m.find("*BOUNDARY"), std::string::npos) << m;
  }
}

// A model held in x only still has rigid-body modes in y and z.
TEST(LinearStatic, PartialSupportIsAnError)
{
  const BoxMesh mesh(ElementType::C3D10, {1, 1, 1}, {1.0, 1.0, 1.0});
  const model::Model model = build(
      meshAndMaterial(mesh) + "*BOUNDARY\n" +
      boundaryLines(mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; }), 1, 1) +
      "*STEP\n*STATIC\n*END STEP\n");
  EXPECT_THROW(StaticRun(model).solve(0), SolidError);
}

// 3. Cantilever 10 x 1 x 1, tip shear P (uniform traction, consistent nodal forces).
// Timoshenko: w = P L^3 / (3 E I) + P L / (kappa G A), kappa of the square section
// 10 (1 + nu) / (12 + 11 nu) (Cowper 1966).
struct CantileverResult {
  double tipDeflection = 0.0;
  double timoshenko = 0.0;
  double reactionZ = 0.0;
  double error() const { return std::abs(tipDeflection / timoshenko - 1.0); }
};

CantileverResult cantilever(ElementType type, const Lattice &cells)
{
  const double L = 10.0, h = 1.0, P = 1.0;
  const BoxMesh mesh(type, cells, {L, h, h});
  const bool quadratic = model::nodesPerElement(type) == 20;
  const int tip = 2 * cells[0];
  std::ostringstream deck;
  deck.precision(17);
  // The Timoshenko clamp: the root section stays plane and normal to the axis (u_x = 0),
  // free to contract (Poisson) and to shear; u_z = 0 on the root's horizontal centre line
  // and u_y = 0 at its centre remove the remaining rigid-body motion.
  deck << meshAndMaterial(mesh) << "*BOUNDARY\n"
       << boundaryLines(mesh.nodesWhere([](const Lattice &X) { return X[0] == 0; }), 1, 1)
       << boundaryLines(mesh.nodesWhere([&](const Lattice &X) {
            return X[0] == 0 && X[2] == cells[2];
          }), 3, 3)
       << boundaryLines({mesh.nodeId({0, cells[1], cells[2]})}, 2, 2)
       << "*STEP\n*STATIC\n*CLOAD\n";
  // Consistent nodal forces of a uniform traction on each tip face: Quad8 corners -1/12
  // and mid-edge nodes +1/3 of the face force, Quad4 corners 1/4.
  const double faceForce = -P / (cells[1] * cells[2]);
  std::map<int, double> forces;
  for (int j = 0; j < 2 * cells[1]; j += 2) {
    for (int k = 0; k < 2 * cells[2]; k += 2) {
      for (int a = 0; a <= 2; ++a) {
        for (int b = 0; b <= 2; ++b) {
          const bool corner = a != 1 && b != 1;
          const double share = quadratic ? (corner ? -1.0 / 12.0 : 1.0 / 3.0) : 0.25;
          if ((a == 1 && b == 1) || (!quadratic && !corner)) {
            continue;
          }
          forces[mesh.nodeId({tip, j + a, k + b})] += share * faceForce;
        }
      }
    }
  }
  for (const auto &[node, f] : forces) {
    deck << node << ", 3, " << f << "\n";
  }
  deck << "*END STEP\n";
  const model::Model model = build(deck.str());
  const StaticRun solver(model);
  const StaticSolution sol = solver.solve(0);

  const double I = h * h * h * h / 12.0, A = h * h;
  const double G = kE / (2.0 * (1.0 + kNu));
  const double kappa = 10.0 * (1.0 + kNu) / (12.0 + 11.0 * kNu);
  CantileverResult r;
  r.timoshenko = -(P * L * L * L / (3.0 * kE * I) + P * L / (kappa * G * A));
  r.tipDeflection =
      component(sol.displacement, solver, mesh.nodeId({tip, cells[1], cells[2]}), 2);
  for (const auto &[id, X] : mesh.nodes()) {
    r.reactionZ += component(sol.reaction, solver, id, 2);
  }
  std::printf("cantilever %s %dx%dx%d: tip deflection %.6g, Timoshenko %.6g, "
              "relative error %.3e\n",
              model::elementTypeName(type).c_str(), cells[0], cells[1], cells[2],
              r.tipDeflection, r.timoshenko, r.error());
  return r;
}

TEST(LinearStatic, CantileverMatchesBeamTheory)
{
  // Converged: refining from 20x2x2 to 40x4x4 changes the tip deflection by < 0.1 %.
  const CantileverResult r = cantilever(ElementType::C3D20R, {20, 2, 2});
  const CantileverResult fine = cantilever(ElementType::C3D20R, {40, 4, 4});
  RecordProperty("relative_error", std::to_string(fine.error()));
  EXPECT_LT(std::abs(fine.tipDeflection / r.tipDeflection - 1.0), 1e-3);
  EXPECT_LT(r.error(), 5e-3);
  EXPECT_LT(fine.error(), 5e-3);
  EXPECT_NEAR(r.reactionZ, 1.0, 1e-9);
  EXPECT_NEAR(fine.reactionZ, 1.0, 1e-9);
}

// The incompatible modes are really used: with two elements through the thickness C3D8
// locks in bending, C3D8I does not.
TEST(LinearStatic, IncompatibleModesRemoveShearLocking)
{
  const CantileverResult full = cantilever(ElementType::C3D8, {10, 2, 2});
  const CantileverResult modes = cantilever(ElementType::C3D8I, {10, 2, 2});
  EXPECT_GT(full.error(), 0.1);
  EXPECT_LT(modes.error(), 0.05);
}

// 4. A pressure on one face of a unit cube with every node fixed: the reactions are minus
// the consistent nodal forces, known in closed form for the bilinear and serendipity face.
class PressureTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(PressureTest, ReactionsAreEquivalentNodalForces)
{
  const BoxMesh mesh(GetParam(), {1, 1, 1}, {1.0, 1.0, 1.0});
  const double p = 2.5;
  std::ostringstream deck;
  deck << meshAndMaterial(mesh) << "*BOUNDARY\nNALL, 1, 3\n*STEP\n*STATIC\n*DLOAD\n";
  for (const auto &[e, f] : mesh.facesWhere([](const Lattice &L) { return L[2] == 2; })) {
    deck << e << ", P" << f << ", " << p << "\n";
  }
  deck << "*END STEP\n";
  const model::Model model = build(deck.str());
  const StaticRun solver(model);
  const StaticSolution sol = solver.solve(0);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto &[id, L] : mesh.nodes()) {
    Eigen::Vector3d r;
    for (int c = 0; c < 3; ++c) {
      r(c) = component(sol.reaction, solver, id, c);
    }
    total += r;
    EXPECT_NEAR(r(0), 0.0, 1e-12);
    EXPECT_NEAR(r(1), 0.0, 1e-12);
    if (L[2] != 2) {
      EXPECT_NEAR(r(2), 0.0, 1e-12) << "node " << id;
      continue;
    }
    const bool corner = L[0] % 2 == 0 && L[1] % 2 == 0;
    // The pressure pushes the top face down (-z); the supports push back up.
    if (GetParam() == ElementType::C3D8) {
      EXPECT_NEAR(r(2), p / 4.0, 1e-12);
    } else if (GetParam() == ElementType::C3D20) {
      EXPECT_NEAR(r(2), corner ? -p / 12.0 : p / 3.0, 1e-12) << "node " << id;
    }
  }
  EXPECT_NEAR(total(2), p * 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Elements, PressureTest,
                         ::testing::Values(ElementType::C3D8, ElementType::C3D20,
                                           ElementType::C3D4, ElementType::C3D10),
                         [](const auto &info) { return model::elementTypeName(info.param); });

// 5. GRAV: the supports carry the weight rho V g of a distorted unit cube.
class GravityTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(GravityTest, TotalForceIsWeight)
{
  const BoxMesh mesh(GetParam(), {2, 2, 2}, {1.0, 1.0, 1.0}, 0.1);
  const model::Model model = build(meshAndMaterial(mesh) +
                                   "*BOUNDARY\nNALL, 1, 3\n*STEP\n*STATIC\n*DLOAD\n"
                                   "EALL, GRAV, 9.81, 0., 0., -2.\n*END STEP\n");
  const StaticRun solver(model);
  const StaticSolution sol = solver.solve(0);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto &[id, L] : mesh.nodes()) {
    for (int c = 0; c < 3; ++c) {
      total(c) += component(sol.reaction, solver, id, c);
    }
  }
  const double weight = 2.0 * 1.0 * 9.81; // density * volume * g
  EXPECT_NEAR(total(0), 0.0, 1e-12);
  EXPECT_NEAR(total(1), 0.0, 1e-12);
  EXPECT_NEAR(total(2), weight, 1e-11);
}

INSTANTIATE_TEST_SUITE_P(Elements, GravityTest,
                         ::testing::Values(ElementType::C3D8, ElementType::C3D20,
                                           ElementType::C3D4, ElementType::C3D10),
                         [](const auto &info) { return model::elementTypeName(info.param); });

// Prescribed non-zero displacements (*BOUNDARY with a value) and carry-over between
// steps: step 1 stretches the cube by d in x; step 2 adds nothing, so it must give the
// same constant-strain state, and the reactions on the moved face sum to E d A.
TEST(LinearStatic, PrescribedDisplacementCarriesOverSteps)
{
  const BoxMesh mesh(ElementType::C3D10, {2, 2, 2}, {1.0, 1.0, 1.0}, 0.1);
  const double d = 1e-3;
  std::ostringstream deck;
  deck << meshAndMaterial(mesh) << "*BOUNDARY\n"
       << boundaryLines(mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; }), 1, 1)
       << boundaryLines(mesh.nodesWhere([](const Lattice &L) { return L[1] == 0; }), 2, 2)
       << boundaryLines(mesh.nodesWhere([](const Lattice &L) { return L[2] == 0; }), 3, 3)
       << "*STEP\n*STATIC\n*BOUNDARY\n";
  const std::vector<int> moved = mesh.nodesWhere([](const Lattice &L) { return L[0] == 4; });
  for (int n : moved) {
    deck << n << ", 1, 1, " << d << "\n";
  }
  deck << "*END STEP\n*STEP\n*STATIC\n*END STEP\n";
  const model::Model model = build(deck.str());
  const StaticRun solver(model);
  for (std::size_t step = 0; step < 2; ++step) {
    const StaticSolution sol = solver.solve(step);
    for (const auto &[id, L] : mesh.nodes()) {
      const auto X = mesh.position(L);
      EXPECT_NEAR(component(sol.displacement, solver, id, 0), d * X[0], 1e-12);
      EXPECT_NEAR(component(sol.displacement, solver, id, 1), -kNu * d * X[1], 1e-12);
      EXPECT_NEAR(component(sol.displacement, solver, id, 2), -kNu * d * X[2], 1e-12);
    }
    double force = 0.0;
    for (int n : moved) {
      force += component(sol.reaction, solver, n, 0);
    }
    EXPECT_NEAR(force, kE * d * 1.0, 1e-9);
  }
}

// A node that no element uses has no stiffness: the same error, naming the node.
TEST(LinearStatic, UnconnectedNodeIsAnError)
{
  const BoxMesh mesh(ElementType::C3D8, {1, 1, 1}, {1.0, 1.0, 1.0});
  std::string deck = meshAndMaterial(mesh);
  deck.insert(deck.find("*ELEMENT"), "1000, 5., 5., 5.\n");
  const model::Model model = build(deck + "*BOUNDARY\n" +
                                   boundaryLines(mesh.nodesWhere([](const Lattice &) {
                                     return true;
                                   }), 1, 3) +
                                   "*STEP\n*STATIC\n*END STEP\n");
  try {
    StaticRun(model).solve(0);
    FAIL() << "expected a SolidError";
  } catch (const SolidError &e) {
    EXPECT_NE(std::string(e.what()).find("node 1000"), std::string::npos) << e.what();
  }
}

// A step that does not exist is a clear error.
TEST(LinearStatic, MissingStepIsAnError)
{
  const BoxMesh mesh(ElementType::C3D8, {1, 1, 1}, {1.0, 1.0, 1.0});
  const model::Model model = build(meshAndMaterial(mesh));
  EXPECT_THROW(StaticRun(model).solve(0), SolidError);
}

} // namespace
} // namespace couplet::solid::fe

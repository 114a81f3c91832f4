// SPDX-License-Identifier: LGPL-3.0-or-later
// Modal analysis (analysis::FrequencyAnalysis) through the real input path: decks written
// as .inp text, read by InpReader and checked by ModelBuilder. A C3D20R cantilever against
// Timoshenko beam theory, axial modes of a clamped-free bar against the closed form (and
// one element against its exact discrete value), M- and K-orthogonality of the mode
// shapes, the six rigid-body modes of a free block, ccx's frequency range, the prestressed
// reference state, and the error cases.
#include "StaticRun.hpp"
#include "StaticTestSupport.hpp"

#include "analysis/FrequencyAnalysis.hpp"
#include "inp/InpReader.hpp"
#include "model/ModelBuilder.hpp"
#include "util/SolidError.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

namespace couplet::solid::analysis {
namespace {

using model::ElementType;
using testing::BoxMesh;
using testing::Lattice;
using testing::boundaryLines;

constexpr double kPi = 3.14159265358979323846;
constexpr double kE = 210.0e9; // steel, SI units
constexpr double kRho = 7850.0;

/// A model with its discretisation and the result of its first step (*FREQUENCY).
struct Modal {
  std::unique_ptr<model::Model> model; // StructuralSystem keeps a reference: stable address
  std::unique_ptr<StructuralSystem> system;
  fe::ActiveConditions conditions;
  FrequencyResult result;
  std::string progress;
};

std::string material(double nu, bool density = true)
{
  std::ostringstream s;
  s << "*MATERIAL, NAME=STEEL\n*ELASTIC\n"
    << kE << ", " << nu << "\n"
    << (density ? "*DENSITY\n7850.\n" : "") << "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n";
  return s.str();
}

std::unique_ptr<model::Model> build(const std::string &deck)
{
  return std::make_unique<model::Model>(
      model::ModelBuilder::build(inp::InpReader::readString(deck, "test.inp")));
}

/// Runs step @p step (0-based) of @p deck, a *FREQUENCY step, from the reference state
/// @p u0 (empty: zero), with @p kinematics.
Modal run(const std::string &deck, std::size_t step = 0, Eigen::VectorXd u0 = {},
          fe::Kinematics kinematics = fe::Kinematics::Linear)
{
  Modal m;
  m.model = build(deck);
  m.system = std::make_unique<StructuralSystem>(*m.model, kinematics);
  m.conditions = fe::ActiveConditions::of(*m.model, m.system->dofs(), step);
  if (u0.size() == 0) {
    u0 = Eigen::VectorXd::Zero(m.system->dofCount());
  }
  std::ostringstream progress;
  m.result = FrequencyAnalysis::run(*m.system, m.model->steps[step], m.conditions, u0, &progress);
  m.progress = progress.str();
  std::printf("%s", m.progress.c_str());
  return m;
}

/// The SolidError message of running @p deck, "" when it does not throw.
std::string errorOf(const std::string &deck)
{
  try {
    run(deck);
  } catch (const SolidError &e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string &text, const std::string &part)
{
  return text.find(part) != std::string::npos;
}

// 1. Cantilever L = 2 m, square section h = 0.05 m (L/h = 40), 20 x 2 x 2 C3D20R, with
// the clamp beam theory assumes (the root section stays plane and normal to the axis but
// may contract). Euler-Bernoulli: f_n = (beta_n L)^2 / (2 pi L^2) sqrt(E I / (rho A)),
// beta_1 L = 1.8751041, beta_2 L = 4.6940911; the square section gives each twice (y, z).
// Shear and rotary inertia (Timoshenko, first order): f_n / sqrt(1 + (beta_n r)^2 (1 +
// E / (kappa G))), r^2 = I / A, kappa = 10 (1 + nu) / (12 + 11 nu): -0.04 % and -0.23 %.
// Tolerance: 0.5 % against Timoshenko (the 3D solution is not exactly the beam-theory
// one; the mesh gives +0.1 %), 1 % against Euler-Bernoulli.
TEST(FrequencyAnalysis, CantileverBendingMatchesBeamTheory)
{
  const double L = 2.0, h = 0.05, nu = 0.3;
  const Lattice cells{20, 2, 2};
  const BoxMesh mesh(ElementType::C3D20R, cells, {L, h, h});
  const std::string deck =
      mesh.deck() + material(nu) + "*BOUNDARY\n" +
      boundaryLines(mesh.nodesWhere([](const Lattice &X) { return X[0] == 0; }), 1, 1) +
      boundaryLines(
          mesh.nodesWhere([&](const Lattice &X) { return X[0] == 0 && X[1] == cells[1]; }), 2, 2) +
      boundaryLines({mesh.nodeId({0, cells[1], cells[2]})}, 3, 3) +
      "*STEP\n*FREQUENCY\n6\n*END STEP\n";
  const Modal m = run(deck);
  ASSERT_EQ(m.result.frequenciesHz.size(), 6u);

  const double I = h * h * h * h / 12.0, A = h * h, G = kE / (2.0 * (1.0 + nu));
  const double kappa = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
  const double betaL[2] = {1.8751040687, 4.6940911330};
  for (int n = 0; n < 2; ++n) {
    const double eulerBernoulli =
        betaL[n] * betaL[n] / (2.0 * kPi * L * L) * std::sqrt(kE * I / (kRho * A));
    const double br = betaL[n] / L * std::sqrt(I / A);
    const double timoshenko = eulerBernoulli / std::sqrt(1.0 + br * br * (1.0 + kE / (kappa * G)));
    for (int pair = 0; pair < 2; ++pair) {
      const double f = m.result.frequenciesHz[static_cast<std::size_t>(2 * n + pair)];
      std::printf("bending mode %d: %.6g Hz, Timoshenko %.6g (%+.3f %%), Euler-Bernoulli %.6g\n",
                  n + 1, f, timoshenko, 100.0 * (f / timoshenko - 1.0), eulerBernoulli);
      EXPECT_NEAR(f / timoshenko, 1.0, 5e-3) << "bending mode " << n + 1;
      EXPECT_NEAR(f / eulerBernoulli, 1.0, 1e-2) << "bending mode " << n + 1;
    }
  }
  EXPECT_TRUE(contains(m.progress, "frequency: 6 modes of")) << m.progress;
  EXPECT_TRUE(contains(m.progress, "mode 1: ")) << m.progress;
}

// 2. Axial modes of a clamped-free bar, nu = 0 and the lateral dofs held everywhere, so
// that the motion is uniaxial: f_n = (2n - 1) / (4 L) sqrt(E / rho). Tolerances from the
// discretisation error with a consistent mass, (k h)^2 / 24 for linear and about
// (k h)^4 / 1440 for quadratic elements, at k = 5 pi / (2 L) (mode 3).
struct BarCase {
  ElementType type;
  Lattice cells;
  double tolerance;
};

/// The bar deck: length 1 m, section 0.1 m, u_x = 0 at x = 0, u_y = u_z = 0 everywhere.
std::string barDeck(const BoxMesh &mesh, const std::string &frequencyLine, double nu = 0.0)
{
  return mesh.deck() + material(nu) + "*BOUNDARY\n" +
         boundaryLines(mesh.nodesWhere([](const Lattice &X) { return X[0] == 0; }), 1, 1) +
         boundaryLines(mesh.nodesWhere([](const Lattice &) { return true; }), 2, 3) +
         "*STEP\n*FREQUENCY\n" + frequencyLine + "\n*END STEP\n";
}

double barFrequency(int n, double L)
{
  return (2.0 * n - 1.0) / (4.0 * L) * std::sqrt(kE / kRho);
}

class AxialBarTest : public ::testing::TestWithParam<BarCase> {};

TEST_P(AxialBarTest, ModesMatchTheClosedForm)
{
  const BarCase &c = GetParam();
  const BoxMesh mesh(c.type, c.cells, {1.0, 0.1, 0.1});
  const Modal m = run(barDeck(mesh, "3"));
  ASSERT_EQ(m.result.frequenciesHz.size(), 3u);
  for (int n = 1; n <= 3; ++n) {
    const double f = m.result.frequenciesHz[static_cast<std::size_t>(n - 1)];
    EXPECT_NEAR(f / barFrequency(n, 1.0), 1.0, c.tolerance) << "axial mode " << n;
    EXPECT_EQ(m.result.modeNumbers[static_cast<std::size_t>(n - 1)], n);
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, AxialBarTest,
                         ::testing::Values(BarCase{ElementType::C3D8, {20, 1, 1}, 1e-2},
                                           BarCase{ElementType::C3D20, {10, 1, 1}, 1e-3},
                                           BarCase{ElementType::C3D20R, {10, 2, 2}, 1e-3},
                                           BarCase{ElementType::C3D10, {10, 1, 1}, 1e-3}),
                         [](const auto &info) { return model::elementTypeName(info.param.type); });

// One C3D8 bar element (length L, 4 free u_x dofs at x = L): the uniform mode has the
// exact discrete eigenvalue (E A / L) / (rho A L / 3) = 3 E / (rho L^2).
TEST(FrequencyAnalysis, SingleElementBarIsExact)
{
  const double L = 1.0;
  const BoxMesh mesh(ElementType::C3D8, {1, 1, 1}, {L, 0.1, 0.1});
  const Modal m = run(barDeck(mesh, "1"));
  ASSERT_EQ(m.result.eigenvalues.size(), 1u);
  EXPECT_NEAR(m.result.eigenvalues[0] / (3.0 * kE / (kRho * L * L)), 1.0, 1e-10);
  EXPECT_NEAR(m.result.frequenciesHz[0], std::sqrt(3.0 * kE / kRho) / (2.0 * kPi * L), 1e-6);
  EXPECT_DOUBLE_EQ(m.result.shift, 0.0); // K is positive definite: no shift needed
}

// 3. phi_i^T M phi_j = delta_ij and phi_i^T K phi_j = lambda_i delta_ij over the free
// dofs, zero at the prescribed ones: a distorted C3D10 cantilever, 8 modes.
void expectOrthonormal(const Modal &m)
{
  const StructuralSystem &system = *m.system;
  std::vector<bool> free(static_cast<std::size_t>(system.dofCount()), false);
  for (const std::vector<int> &dofs : system.elementDofs()) {
    for (int d : dofs) {
      free[static_cast<std::size_t>(d)] = true;
    }
  }
  for (const auto &entry : m.conditions.prescribed) {
    free[static_cast<std::size_t>(entry.first)] = false;
  }
  const std::unique_ptr<fe::SparseSystem> M = system.makeMatrix(free);
  system.assembleMass(*M, fe::MassIntegration::ElementScheme); // as FrequencyAnalysis
  const std::unique_ptr<fe::SparseSystem> K = system.makeMatrix(free);
  Eigen::VectorXd fint;
  system.internalForce(Eigen::VectorXd::Zero(system.dofCount()), fint, K.get());

  const std::size_t count = m.result.modeShapes.size();
  std::vector<Eigen::VectorXd> reduced;
  for (const Eigen::VectorXd &phi : m.result.modeShapes) {
    ASSERT_EQ(phi.size(), system.dofCount());
    Eigen::VectorXd r(M->size());
    for (std::size_t k = 0; k < M->freeDofs().size(); ++k) {
      r(static_cast<Eigen::Index>(k)) = phi(M->freeDofs()[k]);
    }
    for (const auto &entry : m.conditions.prescribed) {
      EXPECT_EQ(phi(entry.first), 0.0) << system.dofs().describe(entry.first);
    }
    reduced.push_back(r);
  }
  const double lambdaMax = m.result.eigenvalues.back();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::VectorXd Mi = M->multiply(reduced[i]);
    const Eigen::VectorXd Ki = K->multiply(reduced[i]);
    for (std::size_t j = 0; j < count; ++j) {
      EXPECT_NEAR(reduced[j].dot(Mi), i == j ? 1.0 : 0.0, 1e-9)
          << "modes " << i + 1 << ", " << j + 1;
      EXPECT_NEAR(reduced[j].dot(Ki) / lambdaMax,
                  i == j ? m.result.eigenvalues[i] / lambdaMax : 0.0, 1e-9)
          << "modes " << i + 1 << ", " << j + 1;
    }
  }
}

TEST(FrequencyAnalysis, ModeShapesAreMassOrthonormal)
{
  const BoxMesh mesh(ElementType::C3D10, {4, 2, 2}, {1.0, 0.3, 0.2}, 0.1);
  const Modal m =
      run(mesh.deck() + material(0.3) + "*BOUNDARY\n" +
          boundaryLines(mesh.nodesWhere([](const Lattice &X) { return X[0] == 0; }), 1, 3) +
          "*STEP\n*FREQUENCY\n8\n*END STEP\n");
  ASSERT_EQ(m.result.modeShapes.size(), 8u);
  for (std::size_t i = 1; i < 8; ++i) {
    EXPECT_LE(m.result.eigenvalues[i - 1], m.result.eigenvalues[i]); // ascending
  }
  expectOrthonormal(m);
}

// 4. A free block: six rigid-body modes at frequency ~0 (K is singular, so the shift is
// negative), orthonormal like the others, then the elastic ones. The first elastic
// mode of the slender free-free beam (L/h = 40) is Euler-Bernoulli's (beta L = 4.7300408),
// twice by symmetry; tolerance 1 % (shear and rotary inertia: -0.6 %).
TEST(FrequencyAnalysis, FreeBlockHasSixRigidBodyModes)
{
  const double L = 2.0, h = 0.05;
  const BoxMesh mesh(ElementType::C3D20, {20, 2, 2}, {L, h, h});
  const Modal m = run(mesh.deck() + material(0.3) + "*STEP\n*FREQUENCY\n8\n*END STEP\n");
  ASSERT_EQ(m.result.frequenciesHz.size(), 8u);
  EXPECT_LT(m.result.shift, 0.0);
  const double eulerBernoulli =
      4.7300408 * 4.7300408 / (2.0 * kPi * L * L) * std::sqrt(kE * h * h / (12.0 * kRho));
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_LT(m.result.frequenciesHz[i], 1e-4 * eulerBernoulli) << "rigid-body mode " << i + 1;
  }
  EXPECT_NEAR(m.result.frequenciesHz[6] / eulerBernoulli, 1.0, 1e-2);
  EXPECT_NEAR(m.result.frequenciesHz[7] / eulerBernoulli, 1.0, 1e-2);
  EXPECT_TRUE(contains(m.progress, "6 mode(s) with frequency ~0")) << m.progress;
  expectOrthonormal(m);
}

// 5. ccx's range: the N lowest modes are computed and those outside [lower, upper] left
// out, keeping their mode numbers.
TEST(FrequencyAnalysis, RangeFiltersTheLowestModes)
{
  const BoxMesh mesh(ElementType::C3D20, {10, 1, 1}, {1.0, 0.1, 0.1});
  const Modal all = run(barDeck(mesh, "3"));
  // f_n ~ 1293, 3879, 6466 Hz: the range [2000, 5000] keeps mode 2 only.
  const Modal some = run(barDeck(mesh, "3, 2000., 5000."));
  ASSERT_EQ(some.result.modeNumbers, std::vector<int>{2});
  EXPECT_DOUBLE_EQ(some.result.frequenciesHz[0], all.result.frequenciesHz[1]);
  EXPECT_EQ(some.result.modeShapes[0], all.result.modeShapes[1]);
  EXPECT_TRUE(contains(some.progress, "2 of the computed modes lie outside")) << some.progress;
  const Modal above = run(barDeck(mesh, "3, 2000."));
  EXPECT_EQ(above.result.modeNumbers, (std::vector<int>{2, 3}));
  const Modal below = run(barDeck(mesh, "3, , 10000."));
  EXPECT_EQ(below.result.modeNumbers, (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(contains(below.progress, "modes between them may be missing")) << below.progress;
}

// 6. Reference state. Total Lagrangian kinematics at rest give the linear stiffness; at
// the displacement of a tensile static step (the state ccx's *STEP, PERTURBATION uses)
// the stress stiffening raises the bending frequencies.
TEST(FrequencyAnalysis, TensionRaisesBendingFrequencies)
{
  const double L = 2.0, h = 0.05;
  const Lattice cells{10, 2, 2};
  const BoxMesh mesh(ElementType::C3D20, cells, {L, h, h});
  std::ostringstream deck;
  deck << mesh.deck() << material(0.3) << "*BOUNDARY\n"
       << boundaryLines(mesh.nodesWhere([](const Lattice &X) { return X[0] == 0; }), 1, 3)
       << "*STEP\n*STATIC\n*CLOAD\n";
  const std::vector<int> tip =
      mesh.nodesWhere([&](const Lattice &X) { return X[0] == 2 * cells[0]; });
  for (int node : tip) {
    deck << node << ", 1, " << 2.0e8 * h * h / static_cast<double>(tip.size()) << "\n"; // ~200 MPa
  }
  deck << "*END STEP\n*STEP\n*FREQUENCY\n2\n*END STEP\n";
  const Modal linear = run(deck.str(), 1);
  const Modal atRest = run(deck.str(), 1, {}, fe::Kinematics::TotalLagrangian);
  EXPECT_NEAR(atRest.result.frequenciesHz[0] / linear.result.frequenciesHz[0], 1.0, 1e-9);

  const std::unique_ptr<model::Model> model = build(deck.str());
  const Eigen::VectorXd u0 = testing::StaticRun(*model).solve(0).displacement;
  const Modal tensioned = run(deck.str(), 1, u0, fe::Kinematics::TotalLagrangian);
  // Rayleigh: the tension T = 200 MPa A adds about (T / (rho A)) int w'^2 / int w^2 to
  // lambda, several times the unstressed value here.
  EXPECT_GT(tensioned.result.frequenciesHz[0], 1.02 * linear.result.frequenciesHz[0]);
}

// 7. Errors name the *STEP (file:line) and say what to change.
TEST(FrequencyAnalysis, MoreModesThanFreeDofsIsAnError)
{
  const BoxMesh mesh(ElementType::C3D8, {1, 1, 1}, {1.0, 0.1, 0.1});
  const std::string m = errorOf(barDeck(mesh, "4")); // 4 free dofs
  EXPECT_TRUE(contains(m, "test.inp:")) << m;
  EXPECT_TRUE(contains(m, "4 free degrees of freedom")) << m;
  EXPECT_TRUE(contains(m, "*FREQUENCY\n3")) << m;
}

TEST(FrequencyAnalysis, MissingDensityIsAnError)
{
  const BoxMesh mesh(ElementType::C3D8, {2, 1, 1}, {1.0, 0.1, 0.1});
  const std::string deck =
      mesh.deck() + material(0.3, false) + "*BOUNDARY\n" +
      boundaryLines(mesh.nodesWhere([](const Lattice &X) { return X[0] == 0; }), 1, 3) +
      "*STEP\n*FREQUENCY\n2\n*END STEP\n";
  const std::string m = errorOf(deck);
  EXPECT_TRUE(contains(m, "*DENSITY")) << m;
  EXPECT_TRUE(contains(m, "STEEL")) << m;
}

TEST(FrequencyAnalysis, RangeWithoutComputedModesIsAnError)
{
  const BoxMesh mesh(ElementType::C3D20, {4, 1, 1}, {1.0, 0.1, 0.1});
  const std::string m = errorOf(barDeck(mesh, "2, 1.e5"));
  EXPECT_TRUE(contains(m, "test.inp:")) << m;
  EXPECT_TRUE(contains(m, "none of the 2 lowest modes")) << m;
  EXPECT_TRUE(contains(m, "*FREQUENCY\n8, 100000")) << m;
}

TEST(FrequencyAnalysis, InvalidRangeIsAnError)
{
  const BoxMesh mesh(ElementType::C3D8, {2, 1, 1}, {1.0, 0.1, 0.1});
  const std::string negative = errorOf(barDeck(mesh, "2, -1."));
  EXPECT_TRUE(contains(negative, "negative")) << negative;
  EXPECT_TRUE(contains(negative, "test.inp:")) << negative;
  const std::string reversed = errorOf(barDeck(mesh, "2, 100., 10."));
  EXPECT_TRUE(contains(reversed, "below the lower frequency")) << reversed;
}

} // namespace
} // namespace couplet::solid::analysis

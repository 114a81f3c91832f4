// SPDX-License-Identifier: LGPL-3.0-or-later
// Total-Lagrangian St. Venant-Kirchhoff elements and the time-stepping solver (modules fe,
// analysis) through the real input path: the consistent tangent against central finite
// differences, zero forces under a rigid rotation, a nonlinear uniaxial bar against its
// closed-form force, HHT-alpha on a suddenly loaded bar, exact save/restore, and Newton
// failure.
#include "StaticTestSupport.hpp"

#include "analysis/NewtonFailure.hpp"
#include "analysis/StepRunner.hpp"
#include "analysis/StructureSolver.hpp"
#include "fe/LinearElasticMaterial.hpp"
#include "fe/SolidElement.hpp"
#include "inp/InpReader.hpp"
#include "model/ModelBuilder.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <string>

namespace couplet::solid::analysis {
namespace {

using model::ElementType;
using testing::BoxMesh;
using testing::Lattice;

using ElementMatrixFull = fe::ElementMatrix;

model::Model build(const std::string &deck)
{
  return model::ModelBuilder::build(inp::InpReader::readString(deck, "test.inp"));
}

/// The node coordinates of the first element of a distorted one-element mesh.
element::NodeCoordinates oneElement(ElementType type, model::Model &storage)
{
  const BoxMesh mesh(type, {1, 1, 1}, {1.0, 0.7, 0.5}, 0.0);
  storage = build("*HEADING\nx\n" + mesh.deck() +
                  "*MATERIAL, NAME=M\n*ELASTIC\n1000., 0.3\n*SOLID SECTION, ELSET=EALL, "
                  "MATERIAL=M\n");
  element::NodeCoordinates X = fe::elementCoordinates(storage, storage.elements[0]);
  // A general (non-box) shape: shear and stretch the reference element.
  for (Eigen::Index a = 0; a < X.rows(); ++a) {
    X(a, 0) += 0.2 * X(a, 1) + 0.1 * X(a, 2) * X(a, 2);
    X(a, 1) += 0.15 * X(a, 2);
  }
  return X;
}

class TangentTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(TangentTest, ConsistentWithFiniteDifferences)
{
  model::Model storage;
  const element::NodeCoordinates X = oneElement(GetParam(), storage);
  const fe::LinearElasticMaterial material(1000.0, 0.3);
  const fe::SolidElement element({GetParam(), 1}, X, material.elasticity(),
                                 fe::Kinematics::TotalLagrangian);
  const int m = element.dofCount();
  fe::ElementVector u(m);
  for (int i = 0; i < m; ++i) {
    u(i) = 0.05 * std::sin(1.3 * i + 0.4); // strains of about 10 %: clearly nonlinear
  }
  fe::ElementVector f, fp, fm;
  fe::ElementMatrix K, unused;
  element.evaluate(u, f, &K);
  K = ElementMatrixFull(K.selfadjointView<Eigen::Lower>());
  const double h = 1e-6;
  double worst = 0.0;
  for (int j = 0; j < m; ++j) {
    fe::ElementVector up = u, um = u;
    up(j) += h;
    um(j) -= h;
    element.evaluate(up, fp, nullptr);
    element.evaluate(um, fm, nullptr);
    const fe::ElementVector column = (fp - fm) / (2.0 * h);
    worst = std::max(worst, (column - K.col(j)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6 * K.cwiseAbs().maxCoeff()) << model::elementTypeName(GetParam());
}

TEST_P(TangentTest, RigidRotationIsStressFree)
{
  model::Model storage;
  const element::NodeCoordinates X = oneElement(GetParam(), storage);
  const fe::LinearElasticMaterial material(1000.0, 0.3);
  const fe::SolidElement element({GetParam(), 1}, X, material.elasticity(),
                                 fe::Kinematics::TotalLagrangian);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  fe::ElementVector u(element.dofCount());
  for (Eigen::Index a = 0; a < X.rows(); ++a) {
    const Eigen::Vector3d x = X.row(a).transpose();
    u.segment<3>(3 * a) = R * x - x + Eigen::Vector3d(0.3, 0.2, -0.1);
  }
  fe::ElementVector f;
  element.evaluate(u, f, nullptr);
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-10) << model::elementTypeName(GetParam());

  // The small-strain element is not rotation invariant: the same motion strains it.
  const fe::SolidElement linear({GetParam(), 1}, X, material.elasticity(),
                                fe::Kinematics::Linear);
  linear.evaluate(u, f, nullptr);
  EXPECT_GT(f.cwiseAbs().maxCoeff(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Elements, TangentTest,
                         ::testing::Values(ElementType::C3D8, ElementType::C3D8I,
                                           ElementType::C3D20, ElementType::C3D20R,
                                           ElementType::C3D4, ElementType::C3D10),
                         [](const auto &info) {
                           return std::string(model::elementTypeName(info.param));
                         });

/// A bar [0, 2] x [0, 0.5] x [0, 0.5] of C3D20R, nu = 0, held on the planes x = 0, y = 0,
/// z = 0 (symmetry), end x = 2 pulled to u_x = stretch.
std::string barDeck(const BoxMesh &mesh, const std::string &stepLines)
{
  std::ostringstream s;
  s.precision(17);
  s << "*HEADING\nbar\n" << mesh.deck()
    << "*MATERIAL, NAME=M\n*ELASTIC\n1000., 0.\n*DENSITY\n2.\n"
       "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n*NSET, NSET=X0\n";
  for (int n : mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; })) {
    s << n << ",\n";
  }
  s << "*NSET, NSET=Y0\n";
  for (int n : mesh.nodesWhere([](const Lattice &L) { return L[1] == 0; })) {
    s << n << ",\n";
  }
  s << "*NSET, NSET=Z0\n";
  for (int n : mesh.nodesWhere([](const Lattice &L) { return L[2] == 0; })) {
    s << n << ",\n";
  }
  s << "*NSET, NSET=END\n";
  const int nx = 2 * mesh.cells()[0];
  for (int n : mesh.nodesWhere([nx](const Lattice &L) { return L[0] == nx; })) {
    s << n << ",\n";
  }
  s << "*BOUNDARY\nX0, 1, 1\nY0, 2, 2\nZ0, 3, 3\n" << stepLines;
  return s.str();
}

TEST(NonlinearStatic, UniaxialBarMatchesClosedForm)
{
  // nu = 0: uniaxial Green strain E = (l^2 - 1) / 2 with stretch l, S = E_mod E, nominal
  // stress P = l S; the reaction on the end face is P times its reference area 0.25.
  const BoxMesh mesh(ElementType::C3D20R, {4, 1, 1}, {2.0, 0.5, 0.5});
  const double stretch = 0.6; // u_x at x = 2: lambda = 1.3
  std::ostringstream step;
  step << "*STEP, NLGEOM\n*STATIC\n0.25, 1.\n*BOUNDARY\nEND, 1, 1, " << stretch
       << "\n*END STEP\n";
  const model::Model model = build(barDeck(mesh, step.str()));
  const double lambda = 1.0 + stretch / 2.0;
  const double expected = 0.25 * lambda * 1000.0 * 0.5 * (lambda * lambda - 1.0);
  // Default tolerances (residual 1e-6 of the force scale), then tight ones.
  NewtonSettings tight;
  tight.residualTolerance = 1e-11;
  tight.correctionTolerance = 1e-8;
  for (const auto &[settings, tolerance] :
       {std::pair{NewtonSettings{}, 1e-6}, std::pair{tight, 1e-10}}) {
    StructureSolver solver(model, 0, nullptr, nullptr, settings);
    int increments = 0;
    StepRunner::run(solver, nullptr, [&](const StructureSolver &, bool) { ++increments; });
    EXPECT_EQ(increments, 4);
    const Eigen::VectorXd rf = solver.reactions();
    double total = 0.0;
    for (int n : model.nodeSets.at("END").nodes) {
      total += rf(solver.system().dofs().dofOfNode(n, 0));
    }
    EXPECT_NEAR(total, expected, tolerance * expected);
    EXPECT_LE(solver.lastIterations(), 7);
    // The displacement is linear in x.
    for (const auto &node : model.nodes) {
      EXPECT_NEAR(solver.displacement(node.id)(0), stretch * node.x[0] / 2.0,
                  tolerance * stretch);
    }
  }
}

TEST(NonlinearStatic, IncompatibleModesAvoidShearLockingUnderNlgeom)
{
  // A slender C3D8I cantilever (10 x 1 x 1, one element through the section) under a tip
  // load small enough to stay linear: NLGEOM must give the small-strain C3D8I deflection
  // (which is within a few % of beam theory), while plain C3D8 locks.
  auto tipDeflection = [](ElementType type, bool nlgeom) {
    const BoxMesh mesh(type, {10, 1, 1}, {10.0, 1.0, 1.0});
    std::ostringstream s;
    s << "*HEADING\ncantilever\n" << mesh.deck()
      << "*MATERIAL, NAME=M\n*ELASTIC\n1000., 0.3\n*SOLID SECTION, ELSET=EALL, MATERIAL=M\n"
         "*BOUNDARY\n";
    for (int n : mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; })) {
      s << n << ", 1, 3\n";
    }
    s << "*STEP" << (nlgeom ? ", NLGEOM" : "") << "\n*STATIC\n*CLOAD\n";
    const auto tip = mesh.nodesWhere([](const Lattice &L) { return L[0] == 20; });
    for (int n : tip) {
      s << n << ", 2, " << -1e-4 / static_cast<double>(tip.size()) << "\n";
    }
    s << "*END STEP\n";
    const model::Model model = build(s.str());
    StructureSolver solver(model, 0, nullptr, nullptr);
    StepRunner::run(solver, nullptr, [](const StructureSolver &, bool) {});
    return solver.displacement(tip.front())(1);
  };
  const double beam = -1e-4 * 1000.0 / (3.0 * 1000.0 / 12.0); // P L^3 / (3 E I)
  const double linear = tipDeflection(ElementType::C3D8I, false);
  const double nonlinear = tipDeflection(ElementType::C3D8I, true);
  EXPECT_NEAR(nonlinear / linear, 1.0, 1e-4);
  EXPECT_NEAR(nonlinear / beam, 1.0, 0.05);
  EXPECT_LT(tipDeflection(ElementType::C3D8, true) / beam, 0.8); // locks without modes (0.65)
}

TEST(NonlinearStatic, NewtonFailureLeavesTheStateUnchanged)
{
  const BoxMesh mesh(ElementType::C3D8, {2, 1, 1}, {2.0, 0.5, 0.5});
  const model::Model model =
      build(barDeck(mesh, "*STEP, NLGEOM\n*STATIC, DIRECT\n1., 1.\n*BOUNDARY\nEND, 1, 1, "
                          "1.5\n*END STEP\n"));
  NewtonSettings settings;
  settings.maxIterations = 1;
  StructureSolver solver(model, 0, nullptr, nullptr, settings);
  const SolverState before = solver.saveState();
  solver.preSolve(1.0);
  try {
    solver.solve();
    FAIL() << "one Newton iteration cannot solve a stretch of 75 %";
  } catch (const NewtonFailure &e) {
    EXPECT_NE(std::string(e.what()).find("did not converge in 1 iterations"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("reduce the time increment"), std::string::npos);
  }
  EXPECT_EQ(solver.saveState().displacement, before.displacement);
  EXPECT_THROW(solver.postSolve(), SolidError);
  // DIRECT: the runner gives up instead of cutting back, naming the option.
  StructureSolver again(model, 0, nullptr, nullptr, settings);
  try {
    StepRunner::run(again, nullptr, [](const StructureSolver &, bool) {});
    FAIL();
  } catch (const SolidError &e) {
    EXPECT_NE(std::string(e.what()).find("DIRECT"), std::string::npos) << e.what();
  }
}

/// One C3D8 bar element 2 x 0.5 x 0.5 (nu = 0), clamped at x = 0, the end nodes free in x
/// only, under a suddenly applied end load of 1 shared by the four end nodes: by symmetry a
/// single-dof oscillator with k = E A / L = 125 and m = rho A L / 3 = 1/3 (consistent mass).
/// @p endVelocity: the end nodes' initial velocity in x (*INITIAL CONDITIONS), with no load.
std::string oscillatorDeck(double alpha, int increments, double dt, double endVelocity = 0.0)
{
  const BoxMesh mesh(ElementType::C3D8, {1, 1, 1}, {2.0, 0.5, 0.5});
  std::ostringstream s;
  s.precision(17);
  s << "*HEADING\noscillator\n" << mesh.deck()
    << "*MATERIAL, NAME=M\n*ELASTIC\n1000., 0.\n*DENSITY\n2.\n"
       "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n*NSET, NSET=X0\n";
  for (int n : mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; })) {
    s << n << ",\n";
  }
  s << "*NSET, NSET=END\n";
  for (int n : mesh.nodesWhere([](const Lattice &L) { return L[0] == 2; })) {
    s << n << ",\n";
  }
  s << "*BOUNDARY\nX0, 1, 3\nEND, 2, 3\n";
  if (endVelocity != 0.0) s << "*INITIAL CONDITIONS, TYPE=VELOCITY\nEND, 1, " << endVelocity << "\n";
  s << "*STEP, INC=" << increments + 1 << "\n*DYNAMIC, DIRECT, ALPHA=" << alpha << "\n" << dt << ", "
    << dt * increments << "\n" << (endVelocity != 0.0 ? "" : "*CLOAD\nEND, 1, 0.25\n") << "*END STEP\n";
  return s.str();
}

TEST(Dynamics, SuddenLoadOvershootsToTwiceTheStaticDisplacement)
{
  // u(t) = u_s (1 - cos w t), u_s = F / k = 0.008, w = sqrt(k / m) = 19.36 rad/s, T = 0.3245
  // s: 32 increments per period, 100 increments cover 3 periods.
  const double dt = 0.01;
  for (double alpha : {0.0, -0.05, -1.0 / 3.0}) {
    const model::Model model = build(oscillatorDeck(alpha, 100, dt));
    StructureSolver solver(model, 0, nullptr, nullptr);
    const int tip = model.nodeSets.at("END").nodes.front();
    double maxU = 0.0, minU = 1.0, firstPeak = -1.0, previous = 0.0;
    StepRunner::run(solver, nullptr, [&](const StructureSolver &s, bool) {
      const double u = s.displacement(tip)(0);
      if (firstPeak < 0.0 && u < previous) {
        firstPeak = s.stepTime() - dt;
      }
      previous = u;
      maxU = std::max(maxU, u);
      if (s.stepTime() > 0.2) {
        minU = std::min(minU, u);
      }
    });
    const double period = 2.0 * M_PI / std::sqrt(125.0 * 3.0);
    EXPECT_NEAR(firstPeak, 0.5 * period, dt) << "alpha " << alpha;
    if (alpha == 0.0) { // undamped
      EXPECT_NEAR(maxU, 0.016, 0.016 * 0.01);
      EXPECT_NEAR(minU, 0.0, 0.016 * 0.01);
    } else { // HHT damps, but hardly at 32 increments per period
      EXPECT_NEAR(maxU, 0.016, 0.016 * 0.03) << "alpha " << alpha;
      EXPECT_LT(maxU, 0.016 * 1.001) << "alpha " << alpha;
    }
  }
}

TEST(Dynamics, InitialVelocityGivesTheFreeOscillation)
{
  // u(t) = (v0 / w) sin w t with w = sqrt(k / m) = 19.36 rad/s: the first maximum v0 / w at
  // T / 4 = 0.0811 s. The trapezoidal rule at 1000 increments per period: within 1e-4.
  const double v0 = 0.1, w = std::sqrt(125.0 * 3.0), dt = 0.2 * M_PI / w / 100.0;
  const model::Model model = build(oscillatorDeck(0.0, 300, dt, v0));
  StructureSolver solver(model, 0, nullptr, nullptr);
  const int tip = model.nodeSets.at("END").nodes.front();
  EXPECT_DOUBLE_EQ(solver.velocity(tip)(0), v0);
  EXPECT_DOUBLE_EQ(solver.velocity(tip)(1), 0.0);
  double maxU = 0.0, atMax = 0.0, worst = 0.0;
  StepRunner::run(solver, nullptr, [&](const StructureSolver &s, bool) {
    const double u = s.displacement(tip)(0);
    if (u > maxU) {
      maxU = u;
      atMax = s.stepTime();
    }
    worst = std::max(worst, std::abs(u - v0 / w * std::sin(w * s.stepTime())));
  });
  EXPECT_NEAR(maxU, v0 / w, 1e-4 * v0 / w);
  EXPECT_NEAR(atMax, 0.5 * M_PI / w, dt);
  EXPECT_LT(worst, 1e-3 * v0 / w);
  // A state carried over (a restart, a later step) keeps its velocities: the deck's are
  // initial conditions only.
  StructureSolver continued(model, 0, &solver.state(), nullptr);
  EXPECT_DOUBLE_EQ(continued.velocity(tip)(0), solver.velocity(tip)(0));
}

TEST(Dynamics, HhtAlphaDampsWhatTheIncrementCannotResolve)
{
  // The oscillator at w dt = 20: the increment is far too long for the mode, as the 2 dt
  // sawtooth of a coupled flap's acceleration is for the structure (turek-hron-fsi3 README).
  // The trapezoidal rule (alpha 0) keeps its energy 1/2 m v^2 + 1/2 k u^2 for ever; HHT
  // alpha -0.05 takes it down by about ((1 + alpha) / (1 - alpha))^2 = 0.82 per increment
  // (9.4e-5 after the 50).
  const double v0 = 0.1, k = 125.0, m = 1.0 / 3.0, w = std::sqrt(k / m), dt = 20.0 / w;
  const int increments = 50;
  for (double alpha : {0.0, -0.05}) {
    const model::Model model = build(oscillatorDeck(alpha, increments, dt, v0));
    StructureSolver solver(model, 0, nullptr, nullptr);
    const int tip = model.nodeSets.at("END").nodes.front();
    auto energy = [&](const StructureSolver &s) {
      const double u = s.displacement(tip)(0), v = s.velocity(tip)(0);
      return 0.5 * m * v * v + 0.5 * k * u * u;
    };
    const double e0 = energy(solver);
    double last = e0;
    int count = 0;
    StepRunner::run(solver, nullptr, [&](const StructureSolver &s, bool) {
      last = energy(s);
      ++count;
    });
    ASSERT_EQ(count, increments) << "alpha " << alpha;
    if (alpha == 0.0) {
      EXPECT_NEAR(last / e0, 1.0, 1e-9);
    } else {
      EXPECT_LT(last / e0, 1e-3) << "alpha " << alpha;
      EXPECT_GT(last / e0, 1e-7) << "alpha " << alpha; // (0.905^2)^50 = 5e-5: damped, not zeroed
    }
  }
}

TEST(Dynamics, InitialVelocityErrors)
{
  auto errorOf = [](const std::string &deck) {
    try {
      const model::Model model = build(deck);
      StructureSolver solver(model, 0, nullptr, nullptr);
    } catch (const SolidError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string deck = oscillatorDeck(0.0, 10, 0.01, 0.1);
  const std::string fixed = errorOf(deck.replace(deck.find("END, 1, 0.1"), 11, "END, 2, 0.1"));
  EXPECT_NE(fixed.find("u_y is fixed by *BOUNDARY, so it cannot move at 1.000e-01; give the velocity only to "
                       "free nodes"),
            std::string::npos)
      << fixed;
  std::string staticDeck = oscillatorDeck(0.0, 10, 0.01, 0.1);
  const auto at = staticDeck.find("*DYNAMIC, DIRECT, ALPHA=0");
  staticDeck.replace(at, 25, "*STATIC");
  const std::string first = errorOf(staticDeck);
  EXPECT_NE(first.find("the analysis starts with the *STATIC step at test.inp:"), std::string::npos) << first;
  EXPECT_NE(first.find("make the first step *DYNAMIC or remove the initial velocities"), std::string::npos) << first;
}

/// The bar of barDeck under a suddenly applied end load, from rest.
std::string suddenLoadDeck(double alpha, int increments)
{
  const BoxMesh mesh(ElementType::C3D20R, {4, 1, 1}, {2.0, 0.5, 0.5});
  std::ostringstream step;
  step << "*STEP, INC=" << increments + 1 << "\n*DYNAMIC, DIRECT, ALPHA=" << alpha << "\n0.01, "
       << 0.01 * increments << "\n*CLOAD\n";
  const int nx = 2 * mesh.cells()[0];
  const auto end = mesh.nodesWhere([nx](const Lattice &L) { return L[0] == nx; });
  for (int n : end) {
    step << n << ", 1, " << 1.0 / static_cast<double>(end.size()) << "\n";
  }
  step << "*END STEP\n";
  return barDeck(mesh, step.str());
}

TEST(Dynamics, TrapezoidalRuleConservesEnergy)
{
  // alpha = 0 is the trapezoidal rule: for a linear system under a constant load, the
  // energy 1/2 v^T M v + 1/2 u^T K u - f^T u is conserved to round-off.
  const model::Model model = build(suddenLoadDeck(0.0, 40));
  StructureSolver solver(model, 0, nullptr, nullptr);
  const fe::ActiveConditions conditions =
      fe::ActiveConditions::of(model, solver.system().dofs(), 0);
  std::vector<bool> free(static_cast<std::size_t>(solver.system().dofCount()), true);
  for (const auto &[dof, value] : conditions.prescribed) {
    free[static_cast<std::size_t>(dof)] = false;
  }
  const auto mass = solver.system().makeMatrix(free);
  solver.system().assembleMass(*mass);
  std::vector<double> energy;
  double scale = 0.0;
  StepRunner::run(solver, nullptr, [&](const StructureSolver &s, bool) {
    const SolverState &x = s.state();
    Eigen::VectorXd vf(mass->size());
    for (int i = 0; i < mass->size(); ++i) {
      vf(i) = x.velocity(mass->freeDofs()[static_cast<std::size_t>(i)]);
    }
    const double kinetic = 0.5 * vf.dot(mass->multiply(vf));
    const double strain = 0.5 * x.displacement.dot(x.internalForce);
    energy.push_back(kinetic + strain - x.externalForce.dot(x.displacement));
    scale = std::max(scale, kinetic);
  });
  ASSERT_EQ(energy.size(), 40U);
  ASSERT_GT(scale, 0.0);
  for (double e : energy) {
    EXPECT_NEAR(e, energy.front(), 1e-9 * scale);
  }
}

TEST(Dynamics, SaveAndRestoreAreExact)
{
  const model::Model model = build(suddenLoadDeck(-0.1, 20));
  StructureSolver solver(model, 0, nullptr, nullptr);
  for (int i = 0; i < 5; ++i) {
    solver.preSolve(0.01);
    solver.solve();
    solver.postSolve();
  }
  const SolverState saved = solver.saveState();
  auto advance = [&](int n) {
    for (int i = 0; i < n; ++i) {
      solver.preSolve(0.01);
      solver.solve();
      solver.postSolve();
    }
    return solver.saveState();
  };
  const SolverState first = advance(3);
  solver.restoreState(saved);
  EXPECT_EQ(solver.saveState().displacement, saved.displacement);
  EXPECT_EQ(solver.saveState().velocity, saved.velocity);
  EXPECT_EQ(solver.saveState().acceleration, saved.acceleration);
  const SolverState second = advance(3);
  EXPECT_EQ(first.displacement, second.displacement); // bit for bit
  EXPECT_EQ(first.velocity, second.velocity);
  EXPECT_EQ(first.acceleration, second.acceleration);
  EXPECT_EQ(first.totalTime, second.totalTime);
}

} // namespace
} // namespace couplet::solid::analysis

// SPDX-License-Identifier: LGPL-3.0-or-later
// The StructureSolver hooks as a coupling adapter uses them: the surface query, coupling
// forces and pressures against the same loads written in the deck, velocities, and the
// errors for unknown names.
#include "StaticTestSupport.hpp"

#include "analysis/StepRunner.hpp"
#include "analysis/StructureSolver.hpp"
#include "inp/InpReader.hpp"
#include "model/ModelBuilder.hpp"
#include "util/SolidError.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

namespace couplet::solid::analysis {
namespace {

using model::ElementType;
using testing::BoxMesh;
using testing::Lattice;

model::Model build(const std::string &deck)
{
  return model::ModelBuilder::build(inp::InpReader::readString(deck, "hooks.inp"));
}

/// A 4 x 1 x 1 C3D20R cantilever [0, 2] x [0, 0.5] x [0, 0.5], clamped at x = 0, with the
/// surface TOP (faces at y = 0.5); @p stepLoads go into its NLGEOM *DYNAMIC step.
struct Beam {
  BoxMesh mesh{ElementType::C3D20R, {4, 1, 1}, {2.0, 0.5, 0.5}};
  std::vector<std::pair<int, int>> top = mesh.facesWhere([](const Lattice &L) { return L[1] == 2; });

  std::string deck(const std::string &stepLoads) const
  {
    std::ostringstream s;
    s.precision(17);
    s << "*HEADING\nhooks\n" << mesh.deck()
      << "*MATERIAL, NAME=M\n*ELASTIC\n1000., 0.3\n*DENSITY\n2.\n"
         "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n*NSET, NSET=ROOT\n";
    for (int n : mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; })) {
      s << n << ",\n";
    }
    s << "*SURFACE, NAME=TOP\n";
    for (const auto &[e, f] : top) {
      s << e << ", S" << f << "\n";
    }
    s << "*BOUNDARY\nROOT, 1, 3\n*STEP, NLGEOM, INC=20\n*DYNAMIC, DIRECT, ALPHA=-0.05\n0.02, 0.2\n"
      << stepLoads << "*END STEP\n";
    return s.str();
  }
};

/// Runs the step to its end with StepRunner, calling @p before before every increment.
Eigen::VectorXd run(StructureSolver &solver, const std::function<void()> &before = {})
{
  while (!solver.finished()) {
    if (before) {
      before();
    }
    solver.preSolve(0.02);
    solver.solve();
    solver.postSolve();
  }
  return solver.state().displacement;
}

TEST(Hooks, SurfaceQueryListsNodesAndFaces)
{
  const Beam beam;
  const model::Model model = build(beam.deck(""));
  const StructureSolver solver(model, 0, nullptr, nullptr);
  const InterfaceSurface top = solver.surface("top"); // names are case-insensitive
  EXPECT_EQ(top.name, "TOP");
  ASSERT_EQ(top.faces.size(), 4U);
  // 4 quadratic faces in a row: 3 x 9 lattice points minus the 4 face centres.
  EXPECT_EQ(top.nodes.size(), 9U * 3U - 4U);
  EXPECT_EQ(std::set<int>(top.nodes.begin(), top.nodes.end()).size(), top.nodes.size());
  for (Eigen::Index i = 0; i < top.coordinates.rows(); ++i) {
    EXPECT_DOUBLE_EQ(top.coordinates(i, 1), 0.5);
  }
  for (const InterfaceSurface::Face &f : top.faces) {
    EXPECT_EQ(f.nodes.size(), 8U); // Quad8 faces of C3D20R
  }
  try {
    (void)solver.surface("WET");
    FAIL();
  } catch (const SolidError &e) {
    EXPECT_NE(std::string(e.what()).find("no *SURFACE named WET (defined: TOP)"), std::string::npos)
        << e.what();
  }
}

TEST(Hooks, CouplingForcesEqualTheSameDeckLoads)
{
  const Beam beam;
  const std::vector<int> tip =
      beam.mesh.nodesWhere([](const Lattice &L) { return L[0] == 8; });
  std::ostringstream cload;
  cload << "*CLOAD\n";
  for (int n : tip) {
    cload << n << ", 2, -0.01\n";
  }
  const model::Model withDeckLoads = build(beam.deck(cload.str()));
  StructureSolver reference(withDeckLoads, 0, nullptr, nullptr);
  const Eigen::VectorXd expected = run(reference);

  const model::Model bare = build(beam.deck(""));
  StructureSolver coupled(bare, 0, nullptr, nullptr);
  Eigen::Matrix<double, Eigen::Dynamic, 3> forces =
      Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(static_cast<Eigen::Index>(tip.size()), 3);
  forces.col(1).setConstant(-0.01);
  const Eigen::VectorXd got = run(coupled, [&] { coupled.setNodalForces(tip, forces); });
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
  EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1e-3); // it did bend
  // The tip moves down and has a velocity.
  EXPECT_LT(coupled.displacement(tip.front())(1), 0.0);
  EXPECT_NE(coupled.velocity(tip.front())(1), 0.0);
}

TEST(Hooks, CouplingPressuresEqualTheSameDeckLoads)
{
  const Beam beam;
  std::ostringstream dload;
  dload << "*DLOAD\n";
  std::vector<model::ElementFace> faces;
  for (const auto &[e, f] : beam.top) {
    dload << e << ", P" << f << ", 0.05\n";
    faces.push_back({e, f});
  }
  const model::Model withDeckLoads = build(beam.deck(dload.str()));
  StructureSolver reference(withDeckLoads, 0, nullptr, nullptr);
  const Eigen::VectorXd expected = run(reference);

  const model::Model bare = build(beam.deck(""));
  StructureSolver coupled(bare, 0, nullptr, nullptr);
  const std::vector<double> p(faces.size(), 0.05);
  const Eigen::VectorXd got = run(coupled, [&] { coupled.setFacePressures(faces, p); });
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
  EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Hooks, UnknownNodesAndFacesAreErrors)
{
  const Beam beam;
  const model::Model model = build(beam.deck(""));
  StructureSolver solver(model, 0, nullptr, nullptr);
  EXPECT_THROW(solver.setNodalForces({999999}, Eigen::Matrix<double, 1, 3>::Zero()), SolidError);
  EXPECT_THROW(solver.setNodalForces({1, 2}, Eigen::Matrix<double, 1, 3>::Zero()), SolidError);
  EXPECT_THROW(solver.setFacePressures({{1, 7}}, {1.0}), SolidError);
  EXPECT_THROW(solver.setFacePressures({{999, 1}}, {1.0}), SolidError);
  EXPECT_THROW((void)solver.displacement(999999), SolidError);
  EXPECT_THROW(solver.preSolve(0.0), SolidError);
  EXPECT_THROW(solver.solve(), SolidError); // no preSolve
}

} // namespace
} // namespace couplet::solid::analysis

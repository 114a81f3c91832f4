// SPDX-License-Identifier: LGPL-3.0-or-later
// The incompressible PIMPLE solver against exact solutions: plane Poiseuille flow (the
// parabola and the linear pressure are exact steady solutions), uniform flow on a mesh that
// deforms every step (space conservation: it stays uniform to round-off), and exact
// save/restore.
#include "flow/PimpleSolver.hpp"

#include "BoxMeshSupport.hpp"
#include "FlowTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace couplet::fluid::flow {
namespace {

using mesh::testing::box2d;

config::CaseConfig poiseuilleCase(const mesh::PolyMesh &mesh, double mean)
{
  config::CaseConfig c = testing::caseFor(mesh, 0.01, 0.05);
  auto &in = c.boundary["left"];
  in.velocity.type = config::VelocityBc::Type::ParabolicInflow;
  in.velocity.mean = mean;
  in.velocity.from = 0.0;
  in.velocity.to = 1.0;
  auto &out = c.boundary["right"];
  out.velocity.type = config::VelocityBc::Type::ZeroGradient;
  out.pressure.type = config::PressureBc::Type::FixedValue;
  return c;
}

TEST(PimpleSolver, PoiseuilleChannelIsExactToDiscretisation)
{
  // Channel 4 x 1, mean velocity 1 (peak 1.5), nu 0.01: Re = 100 on the height.
  mesh::PolyMesh mesh = box2d(40, 20, 4.0, 1.0, 0.1);
  const config::CaseConfig c = poiseuilleCase(mesh, 1.0);
  PimpleSolver solver(c, std::move(mesh));
  solver.setInitialVelocity(Eigen::Vector3d(1.0, 0.0, 0.0));
  for (int step = 0; step < 400; ++step) {
    solver.preSolve(0.05);
    solver.solve();
    solver.postSolve();
  }
  // Downstream half: u(y) = 6 y (1 - y), v = 0, dp/dx = -12 nu U / H^2 = -0.12.
  const auto &m = solver.mesh();
  double worstU = 0.0, worstV = 0.0;
  for (int c2 = 0; c2 < m.cellCount(); ++c2) {
    const Eigen::Vector3d &x = m.cellCentres()[static_cast<std::size_t>(c2)];
    if (x.x() < 2.0)
      continue;
    const Eigen::Vector3d &u = solver.velocity().cells()[static_cast<std::size_t>(c2)];
    worstU = std::max(worstU, std::abs(u.x() - 6.0 * x.y() * (1.0 - x.y())));
    worstV = std::max(worstV, std::abs(u.y()));
  }
  std::printf("worst |u - exact| %.3e, |v| %.3e\n", worstU, worstV);
  EXPECT_LT(worstU, 0.005 * 1.5) << "largest |u - exact| (peak 1.5)";
  EXPECT_LT(worstV, 1e-3);
  // Pressure gradient from two cells on the centre line.
  auto pAt = [&](double x) {
    double best = 1e9, value = 0.0;
    for (int c2 = 0; c2 < m.cellCount(); ++c2) {
      const Eigen::Vector3d &xc = m.cellCentres()[static_cast<std::size_t>(c2)];
      const double d = std::abs(xc.x() - x) + std::abs(xc.y() - 0.525);
      if (d < best) {
        best = d;
        value = solver.pressure().cells()[static_cast<std::size_t>(c2)];
      }
    }
    return value;
  };
  const double dpdx = (pAt(3.05) - pAt(2.05)) / 1.0;
  std::printf("dp/dx %.6f (exact -0.12)\n", dpdx);
  EXPECT_NEAR(dpdx, -0.12, 0.12 * 0.01);
}

/// Points of a box deformed inside (boundary points stay): a smooth bump in x and y.
std::vector<Eigen::Vector3d> deformed(const std::vector<Eigen::Vector3d> &points, double lx, double ly, double t)
{
  std::vector<Eigen::Vector3d> moved(points);
  const double a = 0.15 * std::sin(2.0 * M_PI * t);
  for (Eigen::Vector3d &x : moved) {
    const double bump = std::sin(M_PI * x.x() / lx) * std::sin(M_PI * x.y() / ly);
    x.x() += a * lx / 8.0 * bump * std::cos(M_PI * x.y() / ly);
    x.y() += a * ly / 8.0 * bump;
  }
  return moved;
}

config::CaseConfig uniformFlowCase(const mesh::PolyMesh &mesh, config::SchemesConfig::Time time)
{
  config::CaseConfig c = testing::caseFor(mesh, 0.01, 0.02);
  c.schemes.time = time;
  auto &in = c.boundary["left"];
  in.velocity.type = config::VelocityBc::Type::FixedValue;
  in.velocity.value = Eigen::Vector3d(1.0, 0.0, 0.0);
  auto &out = c.boundary["right"];
  out.velocity.type = config::VelocityBc::Type::ZeroGradient;
  out.pressure.type = config::PressureBc::Type::FixedValue;
  for (const char *wall : {"bottom", "top"}) {
    c.boundary[wall].velocity.type = config::VelocityBc::Type::Slip;
    c.boundary[wall].pressure.type = config::PressureBc::Type::Slip;
  }
  return c;
}

/// Laplacian motion (1/r from the bottom) with the box's left and right fixed and the
/// given types on its top and bottom.
config::MotionConfig motionFromBottom(const config::CaseConfig &c, config::MotionBc::Type top,
                                      config::MotionBc::Type bottom)
{
  config::MotionConfig motion;
  motion.diffusivity = config::MotionConfig::Diffusivity::InverseDistance;
  motion.distancePatches = {"bottom"};
  motion.solver = c.pressureSolver;
  motion.boundary["left"].type = config::MotionBc::Type::Fixed;
  motion.boundary["right"].type = config::MotionBc::Type::Fixed;
  motion.boundary["top"].type = top;
  motion.boundary["bottom"].type = bottom;
  return motion;
}

/// The box's top sliding and its bottom oscillating with @p amplitude at @p frequency,
/// wavelength 2.
config::MotionConfig oscillatingBottom(const config::CaseConfig &c, const Eigen::Vector3d &amplitude, double frequency)
{
  config::MotionConfig motion = motionFromBottom(c, config::MotionBc::Type::Slip, config::MotionBc::Type::Oscillating);
  auto &bottom = motion.boundary["bottom"];
  bottom.amplitude = amplitude;
  bottom.frequency = frequency;
  bottom.wavelength = 2.0;
  return motion;
}

class UniformFlowOnMovingMesh : public ::testing::TestWithParam<config::SchemesConfig::Time> {};

TEST_P(UniformFlowOnMovingMesh, StaysUniformToRoundOff)
{
  for (const auto flux :
       {config::PimpleConfig::ConvectingFlux::OldTime, config::PimpleConfig::ConvectingFlux::Extrapolated}) {
    SCOPED_TRACE(flux == config::PimpleConfig::ConvectingFlux::OldTime ? "old-time flux" : "extrapolated flux");
    mesh::PolyMesh mesh = box2d(16, 8, 2.0, 1.0, 0.1, {{"left", "right", "bottom", "top"},
                                                      {mesh::PatchType::Patch, mesh::PatchType::Patch,
                                                       mesh::PatchType::Patch, mesh::PatchType::Patch}});
    const std::vector<Eigen::Vector3d> original = mesh.points();
    config::CaseConfig c = uniformFlowCase(mesh, GetParam());
    c.pimple.convectingFlux = flux;
    PimpleSolver solver(c, std::move(mesh));
    solver.setInitialVelocity(Eigen::Vector3d(1.0, 0.0, 0.0));
    double worstU = 0.0, worstP = 0.0, largestMove = 0.0;
    for (int step = 0; step < 40; ++step) {
      solver.preSolve(0.02);
      const std::vector<Eigen::Vector3d> x = deformed(original, 2.0, 1.0, solver.time());
      solver.movePoints(x);
      solver.solve();
      solver.postSolve();
      for (std::size_t i = 0; i < x.size(); ++i)
        largestMove = std::max(largestMove, (x[i] - original[i]).norm());
      for (const Eigen::Vector3d &u : solver.velocity().cells())
        worstU = std::max(worstU, (u - Eigen::Vector3d(1.0, 0.0, 0.0)).norm());
      for (double p : solver.pressure().cells())
        worstP = std::max(worstP, std::abs(p));
    }
    std::printf("largest point motion %.3f, worst |U - U0| %.3e, |p| %.3e\n", largestMove, worstU, worstP);
    EXPECT_GT(largestMove, 0.02);
    EXPECT_LT(worstU, 1e-11);
    EXPECT_LT(worstP, 1e-11);
  }
}

TEST_P(UniformFlowOnMovingMesh, StaysUniformUnderLaplacianMotionFromAnOscillatingPatch)
{
  mesh::PolyMesh mesh = box2d(20, 10, 2.0, 1.0, 0.1, {{"left", "right", "bottom", "top"},
                                                     {mesh::PatchType::Patch, mesh::PatchType::Patch,
                                                      mesh::PatchType::Patch, mesh::PatchType::Patch}});
  config::CaseConfig c = uniformFlowCase(mesh, GetParam());
  // The bottom slides along itself: the box keeps its shape.
  c.motion = oscillatingBottom(c, Eigen::Vector3d(0.08, 0.0, 0.0), 1.0);
  PimpleSolver solver(c, std::move(mesh));
  const std::vector<Eigen::Vector3d> original = solver.mesh().points();
  solver.setInitialVelocity(Eigen::Vector3d(1.0, 0.0, 0.0));
  double worstU = 0.0, largestMove = 0.0;
  for (int step = 0; step < 30; ++step) {
    solver.preSolve(0.02);
    solver.solve();
    solver.postSolve();
    for (std::size_t i = 0; i < original.size(); ++i)
      largestMove = std::max(largestMove, (solver.mesh().points()[i] - original[i]).norm());
    for (const Eigen::Vector3d &u : solver.velocity().cells())
      worstU = std::max(worstU, (u - Eigen::Vector3d(1.0, 0.0, 0.0)).norm());
  }
  std::printf("largest point motion %.3f, worst |U - U0| %.3e\n", largestMove, worstU);
  EXPECT_GT(largestMove, 0.05);
  EXPECT_LT(worstU, 1e-11);
}

TEST(PimpleSolver, InterfaceQueriesMoveACoupledPatchAndGiveItsTractions)
{
  mesh::PolyMesh mesh = box2d(16, 8, 2.0, 1.0, 0.1);
  config::CaseConfig c = poiseuilleCase(mesh, 1.0);
  {
    PimpleSolver still(c, box2d(4, 2, 2.0, 1.0, 0.1));
    EXPECT_THROW(still.setPatchDisplacement("bottom", {}), FluidError) << "no mesh motion";
  }
  c.motion = motionFromBottom(c, config::MotionBc::Type::Fixed, config::MotionBc::Type::Coupled);
  PimpleSolver solver(c, std::move(mesh));
  const std::vector<Eigen::Vector3d> x0 = solver.patchPoints("bottom");
  std::vector<Eigen::Vector3d> d;
  for (const Eigen::Vector3d &x : x0)
    d.emplace_back(0.0, 0.05 * std::sin(M_PI * x.x() / 2.0), 0.0);
  solver.setPatchDisplacement("bottom", d);
  EXPECT_THROW(solver.setPatchDisplacement("top", d), FluidError) << "top is fixed, not coupled";
  EXPECT_THROW(solver.setPatchDisplacement("bottom", {Eigen::Vector3d::Zero()}), FluidError) << "count";
  for (int step = 0; step < 3; ++step) {
    solver.preSolve(0.05);
    solver.solve();
    solver.postSolve();
  }
  const std::vector<Eigen::Vector3d> x1 = solver.patchPoints("bottom");
  ASSERT_EQ(x1.size(), x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i)
    EXPECT_LT((x1[i] - x0[i] - d[i]).norm(), 1e-15) << "bottom point " << i;
  // The tractions integrate to the patch force.
  const std::vector<Eigen::Vector3d> t = solver.faceTractions("bottom");
  const std::vector<Eigen::Vector3d> s = solver.patchFaceAreas("bottom");
  ASSERT_EQ(t.size(), s.size());
  ASSERT_EQ(solver.patchFaceCentres("bottom").size(), s.size());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t f = 0; f < t.size(); ++f)
    sum += t[f] * s[f].norm();
  const Force f = solver.force({"bottom"});
  EXPECT_LT((sum - f.total()).norm(), 1e-10 * f.total().norm()) << sum.transpose() << " vs " << f.total().transpose();
  EXPECT_GT(f.total().norm(), 0.0);

  // Save and restore with the mesh motion: the repeated steps give the same bits.
  const FlowState saved = solver.saveState();
  auto twoSteps = [&](double amplitude) {
    std::vector<Eigen::Vector3d> dd(d);
    for (Eigen::Vector3d &v : dd)
      v *= amplitude;
    solver.setPatchDisplacement("bottom", dd);
    for (int step = 0; step < 2; ++step) {
      solver.preSolve(0.05);
      solver.solve();
      solver.postSolve();
    }
  };
  twoSteps(1.5);
  const std::vector<Eigen::Vector3d> u1 = solver.velocity().cells(), p1 = solver.mesh().points();
  solver.restoreState(saved);
  EXPECT_EQ(solver.patchPoints("bottom"), x1);
  twoSteps(1.5);
  EXPECT_EQ(solver.velocity().cells(), u1);
  EXPECT_EQ(solver.mesh().points(), p1);
}

TEST(PimpleSolver, ACoupledPatchHeldAtZeroLeavesTheMeshStatic)
{
  // The flow computed alone with the structure held (couplet-fluid CASE.yml --end-time T,
  // a `coupled` patch that nobody moves): no motion solve and no geometry update, the same
  // steps as on a static mesh, until the patch is displaced.
  mesh::PolyMesh mesh = box2d(16, 8, 2.0, 1.0, 0.1);
  config::CaseConfig fixedCase = poiseuilleCase(mesh, 1.0);
  PimpleSolver fixedMesh(fixedCase, box2d(16, 8, 2.0, 1.0, 0.1));
  config::CaseConfig c = fixedCase;
  c.motion = motionFromBottom(c, config::MotionBc::Type::Fixed, config::MotionBc::Type::Coupled);
  PimpleSolver held(c, std::move(mesh));
  const std::vector<Eigen::Vector3d> x0 = held.mesh().points();
  for (int step = 0; step < 3; ++step) {
    for (PimpleSolver *s : {&fixedMesh, &held}) {
      s->preSolve(0.05);
      s->solve();
      s->postSolve();
    }
    EXPECT_EQ(held.report().motionSeconds, 0.0) << "step " << step;
  }
  EXPECT_EQ(held.mesh().points(), x0);
  EXPECT_FALSE(held.saveState().moving);
  EXPECT_EQ(held.velocity().cells(), fixedMesh.velocity().cells());
  EXPECT_EQ(held.pressure().cells(), fixedMesh.pressure().cells());
  // Released: the patch moves the mesh from the next step on.
  std::vector<Eigen::Vector3d> d;
  for (const Eigen::Vector3d &x : held.patchPoints("bottom"))
    d.emplace_back(0.0, 0.02 * std::sin(M_PI * x.x() / 2.0), 0.0);
  held.setPatchDisplacement("bottom", d);
  held.preSolve(0.05);
  held.solve();
  held.postSolve();
  EXPECT_TRUE(held.saveState().moving);
  EXPECT_NE(held.mesh().points(), x0);
}

INSTANTIATE_TEST_SUITE_P(TimeSchemes, UniformFlowOnMovingMesh,
                         ::testing::Values(config::SchemesConfig::Time::Euler, config::SchemesConfig::Time::Backward));

TEST(PimpleSolver, RestoredStateRepeatsTheStepsBitForBit)
{
  mesh::PolyMesh mesh = box2d(12, 6, 2.0, 1.0, 0.1);
  const std::vector<Eigen::Vector3d> original = mesh.points();
  config::CaseConfig c = poiseuilleCase(mesh, 1.0);
  PimpleSolver solver(c, std::move(mesh));
  auto run = [&](int steps) {
    for (int i = 0; i < steps; ++i) {
      solver.preSolve(0.01 * (1.0 + 0.1 * i));
      solver.movePoints(deformed(original, 2.0, 1.0, solver.time()));
      solver.solve();
      solver.postSolve();
    }
  };
  run(4);
  const FlowState saved = solver.saveState();
  run(3);
  const std::vector<Eigen::Vector3d> u1 = solver.velocity().cells();
  const std::vector<double> p1 = solver.pressure().cells();
  const std::vector<Eigen::Vector3d> x1 = solver.mesh().points();
  const double t1 = solver.time();
  solver.restoreState(saved);
  run(3);
  EXPECT_EQ(solver.time(), t1);
  EXPECT_EQ(solver.velocity().cells(), u1);
  EXPECT_EQ(solver.pressure().cells(), p1);
  EXPECT_EQ(solver.mesh().points(), x1);
}

TEST(PimpleSolver, RestoreCopiesTheSavedGeometryAsARecomputeWouldGiveIt)
{
  // saveState() of a moved mesh keeps its geometry, and restoreState() copies it back
  // instead of computing it from the points (once per coupling iteration); a state without
  // it (as read from a restart file) recomputes. Both give the same mesh to the bit.
  mesh::PolyMesh mesh = box2d(12, 6, 2.0, 1.0, 0.1);
  const std::vector<Eigen::Vector3d> original = mesh.points();
  config::CaseConfig c = poiseuilleCase(mesh, 1.0);
  c.schemes.gradient = config::SchemesConfig::Gradient::LeastSquares;
  PimpleSolver solver(c, std::move(mesh));
  auto step = [&] {
    solver.preSolve(0.01);
    solver.movePoints(deformed(original, 2.0, 1.0, solver.time()));
    solver.solve();
    solver.postSolve();
  };
  step();
  step();
  const FlowState saved = solver.saveState();
  ASSERT_NE(saved.geometry, nullptr);
  EXPECT_EQ(saved.geometry->mesh.points, saved.points);
  const mesh::PolyMesh atSave = solver.mesh();
  const std::vector<double> weights = solver.geometry().weights();
  const std::vector<double> deltas = solver.geometry().deltaCoeffs();
  const std::vector<Eigen::Vector3d> corrections = solver.geometry().correctionVectors();
  FlowState bare = saved;
  bare.geometry.reset();
  std::vector<std::vector<double>> pressures;
  for (const FlowState *s : std::vector<const FlowState *>{&saved, &bare}) {
    step();
    solver.restoreState(*s);
    EXPECT_EQ(solver.mesh().points(), atSave.points());
    EXPECT_EQ(solver.mesh().faceAreas(), atSave.faceAreas());
    EXPECT_EQ(solver.mesh().faceCentres(), atSave.faceCentres());
    EXPECT_EQ(solver.mesh().cellCentres(), atSave.cellCentres());
    EXPECT_EQ(solver.mesh().cellVolumes(), atSave.cellVolumes());
    EXPECT_EQ(solver.geometry().weights(), weights);
    EXPECT_EQ(solver.geometry().deltaCoeffs(), deltas);
    EXPECT_EQ(solver.geometry().correctionVectors(), corrections);
    step();
    pressures.push_back(solver.pressure().cells());
  }
  EXPECT_EQ(pressures[0], pressures[1]); // the least-squares vectors too
  // A snapshot of other points is not used: the mesh is recomputed from the state's points.
  FlowState stale = saved;
  stale.points = original;
  solver.restoreState(stale);
  EXPECT_EQ(solver.mesh().points(), original);
  EXPECT_EQ(solver.mesh().cellVolumes(), mesh::PolyMesh(box2d(12, 6, 2.0, 1.0, 0.1)).cellVolumes());
}

TEST(PimpleSolver, AFreshSolverRestoredFromAStateRepeatsTheStepsBitForBit)
{
  // What a restart does: a new solver on the mesh as read gets the state of another one
  // that has run (Laplacian motion from an oscillating wall, moving-wall velocities); the
  // steps after it are those of the first solver, to the bit.
  mesh::PolyMesh mesh = box2d(16, 8, 2.0, 1.0, 0.1);
  config::CaseConfig c = poiseuilleCase(mesh, 1.0);
  c.motion = oscillatingBottom(c, Eigen::Vector3d(0.0, 0.05, 0.0), 2.0);
  const mesh::PolyMesh asRead = mesh;
  PimpleSolver first(c, std::move(mesh));
  auto steps = [](PimpleSolver &solver, int n) {
    for (int i = 0; i < n; ++i) {
      solver.preSolve(0.02);
      solver.solve();
      solver.postSolve();
    }
  };
  steps(first, 4);
  const FlowState saved = first.saveState();
  {
    PimpleSolver probe(c, asRead);
    probe.restoreState(saved);
    EXPECT_EQ(probe.mesh().faceAreas(), first.mesh().faceAreas());
    EXPECT_EQ(probe.mesh().faceCentres(), first.mesh().faceCentres());
    EXPECT_EQ(probe.mesh().cellCentres(), first.mesh().cellCentres());
    EXPECT_EQ(probe.mesh().cellVolumes(), first.mesh().cellVolumes());
    EXPECT_EQ(probe.geometry().weights(), first.geometry().weights());
    EXPECT_EQ(probe.geometry().deltaCoeffs(), first.geometry().deltaCoeffs());
    EXPECT_EQ(probe.velocity().boundary(), first.velocity().boundary());
    EXPECT_EQ(probe.force({"bottom"}).total(), first.force({"bottom"}).total());
  }
  steps(first, 3);
  PimpleSolver second(c, asRead);
  second.restoreState(saved);
  steps(second, 3);
  EXPECT_EQ(second.time(), first.time());
  EXPECT_EQ(second.mesh().points(), first.mesh().points());
  EXPECT_EQ(second.velocity().cells(), first.velocity().cells());
  EXPECT_EQ(second.pressure().cells(), first.pressure().cells());
  EXPECT_EQ(second.flux(), first.flux());
}

/// A channel 2 x 1 (24 x 12 cells, a bump in the bottom wall so that the flow turns) with
/// the parabolic inflow ramped up smoothly over 0.5 s, to t = 0.6 s, Re 100, with one outer
/// corrector against the same steps with the outer correctors converged: the splitting
/// error of the step, max |U - U_converged| at the end.
double splittingError(config::PimpleConfig::ConvectingFlux flux, double dt)
{
  auto run = [&](int outer) {
    mesh::PolyMesh mesh = box2d(24, 12, 2.0, 1.0, 0.1, {}, [](const Eigen::Vector3d &x) {
      const double bump = 0.25 * std::exp(-20.0 * (x.x() - 0.7) * (x.x() - 0.7));
      return Eigen::Vector3d(x.x(), x.y() + bump * (1.0 - x.y()), x.z());
    });
    config::CaseConfig c = poiseuilleCase(mesh, 1.0);
    c.boundary["left"].velocity.ramp = 0.5;
    c.pimple.outerCorrectors = outer;
    c.pimple.convectingFlux = flux;
    if (outer > 1) {
      c.pimple.velocityResidualControl = 1e-9;
      c.pimple.pressureResidualControl = 1e-9;
    }
    PimpleSolver solver(c, std::move(mesh));
    const int steps = static_cast<int>(std::lround(0.6 / dt));
    for (int i = 0; i < steps; ++i) {
      solver.preSolve(dt);
      solver.solve();
      solver.postSolve();
    }
    return solver.velocity().cells();
  };
  const std::vector<Eigen::Vector3d> one = run(1), converged = run(40);
  double worst = 0.0;
  for (std::size_t i = 0; i < one.size(); ++i)
    worst = std::max(worst, (one[i] - converged[i]).norm());
  return worst;
}

TEST(PimpleSolver, ExtrapolatedConvectingFluxCutsTheSplittingErrorOfOneOuterCorrector)
{
  using F = config::PimpleConfig::ConvectingFlux;
  const double old1 = splittingError(F::OldTime, 0.02), old2 = splittingError(F::OldTime, 0.01);
  const double ext1 = splittingError(F::Extrapolated, 0.02), ext2 = splittingError(F::Extrapolated, 0.01);
  std::printf("splitting error at dt 0.02, 0.01: old-time %.3e %.3e (ratio %.2f), extrapolated %.3e %.3e (ratio %.2f)\n",
              old1, old2, old1 / old2, ext1, ext2, ext1 / ext2);
  // Measured: old-time 3.93e-2, 1.98e-2 (first order); extrapolated 5.5e-3, 2.5e-3: seven
  // to eight times smaller, but still about first order (ratio 2.2): some part of the step
  // other than the convecting flux and the explicit terms lags by a step.
  EXPECT_GT(old1 / old2, 1.6) << "old-time flux: first order";
  EXPECT_LT(old1 / old2, 2.6);
  EXPECT_GT(ext1 / ext2, 1.8) << "extrapolated flux: at least first order";
  EXPECT_LT(ext1, 0.25 * old1);
  EXPECT_LT(ext2, 0.25 * old2);
}

} // namespace
} // namespace couplet::fluid::flow

// SPDX-License-Identifier: LGPL-3.0-or-later
// readCase on valid files: data/cases/full.yml (every key, none at its default) field by
// field, data/cases/minimal.yml (every default), the shorthand forms and anchors, paths.
#include "CaseTestSupport.hpp"

#include "config/CaseReader.hpp"

#include <gtest/gtest.h>

namespace couplet::fluid::config {
namespace {

using namespace testing;
using Eigen::Vector3d;

void expectLine(const SourceLine &where, const std::string &file, int line)
{
  EXPECT_EQ(where.file, file);
  EXPECT_EQ(where.line, line);
}

void expectVector(const Vector3d &v, const Vector3d &expected)
{
  EXPECT_LT((v - expected).norm(), 1e-15) << v.transpose() << " vs " << expected.transpose();
}

TEST(CaseReader, FullCaseEveryField)
{
  const std::string path = casePath("full.yml");
  const CaseConfig c = readCase(path);
  EXPECT_EQ(c.file, path);

  EXPECT_EQ(c.mesh.file, dataPath("gmsh/channel_41.msh").string());
  EXPECT_EQ(c.mesh.scale, 2.0);
  EXPECT_EQ(c.mesh.patchTypes, (std::map<std::string, std::string>{{"walls", "wall"}, {"frontAndBack", "empty"}}));
  expectLine(c.mesh.patchTypeLines.at("walls"), path, 6);
  expectLine(c.mesh.where, path, 3);

  EXPECT_EQ(c.fluid.density, 1500.0);
  EXPECT_EQ(c.fluid.viscosity, 1e-3);
  expectLine(c.fluid.where, path, 7);

  EXPECT_EQ(c.time.start, 0.5);
  EXPECT_EQ(c.time.end, 10.0);
  EXPECT_EQ(c.time.step, 0.001);
  expectLine(c.time.where, path, 10);

  EXPECT_EQ(c.schemes.time, SchemesConfig::Time::Euler);
  EXPECT_EQ(c.schemes.convection, SchemesConfig::Convection::LimitedLinear);
  EXPECT_EQ(c.schemes.limitedLinearCoefficient, 0.5);
  EXPECT_EQ(c.schemes.gradient, SchemesConfig::Gradient::LeastSquares);
  EXPECT_EQ(c.schemes.laplacianLimiter, 0.33);
  EXPECT_EQ(c.schemes.gradientLimiter, 0.5);
  expectVector(c.initialVelocity, Vector3d(0.5, 0.25, 0.0));
  EXPECT_EQ(c.initialPressure, 2.5);
  expectLine(c.schemes.where, path, 11);

  EXPECT_EQ(c.pimple.outerCorrectors, 3);
  EXPECT_EQ(c.pimple.correctors, 4);
  EXPECT_EQ(c.pimple.nonOrthogonalCorrectors, 1);
  EXPECT_FALSE(c.pimple.momentumPredictor);
  EXPECT_EQ(c.pimple.convectingFlux, PimpleConfig::ConvectingFlux::Extrapolated);
  EXPECT_EQ(c.pimple.velocityRelaxation, 0.7);
  EXPECT_EQ(c.pimple.pressureRelaxation, 0.3);
  EXPECT_EQ(c.pimple.velocityResidualControl, 1e-4);
  EXPECT_EQ(c.pimple.pressureResidualControl, 1e-3);
  EXPECT_EQ(c.pimple.referenceCell, 7);
  EXPECT_EQ(c.pimple.referenceValue, 2.5);
  expectLine(c.pimple.where, path, 18);

  using S = LinearSolverConfig;
  EXPECT_EQ(c.pressureSolver.method, S::Method::Pcg);
  EXPECT_EQ(c.pressureSolver.preconditioner, S::Preconditioner::Amg);
  EXPECT_EQ(c.pressureSolver.tolerance, 1e-7);
  EXPECT_EQ(c.pressureSolver.relativeTolerance, 0.05);
  EXPECT_EQ(c.pressureSolver.maxIterations, 200);
  expectLine(c.pressureSolver.where, path, 29);
  // p-final: two keys given, relative-tolerance its own default 0, the rest from p
  EXPECT_EQ(c.pressureFinalSolver.method, S::Method::Pcg);
  EXPECT_EQ(c.pressureFinalSolver.preconditioner, S::Preconditioner::Jacobi);
  EXPECT_EQ(c.pressureFinalSolver.tolerance, 1e-9);
  EXPECT_EQ(c.pressureFinalSolver.relativeTolerance, 0.0);
  EXPECT_EQ(c.pressureFinalSolver.maxIterations, 200);
  expectLine(c.pressureFinalSolver.where, path, 30);
  EXPECT_EQ(c.velocitySolver.method, S::Method::BiCgStab);
  EXPECT_EQ(c.velocitySolver.preconditioner, S::Preconditioner::Jacobi);
  EXPECT_EQ(c.velocitySolver.tolerance, 1e-9);
  EXPECT_EQ(c.velocitySolver.relativeTolerance, 0.2);
  EXPECT_EQ(c.velocitySolver.maxIterations, 50);
  expectLine(c.velocitySolver.where, path, 31);
  EXPECT_EQ(c.velocityFinalSolver.method, S::Method::BiCgStab);
  EXPECT_EQ(c.velocityFinalSolver.preconditioner, S::Preconditioner::None);
  EXPECT_EQ(c.velocityFinalSolver.tolerance, 1e-10);
  EXPECT_EQ(c.velocityFinalSolver.relativeTolerance, 0.01);
  EXPECT_EQ(c.velocityFinalSolver.maxIterations, 60);
  expectLine(c.velocityFinalSolver.where, path, 32);

  ASSERT_EQ(c.boundary.size(), 4u);
  const PatchBc &inlet = c.boundary.at("inlet");
  expectLine(inlet.where, path, 34);
  EXPECT_EQ(inlet.velocity.type, VelocityBc::Type::ParabolicInflow);
  EXPECT_EQ(inlet.velocity.mean, 2.0);
  expectVector(inlet.velocity.direction, Vector3d::UnitX()); // [2, 0, 0] normalised
  expectVector(inlet.velocity.across, Vector3d::UnitY());    // [0, 3, 0] normalised
  EXPECT_EQ(inlet.velocity.from, 0.1);
  EXPECT_EQ(inlet.velocity.to, 0.41);
  EXPECT_EQ(inlet.velocity.ramp, 2.0);
  expectLine(inlet.velocity.where, path, 35);
  EXPECT_EQ(inlet.pressure.type, PressureBc::Type::ZeroGradient);
  expectLine(inlet.pressure.where, path, 36);
  const PatchBc &outlet = c.boundary.at("outlet");
  EXPECT_EQ(outlet.velocity.type, VelocityBc::Type::ZeroGradient);
  EXPECT_EQ(outlet.pressure.type, PressureBc::Type::FixedValue);
  EXPECT_EQ(outlet.pressure.value, -1.5);
  expectLine(outlet.where, path, 37);
  expectLine(outlet.pressure.where, path, 37);
  const PatchBc &walls = c.boundary.at("walls");
  EXPECT_EQ(walls.velocity.type, VelocityBc::Type::FixedValue);
  expectVector(walls.velocity.value, Vector3d(1, 0, 0.5)); // not normalised
  EXPECT_EQ(walls.pressure.type, PressureBc::Type::Slip);
  const PatchBc &frontAndBack = c.boundary.at("frontAndBack");
  EXPECT_EQ(frontAndBack.velocity.type, VelocityBc::Type::Empty);
  EXPECT_EQ(frontAndBack.pressure.type, PressureBc::Type::Empty);
  expectLine(frontAndBack.where, path, 39);

  ASSERT_TRUE(c.motion.has_value());
  const MotionConfig &m = *c.motion;
  EXPECT_EQ(m.diffusivity, MotionConfig::Diffusivity::QuadraticInverseDistance);
  EXPECT_EQ(m.discretisation, MotionConfig::Discretisation::InitialMesh);
  EXPECT_EQ(m.distancePatches, (std::vector<std::string>{"walls", "inlet"}));
  ASSERT_EQ(m.boundary.size(), 4u);
  EXPECT_EQ(m.boundary.at("walls").type, MotionBc::Type::Coupled);
  expectLine(m.boundary.at("walls").where, path, 45);
  EXPECT_EQ(m.boundary.at("inlet").type, MotionBc::Type::Fixed);
  const MotionBc &oscillating = m.boundary.at("outlet");
  EXPECT_EQ(oscillating.type, MotionBc::Type::Oscillating);
  expectVector(oscillating.amplitude, Vector3d(0.01, 0, 0));
  EXPECT_EQ(oscillating.frequency, 2.0);
  EXPECT_EQ(oscillating.wavelength, 0.5);
  expectVector(oscillating.waveDirection, Vector3d::UnitZ());
  expectLine(oscillating.where, path, 47);
  EXPECT_EQ(m.boundary.at("frontAndBack").type, MotionBc::Type::Empty);
  EXPECT_EQ(m.solver.method, S::Method::BiCgStab);
  EXPECT_EQ(m.solver.preconditioner, S::Preconditioner::Dilu);
  EXPECT_EQ(m.solver.tolerance, 1e-7);
  EXPECT_EQ(m.solver.relativeTolerance, 0.001);
  EXPECT_EQ(m.solver.maxIterations, 300);
  expectLine(m.solver.where, path, 49);
  expectLine(m.where, path, 40);

  EXPECT_EQ(c.output.directory, dataPath("cases/out/run1").string());
  EXPECT_EQ(c.output.vtuInterval, 0.1);
  EXPECT_EQ(c.output.restartInterval, 0.5);
  EXPECT_EQ(c.output.forces, (std::map<std::string, std::vector<std::string>>{{"obstacle", {"walls"}},
                                                                               {"inflow", {"inlet"}}}));
  expectLine(c.output.where, path, 50);

  // every key's line, by dotted path, and the fallback to the parent for one not written
  expectLine(c.lineOf("pimple.relaxation.p"), path, 24);
  expectLine(c.lineOf("boundary"), path, 33);
  expectLine(c.lineOf("output.forces.inflow"), path, 54);
  expectLine(c.lineOf("mesh-motion.distance-patches"), path, 42);
  expectLine(c.lineOf("solvers.p-final.method"), path, 30);
  expectLine(c.lineOf("no-such-section.key"), path, 1);
}

TEST(CaseReader, DefaultsAreTheDeclaredOnesAndTheStructs)
{
  const std::string path = casePath("minimal.yml");
  const CaseConfig c = readCase(path);
  EXPECT_EQ(c.mesh.file, dataPath("cavity").string());
  EXPECT_EQ(c.mesh.scale, 1.0);
  EXPECT_TRUE(c.mesh.patchTypes.empty());

  EXPECT_EQ(c.time.start, 0.0);
  const SchemesConfig schemes;
  EXPECT_EQ(c.schemes.time, schemes.time);
  EXPECT_EQ(c.schemes.convection, schemes.convection);
  EXPECT_EQ(c.schemes.limitedLinearCoefficient, schemes.limitedLinearCoefficient);
  EXPECT_EQ(c.schemes.gradient, schemes.gradient);
  EXPECT_EQ(c.schemes.laplacianLimiter, schemes.laplacianLimiter);
  EXPECT_EQ(c.schemes.gradientLimiter, schemes.gradientLimiter);
  EXPECT_EQ(c.initialVelocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(c.initialPressure, 0.0);
  const PimpleConfig pimple;
  EXPECT_EQ(c.pimple.outerCorrectors, pimple.outerCorrectors);
  EXPECT_EQ(c.pimple.correctors, pimple.correctors);
  EXPECT_EQ(c.pimple.nonOrthogonalCorrectors, pimple.nonOrthogonalCorrectors);
  EXPECT_EQ(c.pimple.momentumPredictor, pimple.momentumPredictor);
  EXPECT_EQ(c.pimple.velocityRelaxation, pimple.velocityRelaxation);
  EXPECT_EQ(c.pimple.pressureRelaxation, pimple.pressureRelaxation);
  EXPECT_EQ(c.pimple.velocityResidualControl, pimple.velocityResidualControl);
  EXPECT_EQ(c.pimple.pressureResidualControl, pimple.pressureResidualControl);
  EXPECT_EQ(c.pimple.referenceCell, pimple.referenceCell);
  EXPECT_EQ(c.pimple.referenceValue, pimple.referenceValue);

  using S = LinearSolverConfig;
  auto expectSolver = [](const S &s, S::Method m, S::Preconditioner p, double tol, double rel) {
    EXPECT_EQ(s.method, m);
    EXPECT_EQ(s.preconditioner, p);
    EXPECT_EQ(s.tolerance, tol);
    EXPECT_EQ(s.relativeTolerance, rel);
    EXPECT_EQ(s.maxIterations, 1000);
  };
  expectSolver(c.pressureSolver, S::Method::Pcg, S::Preconditioner::Dic, 1e-6, 0.01);
  expectSolver(c.pressureFinalSolver, S::Method::Pcg, S::Preconditioner::Dic, 1e-6, 0.0);
  expectSolver(c.velocitySolver, S::Method::BiCgStab, S::Preconditioner::Dilu, 1e-8, 0.1);
  expectSolver(c.velocityFinalSolver, S::Method::BiCgStab, S::Preconditioner::Dilu, 1e-8, 0.0);

  EXPECT_EQ(c.boundary.at("fixedWalls").velocity.type, VelocityBc::Type::NoSlip);
  EXPECT_EQ(c.boundary.at("fixedWalls").pressure.type, PressureBc::Type::ZeroGradient);
  EXPECT_EQ(c.boundary.at("fixedWalls").pressure.where.line, 7);
  EXPECT_FALSE(c.motion.has_value());
  const OutputConfig output;
  EXPECT_EQ(c.output.directory, dataPath("cases/" + output.directory).string());
  EXPECT_EQ(c.output.vtuInterval, output.vtuInterval);
  EXPECT_TRUE(c.output.forces.empty());
  // sections left out: the first line of the file
  EXPECT_EQ(c.schemes.where.line, 1);
  EXPECT_EQ(c.pressureFinalSolver.where.line, 1);
  EXPECT_EQ(c.output.where.line, 1);
}

TEST(CaseReader, MotionDefaults)
{
  const CaseConfig c = readCase(writeFile(requiredSections() + "mesh-motion:\n  distance-patches: walls\n"
                                                              "  boundary: {walls: {type: oscillating, "
                                                              "amplitude: [0, 1, 0], frequency: 3}}\n"));
  ASSERT_TRUE(c.motion);
  const MotionConfig defaults;
  EXPECT_EQ(c.motion->diffusivity, defaults.diffusivity);
  EXPECT_EQ(c.motion->discretisation, MotionConfig::Discretisation::CurrentMesh);
  EXPECT_EQ(c.motion->distancePatches, std::vector<std::string>{"walls"}); // one name without brackets
  const MotionBc &walls = c.motion->boundary.at("walls");
  EXPECT_EQ(walls.wavelength, 0.0);
  expectVector(walls.waveDirection, Vector3d::UnitX());
  EXPECT_EQ(c.motion->solver.method, LinearSolverConfig::Method::Pcg);
  EXPECT_EQ(c.motion->solver.preconditioner, LinearSolverConfig::Preconditioner::Dic);
  EXPECT_EQ(c.motion->solver.tolerance, 1e-8);
  EXPECT_EQ(c.motion->solver.relativeTolerance, 0.0);
  EXPECT_EQ(c.motion->solver.maxIterations, 1000);
  EXPECT_EQ(c.motion->where.line, 5);
}

TEST(CaseReader, ParabolicInflowDefaults)
{
  const CaseConfig c = readCase(writeFile("mesh: {file: m.msh}\nfluid: {density: 1, viscosity: 1}\n"
                                          "time: {end: 1, step: 1}\n"
                                          "boundary: {in: {velocity: {type: parabolic-inflow, mean: 3, to: 0.5}}}\n"));
  const VelocityBc &v = c.boundary.at("in").velocity;
  EXPECT_EQ(v.mean, 3.0);
  expectVector(v.direction, Vector3d::UnitX());
  expectVector(v.across, Vector3d::UnitY());
  EXPECT_EQ(v.from, 0.0);
  EXPECT_EQ(v.to, 0.5);
  EXPECT_EQ(v.ramp, 0.0);
}

TEST(CaseReader, ShorthandsAnchorsAndUniformDiffusivity)
{
  const std::string path = casePath("shorthand.yml");
  const CaseConfig c = readCase(path);
  const PatchBc &outlet = c.boundary.at("outlet");
  EXPECT_EQ(outlet.velocity.type, VelocityBc::Type::Slip);
  EXPECT_EQ(outlet.pressure.type, PressureBc::Type::Slip);
  EXPECT_EQ(outlet.velocity.where.line, 8);
  const PatchBc &inlet = c.boundary.at("inlet");
  EXPECT_EQ(inlet.velocity.type, VelocityBc::Type::FixedValue);
  expectVector(inlet.velocity.value, Vector3d(1, 0, 0));
  EXPECT_EQ(c.boundary.at("frontAndBack").pressure.type, PressureBc::Type::Empty);
  ASSERT_TRUE(c.motion);
  EXPECT_EQ(c.motion->diffusivity, MotionConfig::Diffusivity::Uniform);
  EXPECT_TRUE(c.motion->distancePatches.empty());
  EXPECT_EQ(c.motion->boundary.at("inlet").type, MotionBc::Type::Slip);
  EXPECT_EQ(c.motion->boundary.at("walls").type, MotionBc::Type::Oscillating);

  // an alias shares the entry: both patches read the same, each with its own line
  const CaseConfig shared = readCase(writeFile(requiredSections().substr(0, requiredSections().rfind("boundary")) +
                                               "boundary:\n"
                                               "  top: &wall {velocity: {type: fixed-value, value: [0, 0, 2]}}\n"
                                               "  bottom: *wall\n"));
  expectVector(shared.boundary.at("bottom").velocity.value, Vector3d(0, 0, 2));
  EXPECT_EQ(shared.boundary.at("top").where.line, 5);
  EXPECT_EQ(shared.boundary.at("bottom").where.line, 6);
}

TEST(CaseReader, EmptyVelocityMakesThePressureEmpty)
{
  const CaseConfig c = readCase(writeFile(requiredSections() + "\n"));
  EXPECT_EQ(c.boundary.at("walls").pressure.type, PressureBc::Type::ZeroGradient);
  const CaseConfig e = readCase(writeFile("mesh: {file: a.msh}\nfluid: {density: 1, viscosity: 1}\n"
                                          "time: {end: 1, step: 1}\nboundary: {front: {velocity: empty}}\n"));
  EXPECT_EQ(e.boundary.at("front").pressure.type, PressureBc::Type::Empty);
}

TEST(CaseReader, NumbersAndBooleansInTheirYamlForms)
{
  const CaseConfig c = readCase(writeFile(requiredSections() +
                                          "pimple: {momentum-predictor: no, reference-value: -2E+2, "
                                          "residual-control: {U: 1.e-5, p: \"3e-4\"}}\n"));
  EXPECT_FALSE(c.pimple.momentumPredictor);
  EXPECT_EQ(c.pimple.referenceValue, -200.0);
  EXPECT_EQ(c.pimple.velocityResidualControl, 1e-5);
  EXPECT_EQ(c.pimple.pressureResidualControl, 3e-4);
}

TEST(CaseReader, PathsResolveAgainstTheCaseFolder)
{
  const std::string path = writeFile(requiredSections() + "output: {directory: /tmp/absolute-results}\n");
  const CaseConfig c = readCase(path);
  EXPECT_EQ(c.mesh.file, (fs::path(path).parent_path() / "channel.msh").string());
  EXPECT_EQ(c.output.directory, "/tmp/absolute-results");
  // a case file named relative to the working directory gives paths relative to it too
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::path(path).parent_path());
  const CaseConfig relative = readCase("case.yml");
  fs::current_path(cwd);
  EXPECT_EQ(relative.mesh.file, "channel.msh");
  EXPECT_EQ(relative.file, "case.yml");
}

TEST(CaseReader, EmptySectionTakesDefaults)
{
  const CaseConfig c = readCase(writeFile(requiredSections() + "schemes:\npimple: {}\n"));
  EXPECT_EQ(c.schemes.time, SchemesConfig::Time::Backward);
  EXPECT_EQ(c.schemes.where.line, 5);
  EXPECT_EQ(c.pimple.correctors, 2);
}

} // namespace
} // namespace couplet::fluid::config

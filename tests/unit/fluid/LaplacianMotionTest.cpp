// SPDX-License-Identifier: LGPL-3.0-or-later
// Laplacian mesh motion: exact for rigid translations, 2D meshes stay 2D, the
// inverse-distance diffusivity keeps the cells next to a moving patch stiff, and bad input
// (non-planar slip patch, displacements for a patch that is not coupled, wrong counts)
// is refused with the patch named.
#include "motion/LaplacianMotion.hpp"

#include "BoxMeshSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace couplet::fluid::motion {
namespace {

using mesh::testing::box2d;

config::MotionConfig allCoupled(const mesh::PolyMesh &mesh)
{
  config::MotionConfig c;
  c.diffusivity = config::MotionConfig::Diffusivity::Uniform;
  c.solver.method = config::LinearSolverConfig::Method::Pcg;
  c.solver.preconditioner = config::LinearSolverConfig::Preconditioner::Dic;
  c.solver.tolerance = 1e-12;
  for (const mesh::Patch &p : mesh.patches())
    if (p.type != mesh::PatchType::Empty)
      c.boundary[p.name].type = config::MotionBc::Type::Coupled;
  return c;
}

TEST(LaplacianMotion, RigidTranslationIsExactAndStaysTwoDimensional)
{
  mesh::PolyMesh mesh = box2d(10, 6, 2.0, 1.0, 0.1, {}, [](const Eigen::Vector3d &x) {
    return Eigen::Vector3d(x.x() + 0.05 * std::sin(3.0 * x.y()), x.y(), x.z());
  });
  fv::FvGeometry geometry(mesh);
  LaplacianMotion motion(mesh, geometry, allCoupled(mesh));
  const Eigen::Vector3d d(0.03, -0.02, 0.5); // the z part must be dropped in 2D
  for (const char *name : {"left", "right", "bottom", "top"})
    motion.setPatchDisplacement(name, std::vector<Eigen::Vector3d>(motion.patchPoints(name).size(), d));
  const std::vector<Eigen::Vector3d> x = motion.solve(geometry, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, (x[i] - mesh.points()[i] - Eigen::Vector3d(0.03, -0.02, 0.0)).norm());
  EXPECT_LT(worst, 1e-10);
}

/// The largest relative volume change of the cells touching the bottom patch, when the
/// bottom's middle third is pushed up by 0.15 (a bump) with the other patches fixed.
double nearWallDistortion(config::MotionConfig::Diffusivity diffusivity)
{
  mesh::PolyMesh mesh = box2d(30, 20, 3.0, 1.0, 0.1);
  fv::FvGeometry geometry(mesh);
  config::MotionConfig c = allCoupled(mesh);
  c.diffusivity = diffusivity;
  c.distancePatches = {"bottom"};
  for (const char *name : {"left", "right", "top"})
    c.boundary[name].type = config::MotionBc::Type::Fixed;
  LaplacianMotion motion(mesh, geometry, c);
  std::vector<Eigen::Vector3d> d;
  for (int i : motion.patchPoints("bottom")) {
    const double x = mesh.points()[static_cast<std::size_t>(i)].x();
    d.emplace_back(0.0, x > 1.0 && x < 2.0 ? 0.15 * std::sin(M_PI * (x - 1.0)) : 0.0, 0.0);
  }
  motion.setPatchDisplacement("bottom", d);
  const std::vector<double> before = mesh.cellVolumes();
  mesh.movePoints(motion.solve(geometry, 0.0));
  double worst = 0.0;
  const mesh::Patch &bottom = mesh.patch("bottom");
  for (int f = bottom.start; f < bottom.start + bottom.size; ++f) {
    const std::size_t c2 = static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(f)]);
    worst = std::max(worst, std::abs(mesh.cellVolumes()[c2] / before[c2] - 1.0));
  }
  return worst;
}

/// The displacement of every point after two steps: the bottom's bump of nearWallDistortion
/// with height h1 on the initial mesh, then, on the mesh moved by it, with height h2.
std::vector<Eigen::Vector3d> bumpTwice(config::MotionConfig::Discretisation discretisation, double h1, double h2)
{
  mesh::PolyMesh mesh = box2d(30, 20, 3.0, 1.0, 0.1);
  fv::FvGeometry geometry(mesh);
  config::MotionConfig c = allCoupled(mesh);
  c.diffusivity = config::MotionConfig::Diffusivity::InverseDistance;
  c.distancePatches = {"bottom"};
  c.discretisation = discretisation;
  c.solver.preconditioner = config::LinearSolverConfig::Preconditioner::Cholesky;
  for (const char *name : {"left", "right", "top"})
    c.boundary[name].type = config::MotionBc::Type::Fixed;
  LaplacianMotion motion(mesh, geometry, c);
  const std::vector<Eigen::Vector3d> x0 = mesh.points();
  for (double h : {h1, h2}) {
    std::vector<Eigen::Vector3d> d;
    for (int i : motion.patchPoints("bottom")) {
      const double x = x0[static_cast<std::size_t>(i)].x();
      d.emplace_back(0.0, x > 1.0 && x < 2.0 ? h * std::sin(M_PI * (x - 1.0)) : 0.0, 0.0);
    }
    motion.setPatchDisplacement("bottom", d);
    mesh.movePoints(motion.solve(geometry, 0.0));
    geometry.update();
  }
  std::vector<Eigen::Vector3d> displacement(x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i)
    displacement[i] = mesh.points()[i] - x0[i];
  return displacement;
}

TEST(LaplacianMotion, InitialMeshMatrixMakesTheMotionALinearMapOfThePatchDisplacement)
{
  using D = config::MotionConfig::Discretisation;
  // On the initial mesh the result depends only on the last patch displacement, linearly:
  // 0.15 after 0.05 equals 3 times 0.05 after anything.
  const auto a = bumpTwice(D::InitialMesh, 0.05, 0.15);
  const auto b = bumpTwice(D::InitialMesh, 0.10, 0.05);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (a[i] - 3.0 * b[i]).norm());
  EXPECT_LT(worst, 1e-9);
  // On the current mesh the matrix follows the mesh, so the map is not linear.
  const auto c = bumpTwice(D::CurrentMesh, 0.05, 0.15);
  const auto e = bumpTwice(D::CurrentMesh, 0.10, 0.05);
  double difference = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i)
    difference = std::max(difference, (c[i] - 3.0 * e[i]).norm());
  EXPECT_GT(difference, 1e-6);
}

TEST(LaplacianMotion, InverseDistanceDiffusivityKeepsWallCellsStiffer)
{
  const double uniform = nearWallDistortion(config::MotionConfig::Diffusivity::Uniform);
  const double inverse = nearWallDistortion(config::MotionConfig::Diffusivity::InverseDistance);
  const double quadratic = nearWallDistortion(config::MotionConfig::Diffusivity::QuadraticInverseDistance);
  std::printf("largest wall-cell volume change: uniform %.3f, 1/r %.3f, 1/r^2 %.3f\n", uniform, inverse, quadratic);
  EXPECT_LT(inverse, 0.8 * uniform);
  EXPECT_LT(quadratic, inverse);
}

TEST(LaplacianMotion, OscillatingPatchFollowsItsFunctionOfTime)
{
  mesh::PolyMesh mesh = box2d(8, 4, 2.0, 1.0, 0.1);
  fv::FvGeometry geometry(mesh);
  config::MotionConfig c = allCoupled(mesh);
  c.boundary["bottom"].type = config::MotionBc::Type::Oscillating;
  c.boundary["bottom"].amplitude = Eigen::Vector3d(0.1, 0.0, 0.0);
  c.boundary["bottom"].frequency = 2.0;
  c.boundary["bottom"].wavelength = 2.0;
  for (const char *name : {"left", "right"})
    c.boundary[name].type = config::MotionBc::Type::Fixed;
  c.boundary["top"].type = config::MotionBc::Type::Slip;
  LaplacianMotion motion(mesh, geometry, c);
  const double t = 0.1;
  const std::vector<Eigen::Vector3d> x = motion.solve(geometry, t);
  for (int i : motion.patchPoints("bottom")) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double x0 = mesh.points()[k].x();
    const double expected = x0 > 0.0 && x0 < 2.0 ? 0.1 * std::sin(2.0 * M_PI * 2.0 * t) * std::sin(M_PI * x0) : 0.0;
    EXPECT_NEAR(x[k].x() - x0, expected, 1e-12) << "bottom point " << i;
    EXPECT_EQ(x[k].y(), mesh.points()[k].y());
  }
  for (int i : motion.patchPoints("top"))
    EXPECT_NEAR(x[static_cast<std::size_t>(i)].y(), 1.0, 1e-14) << "top points slide in the plane y = 1";
}

TEST(LaplacianMotion, RefusesBadInputNamingThePatch)
{
  mesh::PolyMesh mesh = box2d(6, 4, 2.0, 1.0, 0.1, {}, [](const Eigen::Vector3d &x) {
    return Eigen::Vector3d(x.x(), x.y() + (x.y() > 0.5 ? 0.1 * x.x() * x.x() : 0.0), x.z());
  });
  fv::FvGeometry geometry(mesh);
  config::MotionConfig c = allCoupled(mesh);
  c.boundary["top"].type = config::MotionBc::Type::Slip;
  try {
    LaplacianMotion motion(mesh, geometry, c);
    FAIL() << "a curved slip patch was accepted";
  } catch (const FluidError &e) {
    EXPECT_NE(std::string(e.what()).find("slip patch 'top' is not planar"), std::string::npos) << e.what();
  }
  c.boundary["top"].type = config::MotionBc::Type::Fixed;
  LaplacianMotion motion(mesh, geometry, c);
  EXPECT_THROW(motion.setPatchDisplacement("top", {}), FluidError);
  EXPECT_THROW(motion.setPatchDisplacement("left", {Eigen::Vector3d::Zero()}), FluidError);
  c.boundary.erase("left");
  try {
    LaplacianMotion missing(mesh, geometry, c);
    FAIL() << "a patch without condition was accepted";
  } catch (const FluidError &e) {
    EXPECT_NE(std::string(e.what()).find("patch 'left' has no point displacement condition"), std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace couplet::fluid::motion

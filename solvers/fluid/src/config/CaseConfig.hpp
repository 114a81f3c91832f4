// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "util/FluidError.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace couplet::fluid::config {

/// The validated content of a `couplet-fluid` case file (YAML). Plain data: the reader
/// (CaseReader) fills it and checks every value; the solver builds its objects from it.
/// Every entry keeps where it came from, so later checks (a patch the mesh does not have)
/// can still name file:line: a `where` is the line of its section's or entry's key; for a
/// section left out, the line of the enclosing key (line 1 of the file for a top-level one;
/// pFinal and UFinal left out share the line of p and U). Units are SI; the velocity is in
/// m/s, the viscosity is the kinematic one in m^2/s.

/// Linear solver settings of one equation (OpenFOAM's fvSolution entry).
struct LinearSolverConfig {
  enum class Method { Pcg, BiCgStab };
  enum class Preconditioner { None, Jacobi, Dic, Dilu, Amg, Cholesky };
  Method method = Method::Pcg;
  Preconditioner preconditioner = Preconditioner::Dic;
  double tolerance = 1e-6;         ///< absolute, on OpenFOAM's normalised residual
  double relativeTolerance = 0.0;  ///< final/initial residual
  int maxIterations = 1000;
  SourceLine where;
};

struct MeshConfig {
  /// A Gmsh .msh file, or an OpenFOAM case or polyMesh folder, relative to the case file
  /// (already resolved to a path the process can open).
  std::string file;
  double scale = 1.0;
  /// Gmsh physical surface name -> "patch", "wall", "empty", "symmetry" (OpenFOAM meshes
  /// carry their own types; giving types for them is an error).
  std::map<std::string, std::string> patchTypes;
  std::map<std::string, SourceLine> patchTypeLines; ///< the line of each patchTypes entry
  SourceLine where;
};

struct FluidConfig {
  double density = 0.0;   ///< rho, kg/m^3 (> 0); forces are rho times the kinematic ones
  double viscosity = 0.0; ///< nu, m^2/s (> 0)
  SourceLine where;
};

struct TimeConfig {
  double start = 0.0;
  double end = 0.0;  ///< > start
  double step = 0.0; ///< > 0
  SourceLine where;
};

struct SchemesConfig {
  enum class Time { Euler, Backward };
  enum class Convection { Upwind, Linear, LinearUpwind, LimitedLinear };
  enum class Gradient { GaussLinear, LeastSquares };
  Time time = Time::Backward;
  Convection convection = Convection::LinearUpwind;
  double limitedLinearCoefficient = 1.0; ///< OpenFOAM's limitedLinear psi, in (0, 1]
  Gradient gradient = Gradient::GaussLinear;
  /// OpenFOAM's cellLimited coefficient k in [0, 1] on every cell gradient (0 = unlimited).
  double gradientLimiter = 0.0;
  /// Non-orthogonal correction of Laplacians and face-normal gradients: 1 = OpenFOAM's
  /// "corrected", 0 = "uncorrected", in between = "limited corrected <value>".
  double laplacianLimiter = 1.0;
  SourceLine where;
};

struct PimpleConfig {
  /// The flux that convects the momentum in the first outer corrector of a step.
  enum class ConvectingFlux {
    OldTime,     ///< the flux of the last step (pimpleFoam; first order in time with 1 outer corrector)
    Extrapolated ///< (1 + r) phi^n - r phi^n-1, r = dt / dt0, and the explicit terms from U extrapolated alike
  };
  int outerCorrectors = 1;
  int correctors = 2;
  int nonOrthogonalCorrectors = 0;
  bool momentumPredictor = true;
  ConvectingFlux convectingFlux = ConvectingFlux::OldTime;
  /// Under-relaxation (1 = none); OpenFOAM applies the "Final" factor 1 on the last outer
  /// corrector, as we do.
  double velocityRelaxation = 1.0;
  double pressureRelaxation = 1.0;
  /// Outer iterations stop early when the initial residuals of U and p at the start of an
  /// outer corrector are below these (0 = always run all outer correctors).
  double velocityResidualControl = 0.0;
  double pressureResidualControl = 0.0;
  /// Reference cell/value for a pressure without fixed-value patch (closed cavity).
  int referenceCell = 0;
  double referenceValue = 0.0;
  SourceLine where;
};

/// Velocity boundary condition of one patch.
struct VelocityBc {
  enum class Type {
    FixedValue,      ///< value
    ParabolicInflow, ///< Turek-Hron inflow (see fields below), ramped in time
    ZeroGradient,
    NoSlip,          ///< velocity of the wall = the mesh's velocity there (0 on a static mesh)
    Slip,            ///< zero normal velocity, zero tangential stress
    Empty,           ///< the patch is `empty` (2D front and back)
  };
  Type type = Type::NoSlip;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  /// ParabolicInflow: u = direction * 1.5 * mean * 4 s (1 - s), s = (x . across - from) /
  /// (to - from), times (1 - cos(pi t / ramp)) / 2 while t < ramp (ramp 0 = no ramp).
  double mean = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d across = Eigen::Vector3d::UnitY();
  double from = 0.0;
  double to = 0.0;
  double ramp = 0.0;
  SourceLine where;
};

/// Pressure (kinematic, p / rho, as OpenFOAM's incompressible solvers) condition of one patch.
struct PressureBc {
  enum class Type { ZeroGradient, FixedValue, Slip, Empty };
  Type type = Type::ZeroGradient;
  double value = 0.0;
  SourceLine where;
};

struct PatchBc {
  VelocityBc velocity;
  PressureBc pressure;
  SourceLine where;
};

/// Point displacement condition of one patch for the mesh motion.
struct MotionBc {
  enum class Type {
    Fixed,       ///< zero displacement
    Coupled,     ///< set through the interface hooks (an adapter); zero when standalone
    Slip,        ///< points slide in the patch's plane (the patch must be planar)
    Oscillating, ///< d = amplitude sin(2 pi frequency t) [sin(2 pi (x . waveDirection) / wavelength)]
    Empty,       ///< the patch is `empty`: points move in-plane with the interior
  };
  Type type = Type::Fixed;
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
  double frequency = 0.0;
  double wavelength = 0.0; ///< 0 = uniform over the patch (rigid translation)
  Eigen::Vector3d waveDirection = Eigen::Vector3d::UnitX();
  SourceLine where;
};

struct MotionConfig {
  enum class Diffusivity { Uniform, InverseDistance, QuadraticInverseDistance };
  Diffusivity diffusivity = Diffusivity::InverseDistance;
  std::vector<std::string> distancePatches; ///< the patches the distance is measured from
  /// The mesh the displacement Laplacian is discretised on: the current one (as OpenFOAM's
  /// displacementLaplacian; a new matrix every step) or the initial one (one constant
  /// matrix: a linear map from the patch displacements, factorised once with `cholesky`).
  enum class Discretisation { CurrentMesh, InitialMesh };
  Discretisation discretisation = Discretisation::CurrentMesh;
  std::map<std::string, MotionBc> boundary; ///< every non-empty patch of the mesh
  LinearSolverConfig solver;
  SourceLine where;
};

struct OutputConfig {
  std::string directory = "results"; ///< resolved relative to the case file
  double vtuInterval = 0.0;          ///< simulated seconds between VTU files (0 = end only)
  double restartInterval = 0.0;      ///< simulated seconds between restart files (0 = end only)
  /// Forces: group name -> patches; written to directory/forces-<group>.csv.
  std::map<std::string, std::vector<std::string>> forces;
  SourceLine where;
};

struct CaseConfig {
  std::string file; ///< the case file, as given
  MeshConfig mesh;
  FluidConfig fluid;
  TimeConfig time;
  /// Uniform initial conditions (velocity in m/s, kinematic pressure).
  Eigen::Vector3d initialVelocity = Eigen::Vector3d::Zero();
  double initialPressure = 0.0;
  SchemesConfig schemes;
  PimpleConfig pimple;
  /// The "p", "pFinal", "U" (and "UFinal", defaulting to "U") solver settings.
  LinearSolverConfig pressureSolver;
  LinearSolverConfig pressureFinalSolver;
  LinearSolverConfig velocitySolver;
  LinearSolverConfig velocityFinalSolver;
  std::map<std::string, PatchBc> boundary; ///< every patch of the mesh, by name
  std::optional<MotionConfig> motion;      ///< absent = static mesh
  OutputConfig output;
  /// The line of every key written in the file, by dotted path: "boundary",
  /// "pimple.relaxation.U", "boundary.inlet.velocity", "output.forces.obstacle".
  std::map<std::string, SourceLine> lines;

  /// The line of @p keyPath, else of its nearest written parent ("a.b.c", "a.b", "a"),
  /// else the first line of the file: for messages about a value or a default.
  SourceLine lineOf(std::string keyPath) const
  {
    while (!keyPath.empty()) {
      const auto it = lines.find(keyPath);
      if (it != lines.end())
        return it->second;
      const std::size_t dot = keyPath.rfind('.');
      keyPath = dot == std::string::npos ? std::string() : keyPath.substr(0, dot);
    }
    return SourceLine{file, 1};
  }
};

} // namespace couplet::fluid::config

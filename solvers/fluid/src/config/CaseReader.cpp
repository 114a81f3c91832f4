// SPDX-License-Identifier: LGPL-3.0-or-later
// readCase: parse (yaml-cpp), validate against the declarations (CaseValidator), then copy
// into CaseConfig through CaseNode, which supplies the declared defaults. The few rules that
// tie two keys together and that the declarations cannot say are checked here, each once.
#include "config/CaseReader.hpp"

#include "config/CaseNode.hpp"
#include "config/CaseSchema.hpp"
#include "config/CaseValidator.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace couplet::fluid::config {
namespace {

namespace fs = std::filesystem;

YAML::Node parse(const std::string &path)
{
  std::ifstream in(path);
  if (!in)
    throw FluidError("cannot open the case file '" + path + "'; check the path (run as `couplet-fluid case.yml`)");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception &e) {
    throw FluidError(SourceLine{path, e.mark.line >= 0 ? e.mark.line + 1 : 1},
                     "YAML syntax error: " + e.msg +
                         "; check this line and the ones before it: the indentation (spaces, not tabs), that every "
                         "'[' and '{' is closed, and that each entry is written `key: value` with a space after "
                         "the colon");
  }
}

class Reader {
public:
  explicit Reader(std::string path) : _path(std::move(path)), _folder(fs::path(_path).parent_path()) {}

  CaseConfig read()
  {
    const YAML::Node root = parse(_path);
    CaseConfig c;
    c.file = _path;
    CaseValidator::validate(root, caseSchema(), _path, c.lines);
    const CaseNode file(caseSchema(), root, "", SourceLine{_path, 1});
    c.mesh = mesh(file["mesh"]);
    c.fluid = fluid(file["fluid"]);
    c.time = time(file["time"]);
    c.initialVelocity = file["initial"]["velocity"].vector();
    c.initialPressure = file["initial"]["pressure"].real();
    c.schemes = schemes(file["schemes"]);
    c.pimple = pimple(file["pimple"]);
    const CaseNode solvers = file["solvers"];
    c.pressureSolver = solver(solvers["p"], nullptr, false);
    c.pressureFinalSolver = solver(solvers["p-final"], &c.pressureSolver, false);
    c.velocitySolver = solver(solvers["U"], nullptr, true);
    c.velocityFinalSolver = solver(solvers["U-final"], &c.velocitySolver, true);
    for (const auto &[name, entry] : file["boundary"].entries())
      c.boundary[name] = patch(entry);
    if (file["mesh-motion"].given())
      c.motion = motion(file["mesh-motion"]);
    c.output = output(file["output"]);
    return c;
  }

private:
  std::string resolve(const std::string &p) const
  {
    const fs::path given(p);
    return given.is_absolute() ? given.string() : (_folder / given).lexically_normal().string();
  }

  MeshConfig mesh(const CaseNode &n) const
  {
    MeshConfig m;
    m.file = resolve(n["file"].text());
    m.scale = n["scale"].real();
    for (const auto &[name, entry] : n["patch-types"].entries()) {
      m.patchTypes[name] = entry.word();
      m.patchTypeLines[name] = entry.where();
    }
    m.where = n.where();
    return m;
  }

  static FluidConfig fluid(const CaseNode &n)
  {
    FluidConfig f;
    f.density = n["density"].real();
    f.viscosity = n["viscosity"].real();
    f.where = n.where();
    return f;
  }

  static TimeConfig time(const CaseNode &n)
  {
    TimeConfig t;
    t.start = n["start"].real();
    t.end = n["end"].real();
    t.step = n["step"].real();
    t.where = n.where();
    return t;
  }

  static SchemesConfig schemes(const CaseNode &n)
  {
    SchemesConfig s;
    s.time = n["time"].as<SchemesConfig::Time>();
    s.convection = n["convection"].as<SchemesConfig::Convection>();
    s.limitedLinearCoefficient = n["limited-linear-coefficient"].real();
    s.gradient = n["gradient"].as<SchemesConfig::Gradient>();
    s.laplacianLimiter = n["laplacian-limiter"].real();
    s.gradientLimiter = n["gradient-limiter"].real();
    s.where = n.where();
    return s;
  }

  static PimpleConfig pimple(const CaseNode &n)
  {
    PimpleConfig p;
    p.outerCorrectors = n["outer-correctors"].integer();
    p.correctors = n["correctors"].integer();
    p.nonOrthogonalCorrectors = n["non-orthogonal-correctors"].integer();
    p.momentumPredictor = n["momentum-predictor"].boolean();
    p.convectingFlux = n["convecting-flux"].as<PimpleConfig::ConvectingFlux>();
    p.velocityRelaxation = n["relaxation"]["U"].real();
    p.pressureRelaxation = n["relaxation"]["p"].real();
    p.velocityResidualControl = n["residual-control"]["U"].real();
    p.pressureResidualControl = n["residual-control"]["p"].real();
    p.referenceCell = n["reference-cell"].integer();
    p.referenceValue = n["reference-value"].real();
    p.where = n.where();
    return p;
  }

  /// @param base the section whose values fill the keys left out without default (p for
  ///        p-final), or nullptr; @param momentum the U equation, whose matrix is not symmetric
  static LinearSolverConfig solver(const CaseNode &n, const LinearSolverConfig *base, bool momentum)
  {
    using S = LinearSolverConfig;
    LinearSolverConfig s = base ? *base : S{};
    if (n["method"].hasValue())
      s.method = n["method"].as<S::Method>();
    if (n["preconditioner"].hasValue())
      s.preconditioner = n["preconditioner"].as<S::Preconditioner>();
    if (n["tolerance"].hasValue())
      s.tolerance = n["tolerance"].real();
    if (n["relative-tolerance"].hasValue())
      s.relativeTolerance = n["relative-tolerance"].real();
    if (n["max-iterations"].hasValue())
      s.maxIterations = n["max-iterations"].integer();
    s.where = n.given() || !base ? n.where() : base->where;

    const auto lineOf = [&](const char *key) { return n[key].given() ? n[key].where() : n.where(); };
    if (momentum && s.method == S::Method::Pcg)
      throw FluidError(lineOf("method"), "'" + n.path() + ".method' is pcg, but the momentum matrix is not "
                                         "symmetric (convection); write `method: bicgstab`");
    if (s.method == S::Method::Pcg && s.preconditioner == S::Preconditioner::Dilu)
      throw FluidError(lineOf("preconditioner"), "'" + n.path() + "': preconditioner dilu does not go with method "
                                                 "pcg, which needs a symmetric preconditioner; write "
                                                 "`preconditioner: dic` (or `method: bicgstab`)");
    if (s.method == S::Method::BiCgStab &&
        (s.preconditioner == S::Preconditioner::Dic || s.preconditioner == S::Preconditioner::Cholesky))
      throw FluidError(lineOf("preconditioner"), "'" + n.path() + "': preconditioner " +
                                                 std::string(s.preconditioner == S::Preconditioner::Dic ? "dic"
                                                                                                        : "cholesky") +
                                                 " does not go with method bicgstab (a Cholesky factorisation needs "
                                                 "a symmetric matrix); write `preconditioner: dilu`");
    return s;
  }

  static VelocityBc velocity(const CaseNode &n)
  {
    using T = VelocityBc::Type;
    VelocityBc v;
    v.type = n.as<T>();
    if (v.type == T::FixedValue)
      v.value = n["value"].vector();
    if (v.type == T::ParabolicInflow) {
      v.mean = n["mean"].real();
      v.direction = n["direction"].vector();
      v.across = n["across"].vector();
      v.from = n["from"].real();
      v.to = n["to"].real();
      v.ramp = n["ramp"].real();
    }
    v.where = n.where();
    return v;
  }

  static PressureBc pressure(const CaseNode &n)
  {
    PressureBc p;
    p.type = n.as<PressureBc::Type>();
    if (p.type == PressureBc::Type::FixedValue)
      p.value = n["value"].real();
    p.where = n.where();
    return p;
  }

  static PatchBc patch(const CaseNode &n)
  {
    PatchBc bc;
    bc.where = n.where();
    bc.velocity.where = bc.pressure.where = n.where();
    const std::string word = n.shorthand();
    if (word == "slip") {
      bc.velocity.type = VelocityBc::Type::Slip;
      bc.pressure.type = PressureBc::Type::Slip;
      return bc;
    }
    if (word == "empty") {
      bc.velocity.type = VelocityBc::Type::Empty;
      bc.pressure.type = PressureBc::Type::Empty;
      return bc;
    }
    bc.velocity = velocity(n["velocity"]);
    const bool emptyVelocity = bc.velocity.type == VelocityBc::Type::Empty;
    if (n["pressure"].given())
      bc.pressure = pressure(n["pressure"]);
    else
      bc.pressure.type = emptyVelocity ? PressureBc::Type::Empty : PressureBc::Type::ZeroGradient;
    if (emptyVelocity != (bc.pressure.type == PressureBc::Type::Empty)) {
      const std::string name = n.path().substr(n.path().find('.') + 1);
      throw FluidError(emptyVelocity ? bc.velocity.where : bc.pressure.where,
                       "'" + n.path() + "': the " + (emptyVelocity ? "velocity" : "pressure") +
                           " is empty but the " + (emptyVelocity ? "pressure" : "velocity") +
                           " is not; an empty patch is empty for both: write `" + name + ": empty`");
    }
    return bc;
  }

  static MotionBc displacement(const CaseNode &n)
  {
    MotionBc m;
    m.type = n.as<MotionBc::Type>();
    if (m.type == MotionBc::Type::Oscillating) {
      m.amplitude = n["amplitude"].vector();
      m.frequency = n["frequency"].real();
      m.wavelength = n["wavelength"].real();
      m.waveDirection = n["wave-direction"].vector();
    }
    m.where = n.where();
    return m;
  }

  static MotionConfig motion(const CaseNode &n)
  {
    MotionConfig m;
    m.diffusivity = n["diffusivity"].as<MotionConfig::Diffusivity>();
    m.discretisation = n["matrix"].as<MotionConfig::Discretisation>();
    if (n["distance-patches"].given())
      m.distancePatches = n["distance-patches"].names();
    else if (m.diffusivity != MotionConfig::Diffusivity::Uniform)
      throw FluidError(n.where(), "'mesh-motion' has no 'distance-patches', which `diffusivity: " +
                                      n["diffusivity"].word() +
                                      "` measures the distance from; add `distance-patches: [cylinder, flap]` "
                                      "(the moving patches) or write `diffusivity: uniform`");
    for (const auto &[name, entry] : n["boundary"].entries())
      m.boundary[name] = displacement(entry);
    m.solver = solver(n["solver"], nullptr, false);
    m.where = n.where();
    return m;
  }

  OutputConfig output(const CaseNode &n) const
  {
    OutputConfig o;
    o.directory = resolve(n["directory"].text());
    o.vtuInterval = n["vtu-interval"].real();
    o.restartInterval = n["restart-interval"].real();
    for (const auto &[name, entry] : n["forces"].entries())
      o.forces[name] = entry.names();
    o.where = n.where();
    return o;
  }

  std::string _path;
  fs::path _folder;
};

} // namespace

CaseConfig readCase(const std::string &path) { return Reader(path).read(); }

} // namespace couplet::fluid::config

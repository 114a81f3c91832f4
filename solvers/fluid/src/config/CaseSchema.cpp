// SPDX-License-Identifier: LGPL-3.0-or-later
// The declaration of every key of a couplet-fluid case file. Adding a key here adds it to
// the validator and to docs/fluid-case-reference.md; CaseReader copies it into CaseConfig.
#include "config/CaseSchema.hpp"

#include "config/CaseConfig.hpp"
#include "mesh/PolyMesh.hpp"

#include <sstream>
#include <stdexcept>

namespace couplet::fluid::config {

namespace {

std::string number(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

template <class E> int value(E e) { return static_cast<int>(e); }

} // namespace

std::string Range::text() const
{
  std::string t;
  if (lower && upper)
    t = std::string(lower->inclusive ? "[" : "(") + number(lower->value) + ", " + number(upper->value) +
        (upper->inclusive ? "]" : ")");
  else if (lower)
    t = std::string(lower->inclusive ? ">= " : "> ") + number(lower->value);
  else if (upper)
    t = std::string(upper->inclusive ? "<= " : "< ") + number(upper->value);
  if (!above.empty())
    t += (t.empty() ? "" : ", ") + std::string("> `") + above + "`";
  if (unit)
    t += (t.empty() ? "" : ", ") + std::string("non-zero (normalised to length 1)");
  return t;
}

KeySpec &KeySpec::require(std::string exampleYaml)
{
  required = true;
  example = std::move(exampleYaml);
  return *this;
}
KeySpec &KeySpec::byDefault(std::string yaml)
{
  defaultValue = std::move(yaml);
  return *this;
}
KeySpec &KeySpec::ifAbsent(std::string meaning)
{
  absent = std::move(meaning);
  return *this;
}
KeySpec &KeySpec::greaterThan(double v)
{
  range.lower = Bound{v, false};
  return *this;
}
KeySpec &KeySpec::atLeast(double v)
{
  range.lower = Bound{v, true};
  return *this;
}
KeySpec &KeySpec::below(double v)
{
  range.upper = Bound{v, false};
  return *this;
}
KeySpec &KeySpec::atMost(double v)
{
  range.upper = Bound{v, true};
  return *this;
}
KeySpec &KeySpec::greaterThanKey(std::string sibling)
{
  range.above = std::move(sibling);
  return *this;
}
KeySpec &KeySpec::unitVector()
{
  range.unit = true;
  return *this;
}
KeySpec &KeySpec::inheritFrom(std::string sibling)
{
  defaultsFrom = std::move(sibling);
  return *this;
}
KeySpec &KeySpec::describe(std::string text)
{
  doc = std::move(text);
  return *this;
}

const KeySpec *KeySpec::key(const std::string &k) const
{
  for (const KeySpec &s : keys)
    if (s.name == k)
      return &s;
  return nullptr;
}

const WordSpec *KeySpec::word(const std::string &w) const
{
  for (const WordSpec &s : words)
    if (s.word == w)
      return &s;
  return nullptr;
}

std::vector<std::string> KeySpec::keyNames() const
{
  std::vector<std::string> names;
  for (const KeySpec &s : keys)
    names.push_back(s.name);
  return names;
}

std::vector<std::string> KeySpec::wordNames() const
{
  std::vector<std::string> names;
  for (const WordSpec &s : words)
    names.push_back(s.word);
  return names;
}

std::string KeySpec::snippetValue() const
{
  if (!example.empty())
    return example;
  if (!defaultValue.empty())
    return defaultValue;
  switch (kind) {
  case ValueKind::Section: {
    std::string text;
    for (const KeySpec &k : keys)
      if (k.required)
        text += (text.empty() ? "" : ", ") + k.snippet();
    if (text.empty() && !keys.empty())
      text = keys.front().snippet();
    return "{" + text + "}";
  }
  case ValueKind::Map:
    return "{" + keys.front().name + ": " + keys.front().snippetValue() + "}";
  case ValueKind::Typed:
    return words.empty() ? "" : words.front().word;
  case ValueKind::NameList:
    return "[a, b]";
  default:
    return "...";
  }
}

std::string KeySpec::snippet() const { return name + ": " + snippetValue(); }

namespace {

KeySpec make(std::string name, ValueKind kind)
{
  KeySpec s;
  s.name = std::move(name);
  s.kind = kind;
  return s;
}

} // namespace

KeySpec realKey(std::string name) { return make(std::move(name), ValueKind::Real); }
KeySpec integerKey(std::string name) { return make(std::move(name), ValueKind::Integer); }
KeySpec booleanKey(std::string name) { return make(std::move(name), ValueKind::Boolean); }
KeySpec pathKey(std::string name) { return make(std::move(name), ValueKind::Path); }
KeySpec vectorKey(std::string name) { return make(std::move(name), ValueKind::Vector); }
KeySpec nameListKey(std::string name) { return make(std::move(name), ValueKind::NameList); }
KeySpec wordKey(std::string name, std::vector<WordSpec> words)
{
  KeySpec s = make(std::move(name), ValueKind::Word);
  s.words = std::move(words);
  return s;
}
KeySpec typedKey(std::string name, std::vector<WordSpec> types)
{
  KeySpec s = make(std::move(name), ValueKind::Typed);
  s.words = std::move(types);
  return s;
}
KeySpec sectionKey(std::string name, std::vector<KeySpec> keys)
{
  KeySpec s = make(std::move(name), ValueKind::Section);
  s.keys = std::move(keys);
  return s;
}
KeySpec mapKey(std::string name, KeySpec entry)
{
  KeySpec s = make(std::move(name), ValueKind::Map);
  s.keys.push_back(std::move(entry));
  return s;
}

namespace {

using Solver = LinearSolverConfig;

/// The keys of one linear solver; @p defaults false for a section that inherits them.
std::vector<KeySpec> solverKeys(const std::string &method, const std::string &preconditioner,
                                const std::string &tolerance, const std::string &relativeTolerance)
{
  KeySpec methodKey =
      wordKey("method", {{"pcg", value(Solver::Method::Pcg), "preconditioned conjugate gradients (symmetric matrices)", {}},
                         {"bicgstab", value(Solver::Method::BiCgStab), "stabilised bi-conjugate gradients (any matrix)", {}}})
          .byDefault(method)
          .describe("The Krylov method. The momentum matrix (U) is not symmetric: it needs `bicgstab`.");
  KeySpec preconditionerKey =
      wordKey("preconditioner",
              {{"none", value(Solver::Preconditioner::None), "no preconditioning", {}},
               {"jacobi", value(Solver::Preconditioner::Jacobi), "diagonal scaling", {}},
               {"dic", value(Solver::Preconditioner::Dic), "diagonal incomplete Cholesky (with `pcg`)", {}},
               {"dilu", value(Solver::Preconditioner::Dilu), "diagonal incomplete LU (with `bicgstab`)", {}},
               {"amg", value(Solver::Preconditioner::Amg), "aggregation algebraic multigrid, coarse levels visited by a K-cycle (Notay), one Gauss-Seidel sweep before and after", {}},
               {"cholesky", value(Solver::Preconditioner::Cholesky), "exact sparse LDL^T factorisation (with `pcg`, which then needs one iteration), refactorised only when the matrix values change: for the mesh motion of moderate 2D meshes; memory and time grow quickly with 3D meshes", {}}})
          .byDefault(preconditioner)
          .describe("The preconditioner: `dic` and `cholesky` go with `pcg` only, `dilu` with `bicgstab` only.");
  KeySpec toleranceKey = realKey("tolerance").byDefault(tolerance).atLeast(0).describe(
      "Stop when the residual (normalised as OpenFOAM's) is below this.");
  KeySpec relativeKey = realKey("relative-tolerance").byDefault(relativeTolerance).atLeast(0).below(1).describe(
      "Stop when the residual has fallen by this factor (final / initial); 0 = only `tolerance` counts.");
  KeySpec maxKey = integerKey("max-iterations").atLeast(1).describe("Iteration limit; reaching it is reported.");
  if (!method.empty())
    maxKey.byDefault("1000");
  return {methodKey, preconditionerKey, toleranceKey, relativeKey, maxKey};
}

KeySpec finalSolver(const std::string &name, const std::string &base)
{
  std::vector<KeySpec> keys = solverKeys("", "", "", "0");
  for (KeySpec &k : keys)
    if (k.defaultValue.empty())
      k.ifAbsent("as `" + base + "`");
  return sectionKey(name, keys)
      .inheritFrom(base)
      .ifAbsent("the `" + base + "` settings with `relative-tolerance: 0`")
      .describe("Settings for the last outer corrector; keys left out take the value of `" + base +
                "`, except `relative-tolerance` (0).");
}

KeySpec meshSection()
{
  using mesh::PatchType;
  KeySpec type = wordKey("<patch>", {{"patch", value(PatchType::Patch), "generic (inlet, outlet, ...)", {}},
                                     {"wall", value(PatchType::Wall), "a wall", {}},
                                     {"empty", value(PatchType::Empty), "front and back of a 2D mesh one cell thick", {}},
                                     {"symmetry", value(PatchType::Symmetry), "a symmetry plane", {}}})
                     .require("wall")
                     .describe("The type of the Gmsh physical surface of this name.");
  return sectionKey(
             "mesh",
             {pathKey("file").require("channel.msh").describe(
                  "A Gmsh `.msh` file (format 2.2 or 4.1), or an OpenFOAM case folder, its `constant` folder "
                  "or its `constant/polyMesh` folder; relative to the case file's folder."),
              realKey("scale").byDefault("1.0").greaterThan(0).describe(
                  "Factor on the point coordinates as read (0.001 for a mesh drawn in mm)."),
              mapKey("patch-types", type)
                  .ifAbsent("every Gmsh patch is `patch`")
                  .describe("Gmsh meshes only: the type of patches by name; patches not named are `patch`. "
                            "OpenFOAM meshes carry their types in `constant/polyMesh/boundary`: giving "
                            "`patch-types` for them is an error.")})
      .require("{file: channel.msh}")
      .describe("The mesh.");
}

KeySpec fluidSection()
{
  return sectionKey("fluid", {realKey("density").require("1000").greaterThan(0).describe(
                                  "Density rho in kg/m^3; the forces written are rho times the kinematic ones."),
                              realKey("viscosity").require("1e-06").greaterThan(0).describe(
                                  "Kinematic viscosity nu in m^2/s.")})
      .require("{density: 1000, viscosity: 1e-06}")
      .describe("The fluid: incompressible, Newtonian.");
}

KeySpec timeSection()
{
  return sectionKey("time", {realKey("start").byDefault("0").describe("Start time in s."),
                             realKey("end").require("10").greaterThanKey("start").describe("End time in s."),
                             realKey("step").require("0.001").greaterThan(0).describe("Time step in s (fixed).")})
      .require("{end: 10, step: 0.001}")
      .describe("The simulated time interval.");
}

KeySpec initialSection()
{
  return sectionKey("initial",
                    {vectorKey("velocity").byDefault("[0, 0, 0]").describe(
                         "Velocity of every cell at the start in m/s (OpenFOAM's internalField of 0/U)."),
                     realKey("pressure").byDefault("0").describe(
                         "Kinematic pressure p / rho of every cell at the start in m^2/s^2.")})
      .ifAbsent("fluid at rest, zero pressure")
      .describe("Initial conditions (uniform).");
}

KeySpec schemesSection()
{
  using S = SchemesConfig;
  return sectionKey(
             "schemes",
             {wordKey("time", {{"euler", value(S::Time::Euler), "first-order implicit Euler", {}},
                               {"backward", value(S::Time::Backward), "second-order backward differences (BDF2)", {}}})
                  .byDefault("backward")
                  .describe("Time derivative."),
              wordKey("convection",
                      {{"upwind", value(S::Convection::Upwind), "first order, bounded", {}},
                       {"linear", value(S::Convection::Linear), "central, second order, unbounded", {}},
                       {"linear-upwind", value(S::Convection::LinearUpwind),
                        "second-order upwind (gradient-extrapolated)", {}},
                       {"limited-linear", value(S::Convection::LimitedLinear),
                        "TVD limited central (OpenFOAM's limitedLinear)", {}}})
                  .byDefault("linear-upwind")
                  .describe("Interpolation of the convected velocity to the faces."),
              realKey("limited-linear-coefficient").byDefault("1.0").greaterThan(0).atMost(1).describe(
                  "psi of `limited-linear`: 1 the most bounded; used only with `convection: limited-linear`."),
              wordKey("gradient", {{"gauss-linear", value(S::Gradient::GaussLinear), "Gauss theorem, linear interpolation", {}},
                                   {"least-squares", value(S::Gradient::LeastSquares), "least squares over the neighbours", {}}})
                  .byDefault("gauss-linear")
                  .describe("Cell gradients."),
              realKey("gradient-limiter").byDefault("0").atLeast(0).atMost(1).describe(
                  "OpenFOAM's `cellLimited <k>` on every cell gradient: 0 = unlimited, 1 = the gradient "
                  "may not extrapolate a face value beyond the neighbouring cells' range (the FSI3 tutorial's "
                  "`cellLimited Gauss linear 1`)."),
              realKey("laplacian-limiter").byDefault("1.0").atLeast(0).atMost(1).describe(
                  "Non-orthogonal correction of Laplacians and face-normal gradients: 1 = OpenFOAM's `corrected`, "
                  "0 = `uncorrected`, in between = `limited corrected <value>`.")})
      .ifAbsent("all defaults")
      .describe("Discretisation schemes.");
}

KeySpec pimpleSection()
{
  return sectionKey(
             "pimple",
             {integerKey("outer-correctors").byDefault("1").atLeast(1).describe(
                  "Outer (momentum-pressure) iterations per time step; 1 = PISO."),
              integerKey("correctors").byDefault("2").atLeast(1).describe("Pressure corrections per outer iteration."),
              integerKey("non-orthogonal-correctors").byDefault("0").atLeast(0).describe(
                  "Extra pressure solves per correction for non-orthogonal meshes."),
              booleanKey("momentum-predictor").byDefault("true").describe(
                  "Solve the momentum equation before the pressure corrections."),
              wordKey("convecting-flux",
                      {{"old-time", value(PimpleConfig::ConvectingFlux::OldTime),
                        "the flux of the last step, as pimpleFoam: with one outer corrector the step is first order "
                        "in time (the shedding frequency of Turek-Hron CFD3 drops by 1.3 % per doubling of dt)",
                        {}},
                       {"extrapolated", value(PimpleConfig::ConvectingFlux::Extrapolated),
                        "(1 + r) phi^n - r phi^(n-1) with r = dt / dt0, from the face velocities of the last two "
                        "steps, and the explicit terms from the velocity extrapolated alike: with one outer "
                        "corrector the splitting error of a step is 7-8 times smaller (a channel at Re 100), at "
                        "no extra cost; still first order in dt; keep the largest Courant number below about 2.5 (CFD3 "
                        "went unstable at 4.3)",
                        {}}})
                  .byDefault("old-time")
                  .describe("The flux that convects the momentum in the first outer corrector of a step (later "
                            "outer correctors use the flux of the one before)."),
              sectionKey("relaxation", {realKey("U").byDefault("1.0").greaterThan(0).atMost(1).describe(
                                            "Under-relaxation of the velocity (1 = none)."),
                                        realKey("p").byDefault("1.0").greaterThan(0).atMost(1).describe(
                                            "Under-relaxation of the pressure (1 = none).")})
                  .ifAbsent("no under-relaxation")
                  .describe("Under-relaxation factors; as OpenFOAM, the last outer corrector uses 1."),
              sectionKey("residual-control",
                         {realKey("U").byDefault("0").atLeast(0).describe("Initial-residual threshold of U."),
                          realKey("p").byDefault("0").atLeast(0).describe("Initial-residual threshold of p.")})
                  .ifAbsent("always run every outer corrector")
                  .describe("Leave the outer iterations of a step early when the initial residuals of U and p at "
                            "the start of an outer corrector are both below these (0 = never)."),
              integerKey("reference-cell").byDefault("0").atLeast(0).describe(
                  "Cell whose pressure is fixed when no patch fixes the pressure (closed cavity)."),
              realKey("reference-value").byDefault("0").describe(
                  "Kinematic pressure (p / rho) at `reference-cell`.")})
      .ifAbsent("all defaults")
      .describe("The PIMPLE pressure-velocity coupling (OpenFOAM's fvSolution PIMPLE dictionary).");
}

KeySpec solversSection()
{
  return sectionKey("solvers",
                    {sectionKey("p", solverKeys("pcg", "dic", "1e-6", "0.01"))
                         .ifAbsent("all defaults")
                         .describe("Linear solver of the pressure equation."),
                     finalSolver("p-final", "p"),
                     sectionKey("U", solverKeys("bicgstab", "dilu", "1e-8", "0.1"))
                         .ifAbsent("all defaults")
                         .describe("Linear solver of the momentum equation."),
                     finalSolver("U-final", "U")})
      .ifAbsent("all defaults")
      .describe("Linear solvers, as OpenFOAM's fvSolution `solvers` (pFinal, UFinal).");
}

KeySpec boundarySection()
{
  using V = VelocityBc::Type;
  using P = PressureBc::Type;
  KeySpec velocity =
      typedKey(
          "velocity",
          {{"fixed-value", value(V::FixedValue), "a given velocity",
            {vectorKey("value").require("[1, 0, 0]").describe("The velocity in m/s.")}},
           {"parabolic-inflow", value(V::ParabolicInflow),
            "Turek-Hron inflow: u = direction 1.5 mean 4 s (1 - s), s = (x . across - from) / (to - from), "
            "times (1 - cos(pi t / ramp)) / 2 while t < ramp",
            {realKey("mean").require("2.0").greaterThan(0).describe("Mean velocity over the profile in m/s."),
             vectorKey("direction").byDefault("[1, 0, 0]").unitVector().describe("Direction of the flow."),
             vectorKey("across").byDefault("[0, 1, 0]").unitVector().describe(
                 "Direction in which the profile varies."),
             realKey("from").byDefault("0").describe("x . across at one wall of the profile (u = 0)."),
             realKey("to").require("0.41").greaterThanKey("from").describe(
                 "x . across at the other wall (u = 0)."),
             realKey("ramp").byDefault("0").atLeast(0).describe(
                 "Time in s over which the inflow rises smoothly from 0 (0 = no ramp).")}},
           {"zero-gradient", value(V::ZeroGradient), "outflow: the velocity of the next cell", {}},
           {"no-slip", value(V::NoSlip), "the velocity of the wall (of the mesh there; 0 on a static mesh)", {}},
           {"slip", value(V::Slip), "zero normal velocity, zero tangential stress", {}},
           {"empty", value(V::Empty), "the front or back of a 2D mesh (an `empty` patch)", {}}})
          .require("no-slip")
          .describe("Velocity condition: a type word, or `{type: <word>, ...}` with the type's parameters.");
  KeySpec pressure =
      typedKey("pressure", {{"zero-gradient", value(P::ZeroGradient), "the pressure of the next cell", {}},
                            {"fixed-value", value(P::FixedValue), "a given pressure",
                             {realKey("value").require("0").describe("Kinematic pressure p / rho in m^2/s^2.")}},
                            {"slip", value(P::Slip), "for a slip patch (zero gradient)", {}},
                            {"empty", value(P::Empty), "the front or back of a 2D mesh", {}}})
          .ifAbsent("`zero-gradient`; `empty` when the velocity is `empty`")
          .describe("Pressure condition (kinematic pressure p / rho, as OpenFOAM's incompressible solvers).");
  KeySpec patch = sectionKey("<patch>", {velocity, pressure})
                      .require("{velocity: no-slip}")
                      .describe("The conditions of the mesh patch of this name: a map, or one shorthand word.");
  patch.words = {{"slip", 0, "`{velocity: slip, pressure: slip}`", {}},
                 {"empty", 1, "`{velocity: empty, pressure: empty}` (an `empty` patch)", {}}};
  return mapKey("boundary", patch)
      .require("{inlet: {velocity: {type: fixed-value, value: [1, 0, 0]}}, outlet: {velocity: zero-gradient, "
               "pressure: {type: fixed-value, value: 0}}, walls: no-slip}")
      .describe("One entry per mesh patch (no more, no fewer). `empty` is the condition of exactly the "
                "`empty` patches; a `wall` patch may not have `parabolic-inflow`; a `symmetry` patch needs "
                "`velocity: slip`. A YAML anchor and alias can share one entry between patches "
                "(`top: &wall {velocity: no-slip}`, `bottom: *wall`).");
}

KeySpec motionSection()
{
  using M = MotionBc::Type;
  using D = MotionConfig::Diffusivity;
  KeySpec displacement =
      typedKey("<patch>",
               {{"fixed", value(M::Fixed), "zero displacement", {}},
                {"coupled", value(M::Coupled), "set by the coupling adapter (zero when run alone)", {}},
                {"slip", value(M::Slip), "points slide in the patch's plane (the motion solver checks that the patch is planar)", {}},
                {"oscillating", value(M::Oscillating),
                 "d = amplitude sin(2 pi frequency t), times sin(2 pi (x . wave-direction) / wavelength) when "
                 "wavelength > 0",
                 {vectorKey("amplitude").require("[0.01, 0, 0]").describe("Displacement amplitude in m."),
                  realKey("frequency").require("1.0").greaterThan(0).describe("Frequency in Hz."),
                  realKey("wavelength").byDefault("0").atLeast(0).describe(
                      "Wavelength in m along `wave-direction`; 0 = uniform over the patch (rigid)."),
                  vectorKey("wave-direction").byDefault("[1, 0, 0]").unitVector().describe(
                      "Direction of the travelling wave.")}},
                {"empty", value(M::Empty), "an `empty` patch: points move in-plane with the interior", {}}})
          .require("fixed")
          .describe("Point displacement of the patch of this name.");
  return sectionKey(
             "mesh-motion",
             {wordKey("diffusivity",
                      {{"uniform", value(D::Uniform), "1 everywhere", {}},
                       {"inverse-distance", value(D::InverseDistance), "1 / distance to `distance-patches`", {}},
                       {"quadratic-inverse-distance", value(D::QuadraticInverseDistance),
                        "1 / distance^2 to `distance-patches`", {}}})
                  .byDefault("inverse-distance")
                  .describe("Diffusivity of the displacement Laplacian: larger near the moving patches keeps the "
                            "cells there rigid."),
              nameListKey("distance-patches")
                  .ifAbsent("required unless `diffusivity: uniform`")
                  .describe("The patches the distance of the diffusivity is measured from."),
              wordKey("matrix",
                      {{"current-mesh", value(MotionConfig::Discretisation::CurrentMesh),
                        "the Laplacian on the current (moved) mesh, a new matrix every step, as OpenFOAM's "
                        "displacementLaplacian", {}},
                       {"initial-mesh", value(MotionConfig::Discretisation::InitialMesh),
                        "the Laplacian (and the cell-to-point interpolation) on the initial mesh: one constant "
                        "matrix, so the displacement is a fixed linear map of the patch displacements; with "
                        "`solver: {method: pcg, preconditioner: cholesky}` it is factorised once and each step "
                        "costs two triangular sweeps. Meshes stay valid for moderate deformations; for very "
                        "large ones prefer current-mesh", {}}})
                  .byDefault("current-mesh")
                  .describe("The mesh the displacement Laplacian is discretised on."),
              mapKey("boundary", displacement)
                  .require("{flap: coupled, walls: fixed}")
                  .describe("One entry per non-`empty` mesh patch (entries for `empty` patches may be left out "
                            "and must be `empty`)."),
              sectionKey("solver", solverKeys("pcg", "dic", "1e-8", "0"))
                  .ifAbsent("all defaults")
                  .describe("Linear solver of the displacement equation (one per component).")})
      .ifAbsent("a static mesh")
      .describe("Mesh motion by a displacement Laplacian (OpenFOAM's displacementLaplacian).");
}

KeySpec outputSection()
{
  return sectionKey(
             "output",
             {pathKey("directory").byDefault("results").describe(
                  "Folder of the results, relative to the case file's folder."),
              realKey("vtu-interval").byDefault("0").atLeast(0).describe(
                  "Simulated seconds between VTU files (0 = the end only)."),
              realKey("restart-interval").byDefault("0").atLeast(0).describe(
                  "Simulated seconds between restart files (0 = the end only): the whole state is written to "
                  "`<directory>/<case>.restart` (replaced each time), and `couplet-fluid CASE.yml --restart` "
                  "continues from it."),
              mapKey("forces", nameListKey("<group>").require("[cylinder, flap]").describe(
                                   "The patches whose forces are added up into this group."))
                  .ifAbsent("no force files")
                  .describe("Force groups: each is written to `<directory>/forces-<group>.csv`.")})
      .ifAbsent("all defaults")
      .describe("What is written and where.");
}

} // namespace

const KeySpec &caseSchema()
{
  static const KeySpec schema =
      sectionKey("case", {meshSection(), fluidSection(), timeSection(), initialSection(), schemesSection(), pimpleSection(),
                          solversSection(), boundarySection(), motionSection(), outputSection()})
          .describe("A couplet-fluid case file.");
  return schema;
}

const std::string &exampleCase()
{
  static const std::string example = R"(# A 2D channel 2 m x 0.5 m, one cell thick, with a parabolic inflow.
mesh:
  file: channel.msh
  patch-types: {walls: wall, frontAndBack: empty}
fluid: {density: 1000, viscosity: 1e-3}
time: {end: 2, step: 0.01}
schemes:
  time: backward
  convection: linear-upwind
pimple:
  outer-correctors: 2
  correctors: 2
  relaxation: {U: 0.9, p: 0.3}
solvers:
  p: {method: pcg, preconditioner: dic, tolerance: 1e-6, relative-tolerance: 0.01}
  U: {method: bicgstab, preconditioner: dilu, tolerance: 1e-8, relative-tolerance: 0.1}
boundary:
  inlet:
    velocity: {type: parabolic-inflow, mean: 1.0, across: [0, 1, 0], from: 0, to: 0.5, ramp: 0.5}
  outlet: {velocity: zero-gradient, pressure: {type: fixed-value, value: 0}}
  walls: {velocity: no-slip}
  frontAndBack: empty
mesh-motion:
  diffusivity: inverse-distance
  distance-patches: [walls]
  boundary:
    walls: coupled
    inlet: fixed
    outlet: slip
output:
  directory: results
  vtu-interval: 0.1
  forces: {walls: [walls]}
)";
  return example;
}

} // namespace couplet::fluid::config

// SPDX-License-Identifier: LGPL-3.0-or-later
// couplet-solid: the standalone structure solver, run like CalculiX's `ccx JOB`.
//
//   couplet-solid cantilever.inp     # or: couplet-solid cantilever
//
// 1. Read and check the deck (ModelBuilder); print nodes, elements and steps.
// 2. Check every step's output requests before solving anything (OutputManager::check).
// 3. Run the steps in order, each starting from the state the previous one ended in:
//    *STATIC and *DYNAMIC through StructureSolver driven by StepRunner (the same hooks a
//    coupling adapter drives), *FREQUENCY through FrequencyAnalysis.
// 4. Hand every converged increment (or the modes) to output::OutputManager, which writes
//    the output requests (*NODE PRINT -> JOB.<NSET>.csv, .rf.csv, .v.csv and JOB.dat;
//    *NODE FILE and *EL FILE -> JOB.<step>[.<increment>].vtu plus the series JOB.pvd).
#include "analysis/FrequencyAnalysis.hpp"
#include "analysis/StepRunner.hpp"
#include "analysis/StructureSolver.hpp"
#include "model/ModelBuilder.hpp"
#include "output/OutputManager.hpp"
#include "util/SolidError.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace {

using namespace couplet::solid;

const char *const usage =
    "usage: couplet-solid JOB[.inp]\n"
    "\n"
    "Reads the CalculiX/Abaqus deck JOB.inp (\".inp\" is appended if missing) and runs its\n"
    "steps in order: *STATIC and *DYNAMIC (HHT-alpha), small strain or NLGEOM (total\n"
    "Lagrangian, St. Venant-Kirchhoff), and *FREQUENCY (lowest modes, in Hz).\n"
    "Output, next to the deck's job name:\n"
    "  *NODE PRINT, NSET=X with U   JOB.X.csv     time,node,ux,uy,uz\n"
    "  *NODE PRINT, NSET=X with RF  JOB.X.rf.csv  time,node,rfx,rfy,rfz\n"
    "  *NODE PRINT, NSET=X with V   JOB.X.v.csv   time,node,vx,vy,vz (*DYNAMIC)\n"
    "  *FREQUENCY                   JOB.frequencies.csv  mode,eigenvalue,frequency_hz\n"
    "  *NODE PRINT (all variables)  JOB.dat       as CalculiX 2.20 prints it\n"
    "  *NODE FILE with U (and RF)   JOB.<step>.vtu per step and the series JOB.pvd\n"
    "  *EL FILE with S (and E)      arrays S, Mises (and E) in the same JOB.<step>.vtu\n"
    "Exit code 0 on success, 1 on an input or solver error (message on stderr).\n";

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const char *procedureName(const model::Step &step)
{
  switch (step.procedure) {
  case model::Procedure::Static: return "*STATIC";
  case model::Procedure::Dynamic: return "*DYNAMIC";
  case model::Procedure::Frequency: return "*FREQUENCY";
  }
  return "?";
}

/// A *STATIC or *DYNAMIC step: increments through the solver hooks, each written out.
void runTimeStep(const model::Model &model, std::size_t s, analysis::SolverState &state,
                 bool &hasState, output::OutputManager &output)
{
  const model::Step &step = model.steps[s];
  analysis::StructureSolver solver(model, s, hasState ? &state : nullptr, &std::cout);
  const bool nonlinear = solver.system().kinematics() == fe::Kinematics::TotalLagrangian;
  char hht[64] = "";
  if (solver.dynamic()) {
    std::snprintf(hht, sizeof hht, " HHT alpha %g", step.alpha);
  }
  std::printf("step %zu (%s): %s%s, %s, %d dofs (%d free), period %g, first increment %g%s\n",
              s + 1, step.where.str().c_str(), procedureName(step), hht,
              nonlinear ? "NLGEOM (total Lagrangian, St. Venant-Kirchhoff)" : "small strain",
              solver.system().dofCount(), solver.freeDofCount(), step.incrementation.period,
              step.incrementation.initial,
              step.incrementation.direct ? " (DIRECT)" : "");
  const auto start = std::chrono::steady_clock::now();
  int iterations = 0;
  const bool reactions = output.wants("RF");
  analysis::StepRunner::run(solver, &std::cout,
                            [&](const analysis::StructureSolver &solved, bool last) {
                              iterations += solved.lastIterations();
                              const analysis::SolverState &x = solved.state();
                              const Eigen::VectorXd rf =
                                  reactions ? solved.reactions() : Eigen::VectorXd();
                              output.write({x.totalTime, x.increment, &x.displacement,
                                            solved.dynamic() ? &x.velocity : nullptr,
                                            reactions ? &rf : nullptr},
                                           last);
                            });
  state = solver.saveState();
  hasState = true;
  const double seconds = secondsSince(start);
  std::printf("  step %zu done: %d increments, %d Newton iterations, %.3f s (%.4f s per "
              "increment), max |u| = %.6g\n",
              s + 1, state.increment, iterations, seconds,
              state.increment > 0 ? seconds / state.increment : 0.0,
              state.displacement.size() ? state.displacement.cwiseAbs().maxCoeff() : 0.0);
}

/// A *FREQUENCY step: the lowest modes of the undeformed structure, as ccx computes them
/// without PERTURBATION (even after an NLGEOM step); it does not change the state.
void runFrequencyStep(const model::Model &model, std::size_t s, const analysis::SolverState &state,
                      bool hasState, output::OutputManager &output)
{
  const model::Step &step = model.steps[s];
  const analysis::StructuralSystem system(model, fe::Kinematics::Linear);
  std::printf("step %zu (%s): *FREQUENCY, %d modes, %d dofs, linear stiffness of the "
              "undeformed structure\n",
              s + 1, step.where.str().c_str(), step.frequency.modes, system.dofCount());
  for (const model::Element &e : model.elements) {
    if (e.type == model::ElementType::C3D8I) {
      std::printf("  note: C3D8I elements (e.g. %d): their incompatible modes are condensed "
                  "statically and carry no mass, while ccx gives them mass; frequencies can "
                  "differ from ccx's by about 1 %%\n",
                  e.id);
      break;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(system.dofCount());
  const fe::ActiveConditions conditions = fe::ActiveConditions::of(model, system.dofs(), s);
  const analysis::FrequencyResult result =
      analysis::FrequencyAnalysis::run(system, step, conditions, u0, &std::cout);
  // RF of a mode: the nodal forces K phi (f_int is linear in u here).
  const bool reactions = output.wants("RF");
  std::vector<Eigen::VectorXd> forces(result.modeShapes.size());
  std::vector<output::ModeShape> modes;
  for (std::size_t m = 0; m < result.modeShapes.size(); ++m) {
    if (reactions) {
      system.internalForce(result.modeShapes[m], forces[m], nullptr);
    }
    modes.push_back({result.modeNumbers[m], result.eigenvalues[m], &result.modeShapes[m],
                     reactions ? &forces[m] : nullptr});
  }
  output.writeModes(modes, (hasState ? state.totalTime : 0.0) + 1.0);
  std::printf("  step %zu done: %zu modes, %.3f s\n", s + 1, modes.size(), secondsSince(start));
}

int run(const std::string &argument)
{
  const bool hasSuffix = argument.size() > 4 && argument.compare(argument.size() - 4, 4, ".inp") == 0;
  const std::string deck = hasSuffix ? argument : argument + ".inp";
  const std::string job = deck.substr(0, deck.size() - 4); // outputs go next to the deck

  // 1. Read the deck.
  auto start = std::chrono::steady_clock::now();
  std::cout << "couplet-solid: reading " << deck << "\n";
  if (!std::ifstream(deck)) {
    throw SolidError("cannot open '" + deck + "': check the job name (couplet-solid JOB or JOB.inp)");
  }
  const model::Model model = model::ModelBuilder::fromFile(deck);
  std::printf("  %zu nodes, %zu elements, %zu steps (%.3f s)\n", model.nodes.size(),
              model.elements.size(), model.steps.size(), secondsSince(start));

  // 2. Refuse output we cannot write, before spending time on the steps.
  output::OutputManager::check(model);

  // 3.-4. Solve the steps in order and write their output.
  output::OutputManager output(model, job, {output::VtuFormat::AppendedBase64, &std::cout});
  analysis::SolverState state;
  bool hasState = false;
  for (std::size_t s = 0; s < model.steps.size(); ++s) {
    output.beginStep(s);
    if (model.steps[s].procedure == model::Procedure::Frequency) {
      runFrequencyStep(model, s, state, hasState, output);
    } else {
      runTimeStep(model, s, state, hasState, output);
    }
  }
  std::cout << "couplet-solid: done\n";
  return 0;
}

} // namespace

int main(int argc, char **argv)
{
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << usage;
    return 0;
  }
  if (argc != 2) {
    std::cerr << usage;
    return 1;
  }
  try {
    return run(argv[1]);
  } catch (const SolidError &e) {
    std::cout.flush();
    std::cerr << "couplet-solid: error: " << e.what() << "\n";
  } catch (const std::exception &e) {
    std::cout.flush();
    std::cerr << "couplet-solid: internal error: " << e.what() << "\n";
  }
  return 1;
}

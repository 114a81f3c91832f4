// SPDX-License-Identifier: LGPL-3.0-or-later
// couplet-solid: the standalone structure solver, run like CalculiX's `ccx JOB`.
//
//   couplet-solid cantilever.inp     # or: couplet-solid cantilever
//
// 1. Read and check the deck (ModelBuilder); print nodes, elements and steps.
// 2. Refuse, before solving anything, the steps this build cannot run yet (NLGEOM,
//    *DYNAMIC, *FREQUENCY), naming file:line of the *STEP.
// 3. Solve the steps in order with LinearStaticSolver (ccx OP=MOD carry-over).
// 4. Hand each step's result to output::OutputManager, which writes the output requests
//    (*NODE PRINT -> JOB.<NSET>.csv, .rf.csv and JOB.dat; *NODE FILE and *EL FILE ->
//    JOB.<step>.vtu plus the series JOB.pvd).
#include "fe/LinearStaticSolver.hpp"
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
    "steps in order. Supported so far: small-strain linear *STATIC steps.\n"
    "Output, next to the deck's job name:\n"
    "  *NODE PRINT, NSET=X with U   JOB.X.csv     time,node,ux,uy,uz\n"
    "  *NODE PRINT, NSET=X with RF  JOB.X.rf.csv  time,node,rfx,rfy,rfz\n"
    "  *NODE PRINT (all variables)  JOB.dat       as CalculiX 2.20 prints it\n"
    "  *NODE FILE with U (and RF)   JOB.<step>.vtu per step and the series JOB.pvd\n"
    "  *EL FILE with S (and E)      arrays S, Mises (and E) in the same JOB.<step>.vtu\n"
    "Exit code 0 on success, 1 on an input or solver error (message on stderr).\n";

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Step 2: the first step this build cannot run, as a SolidError.
void checkSupported(const model::Model &model)
{
  const char *const tail = " steps are not supported yet by couplet-solid (linear *STATIC only so far)";
  for (const model::Step &step : model.steps) {
    if (step.procedure == model::Procedure::Dynamic) {
      throw SolidError(step.where, std::string("*DYNAMIC") + tail);
    }
    if (step.procedure == model::Procedure::Frequency) {
      throw SolidError(step.where, std::string("*FREQUENCY") + tail);
    }
    if (step.nlgeom) {
      throw SolidError(step.where, std::string("*STEP, NLGEOM") + tail +
                                       "; remove NLGEOM for a small-strain analysis");
    }
  }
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

  // 2. Refuse what we cannot run or write yet, before spending time on the steps we can.
  checkSupported(model);
  output::OutputManager::check(model);

  // 3.-4. Solve the steps in order and write their output.
  const fe::LinearStaticSolver solver(model);
  output::OutputManager output(model, job, {output::VtuFormat::AppendedBase64, &std::cout});
  double time = 0.0;
  for (std::size_t s = 0; s < model.steps.size(); ++s) {
    const model::Step &step = model.steps[s];
    std::printf("step %zu (%s): *STATIC, linear, %d dofs\n", s + 1, step.where.str().c_str(),
                solver.dofs().size());
    output.beginStep(s);
    start = std::chrono::steady_clock::now();
    const fe::StaticSolution sol = solver.solve(s);
    time += step.incrementation.period; // a static step's output time: end of its period
    std::printf("  solved in %.3f s, max |u| = %.6g\n", secondsSince(start),
                sol.displacement.size() ? sol.displacement.cwiseAbs().maxCoeff() : 0.0);
    output.write({time, 1, &sol.displacement, nullptr, &sol.reaction}, true);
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

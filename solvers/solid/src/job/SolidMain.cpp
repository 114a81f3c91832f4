// SPDX-License-Identifier: LGPL-3.0-or-later
// The standalone structure solver's command line (couplet-solid JOB.inp, like `ccx JOB`):
// the job (job::SolidJob) reads and checks the deck, then runs its steps in order, each
// from the state the previous one ended in; `--restart [FILE]` continues from a restart
// file (*RESTART, WRITE). The couplet-solid executable (adapters/solid) calls
// job::standalone without --adapter.
#include "job/SolidMain.hpp"

#include "job/SolidJob.hpp"

#include "common/RunGuarded.hpp"
#include "util/SolidError.hpp"

#include <algorithm>
#include <iostream>

namespace couplet::solid::job {

const char *usage()
{
  return "usage: couplet-solid JOB[.inp] [--restart [FILE]]\n"
         "       couplet-solid JOB[.inp] --adapter ADAPTER.yml [--config COUPLING.xml]\n"
         "\n"
         "Reads the CalculiX/Abaqus deck JOB.inp (\".inp\" is appended if missing) and runs its\n"
         "steps in order: *STATIC and *DYNAMIC (HHT-alpha), small strain or NLGEOM (total\n"
         "Lagrangian, St. Venant-Kirchhoff), and *FREQUENCY (lowest modes, in Hz).\n"
         "With --adapter the time steps are coupled to other participants as the adapter file\n"
         "says (docs/adapter-guide.md); --config replaces its coupling configuration.\n"
         "Output, next to the deck's job name:\n"
         "  *NODE PRINT, NSET=X with U   JOB.X.csv     time,node,ux,uy,uz\n"
         "  *NODE PRINT, NSET=X with RF  JOB.X.rf.csv  time,node,rfx,rfy,rfz\n"
         "  *NODE PRINT, NSET=X with V   JOB.X.v.csv   time,node,vx,vy,vz (*DYNAMIC)\n"
         "  *FREQUENCY                   JOB.frequencies.csv  mode,eigenvalue,frequency_hz\n"
         "  *NODE PRINT (all variables)  JOB.dat       as CalculiX 2.20 prints it\n"
         "  *NODE FILE with U (and RF)   JOB.<step>.vtu per step and the series JOB.pvd\n"
         "  *EL FILE with S (and E)      arrays S, Mises (and E) in the same JOB.<step>.vtu\n"
         "  *RESTART, WRITE, FREQUENCY=N JOB.restart   the state, every N increments of the step\n"
         "--restart [FILE]: continue from FILE (default JOB.restart) in its step and run the\n"
         "remaining steps; the outputs of the earlier run are kept up to the restart time.\n"
         "Exit code 0 on success, 1 on an input or solver error (message on stderr).\n";
}

int runGuarded(const std::function<void()> &body)
{
  return common::runGuarded("couplet-solid", body);
}

std::optional<std::string> takeRestartOption(std::vector<std::string> &args)
{
  auto it = std::find(args.begin(), args.end(), "--restart");
  if (it == args.end())
    return std::nullopt;
  std::string file;
  auto end = it + 1;
  if (end != args.end() && end->rfind("--", 0) != 0) {
    file = *end;
    ++end;
  }
  args.erase(it, end);
  if (std::find(args.begin(), args.end(), "--restart") != args.end())
    throw SolidError("--restart is given twice; give it once: couplet-solid JOB --restart [FILE]");
  return file;
}

int standalone(const std::vector<std::string> &args)
{
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << usage();
    return 0;
  }
  std::vector<std::string> rest = args;
  std::optional<std::string> restart;
  const int parsed = runGuarded([&] { restart = takeRestartOption(rest); });
  if (parsed != 0)
    return parsed;
  if (rest.size() != 1 || rest[0].rfind("--", 0) == 0) {
    std::cerr << usage();
    return 1;
  }
  return runGuarded([&] {
    job::SolidJob job(rest[0], std::cout, restart);
    job.run();
  });
}

} // namespace couplet::solid::job

// SPDX-License-Identifier: LGPL-3.0-or-later
// The standalone fluid solver's command line:
//
//   couplet-fluid cavity.yml [--end-time T]
//   couplet-fluid cavity.yml --restart [FILE] [--end-time T]
//
// 1. Read and check the case file and its mesh (run::FluidRun; every error names the file,
//    line and key).
// 2. Run the time loop through the solver's hooks (preSolve, solve, postSolve), the ones a
//    coupling adapter drives, printing one progress line per step.
// 3. Write forces-<group>.csv every step, VTU/PVD frames at the case's interval and the
//    restart file at its interval and at the end; --restart continues from one.
// The couplet-fluid executable (adapters/fluid) calls standalone() without --adapter.
#include "run/FluidMain.hpp"
#include "run/FluidRun.hpp"

#include "common/RunGuarded.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace couplet::fluid::run {

const char *usage()
{
  return "usage: couplet-fluid CASE.yml [--restart [FILE]] [--end-time T]\n"
         "       couplet-fluid CASE.yml --adapter ADAPTER.yml [--config COUPLING.xml]\n"
         "\n"
         "Runs the incompressible PIMPLE solver on the case: the mesh (Gmsh .msh or an OpenFOAM\n"
         "polyMesh), fluid, time, schemes, PIMPLE controls, linear solvers, boundary conditions,\n"
         "optional mesh motion and output (see docs/fluid-case-reference.md). Output in the\n"
         "case's output directory:\n"
         "  forces-<group>.csv   time,fx,fy,fz,fx_pressure,...,fz_viscous (N, per unit depth in 2D)\n"
         "  <case>_<n>.vtu       U, p (Pa) and pointDisplacement, with the series <case>.pvd\n"
         "  <case>.restart       the whole state, at output.restart-interval and at the end\n"
         "--restart [FILE]: continue from FILE (default: the case's <case>.restart) up to the\n"
         "case's end time; the histories of the earlier run are kept up to the restart time.\n"
         "--end-time T: stop at T (before the case's time.end) and write the restart file there,\n"
         "e.g. to compute the flow alone up to T and couple from there (--adapter ... --restart).\n"
         "--adapter: couple the time steps to other participants as the adapter file says\n"
         "(docs/adapter-guide.md); --config replaces its coupling configuration.\n"
         "Exit code 0 on success, 1 on an input or solver error (message on stderr).\n";
}

int runGuarded(const std::function<void()> &body)
{
  return common::runGuarded("couplet-fluid", body);
}

int standalone(const std::vector<std::string> &args)
{
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << usage();
    return 0;
  }
  std::optional<std::string> restart;
  std::optional<double> endTime;
  bool ok = !args.empty() && args[0].rfind("--", 0) != 0;
  for (std::size_t i = 1; ok && i < args.size(); ++i) {
    const bool valueFollows = i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0;
    if (args[i] == "--restart" && !restart) {
      restart = valueFollows ? args[++i] : std::string();
    } else if (args[i] == "--end-time" && !endTime && valueFollows) {
      std::size_t used = 0;
      try {
        endTime = std::stod(args[i + 1], &used);
      } catch (const std::exception &) {
        used = 0;
      }
      ok = used == args[i + 1].size();
      ++i;
    } else {
      ok = false;
    }
  }
  if (!ok) {
    std::cerr << usage();
    return 1;
  }
  return runGuarded([&] {
    FluidRun run(args[0], std::cout, restart);
    if (endTime)
      run.setEndTime(*endTime);
    run.run();
  });
}

} // namespace couplet::fluid::run

// SPDX-License-Identifier: LGPL-3.0-or-later
// couplet-fluid: the incompressible fluid solver, standalone or coupled.
//
//   couplet-fluid CASE.yml [--restart [FILE]]                       standalone (solvers/fluid)
//   couplet-fluid CASE.yml --adapter ADAPTER.yml [--config FILE] [--restart [FILE]]
//                                                                   coupled (FluidAdapter)
#include "FluidAdapter.hpp"
#include "adapter/AdapterConfig.hpp"
#include "adapter/AdapterError.hpp"
#include "adapter/CommandLine.hpp"
#include "adapter/CouplingLoop.hpp"

#include "run/FluidMain.hpp"
#include "run/FluidRun.hpp"

#include <iostream>

int main(int argc, char **argv)
{
  using namespace couplet;
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::optional<adapter::CommandLine> coupled;
  const int parsed = fluid::run::runGuarded([&] { coupled = adapter::CommandLine::parse(args); });
  if (parsed != 0)
    return parsed;
  if (!coupled)
    return fluid::run::standalone(args);
  return fluid::run::runGuarded([&] {
    if (coupled->startTime)
      throw adapter::AdapterError("--start-time: couplet-fluid starts later than t = 0 from a restart file only; "
                                  "compute the flow alone up to that time (couplet-fluid " + coupled->input +
                                  " --end-time T) and couple from its restart file (--restart)");
    const adapter::AdapterConfig config = adapter::readAdapterConfig(coupled->adapterFile, coupled->couplingConfig);
    fluid::run::FluidRun run(coupled->input, std::cout, coupled->restart);
    adapter::FluidAdapter fluidAdapter(config, run);
    adapter::CouplingLoop::run(config, fluidAdapter, std::cout);
  });
}

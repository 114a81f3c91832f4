// SPDX-License-Identifier: LGPL-3.0-or-later
// couplet-solid: the structure solver, standalone or coupled.
//
//   couplet-solid JOB[.inp] [--restart [FILE]]                     standalone (solvers/solid)
//   couplet-solid JOB.inp --adapter ADAPTER.yml [--config FILE] [--restart [FILE] | --start-time T]
//                                                                  coupled (SolidAdapter)
#include "SolidAdapter.hpp"
#include "adapter/AdapterConfig.hpp"
#include "adapter/CommandLine.hpp"
#include "adapter/CouplingLoop.hpp"

#include "job/SolidJob.hpp"
#include "job/SolidMain.hpp"

#include <iostream>

int main(int argc, char **argv)
{
  using namespace couplet;
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << solid::job::usage();
    return 0;
  }
  std::optional<adapter::CommandLine> coupled;
  const int parsed = solid::job::runGuarded([&] { coupled = adapter::CommandLine::parse(args); });
  if (parsed != 0)
    return parsed;
  if (!coupled)
    return solid::job::standalone(args);
  return solid::job::runGuarded([&] {
    const adapter::AdapterConfig config = adapter::readAdapterConfig(coupled->adapterFile, coupled->couplingConfig);
    solid::job::SolidJob job(coupled->input, std::cout, coupled->restart);
    if (coupled->startTime)
      job.startAt(*coupled->startTime);
    adapter::SolidAdapter solidAdapter(config, job);
    adapter::CouplingLoop::run(config, solidAdapter, std::cout);
    std::cout << "couplet-solid: done\n";
  });
}

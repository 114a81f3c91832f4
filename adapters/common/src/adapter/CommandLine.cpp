// SPDX-License-Identifier: LGPL-3.0-or-later
#include "adapter/CommandLine.hpp"

#include "adapter/AdapterError.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace couplet::adapter {

std::optional<CommandLine> CommandLine::parse(const std::vector<std::string> &args)
{
  if (std::find(args.begin(), args.end(), "--adapter") == args.end()) {
    if (std::find(args.begin(), args.end(), "--config") != args.end())
      throw AdapterError("--config replaces the coupling configuration of an adapter file; it needs --adapter "
                         "ADAPTER.yml");
    return std::nullopt;
  }
  CommandLine c;
  const std::string usage = "INPUT --adapter ADAPTER.yml [--config COUPLING.xml] [--restart [FILE] | --start-time T]";
  if (args.empty() || args[0].rfind("--", 0) == 0)
    throw AdapterError("the solver's input comes first: " + usage);
  c.input = args[0];
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string &a = args[i];
    const bool fileFollows = i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0;
    if (a == "--restart") {
      if (c.restart)
        throw AdapterError("--restart is given twice: " + usage);
      c.restart = fileFollows ? args[++i] : std::string(); // empty: the solver's own restart file
      continue;
    }
    if (a == "--start-time") {
      if (c.startTime)
        throw AdapterError("--start-time is given twice: " + usage);
      double t = -1.0;
      std::size_t used = 0;
      try {
        if (fileFollows)
          t = std::stod(args[i + 1], &used);
      } catch (const std::exception &) {
        used = 0;
      }
      if (!fileFollows || used != args[i + 1].size() || !std::isfinite(t) || t < 0.0)
        throw AdapterError("--start-time needs a time >= 0 in seconds" +
                           (fileFollows ? ", not '" + args[i + 1] + "'" : std::string()) + ": " + usage);
      c.startTime = t;
      ++i;
      continue;
    }
    if ((a != "--adapter" && a != "--config") || !fileFollows)
      throw AdapterError(a == "--adapter" || a == "--config" ? a + " needs a file: " + usage
                                                             : "unexpected argument '" + a + "' with --adapter: " + usage);
    (a == "--adapter" ? c.adapterFile : c.couplingConfig.emplace()) = args[++i];
  }
  if (c.restart && c.startTime)
    throw AdapterError("--restart and --start-time exclude each other: a restart continues at the time of its "
                       "file; " + usage);
  return c;
}

} // namespace couplet::adapter

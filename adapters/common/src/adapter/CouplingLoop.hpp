// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "adapter/AdapterConfig.hpp"
#include "adapter/CoupledSolver.hpp"

#include <iosfwd>

namespace couplet::adapter {

/// The coupled time loop every adapter runs, as the preCICE v3 adapters do:
///
///     define meshes; initial data when required; initialize
///     while coupling is ongoing:
///       checkpoint when required; dt = min(solver dt, max time step size)
///       read data at dt; solver step; write data; advance(dt)
///       restore the checkpoint when required, else output when the window is complete
///
/// Sub-cycling follows from dt: a solver step smaller than the window takes several steps
/// per window. Prints a line per completed window (window, time, iterations, wall time) and
/// at the end the time breakdown: solver, adapter data transfer, coupling library.
class CouplingLoop {
public:
  /// @returns the number of completed windows.
  /// @throws AdapterError (and couplet::Error from the library) with the cause and fix.
  static int run(const AdapterConfig &config, CoupledSolver &solver, std::ostream &log);
};

} // namespace couplet::adapter

// SPDX-License-Identifier: LGPL-3.0-or-later
// couplet-solverdummy: a solver stand-in that couples through couplet::Participant.
//
// One source, two roles (SolverOne, SolverTwo). Each participant owns N vertices on a
// line and computes, per vertex x, component c and time t,
//     write = factor * read + f(x, c, t)
// with its own factor and f. An implicit coupling therefore converges to the fixed
// point of two linear maps, which is known exactly; an explicit one produces a known
// lagged sequence. With --check the dummy verifies what it read against that solution.
//
// Sample runs (two terminals, same directory):
//   couplet-solverdummy couplet-config.xml SolverOne
//   couplet-solverdummy couplet-config.xml SolverTwo
// Options: --vertices N, --substeps K (time steps per window), --dt DT (solver time
// step, needed by the first participant with method="first-participant"), --check SCHEME with
// SCHEME one of implicit|serial-explicit|parallel-explicit, --tolerance TOL,
// --stiff (factors 1.5 and 1.2: plain fixed-point iteration diverges), --sleep-ms MS
// (a slow solver), --fail-at-window N (writes NaN there: the failure tests),
// --reverse (vertices numbered from the far end, so mappings are not the identity),
// --start-time T (a restarted run: the coupling continues at T, Participant::setStartTime).
#include <couplet/Participant.hpp>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Role {
  std::string mesh, readData, writeData;
  double factor;
  double (*f)(double x, int c, double t);
};

double fOne(double x, int c, double t) { return 1.0 + x + t + 0.1 * c; }
double fTwo(double x, int c, double t) { return 2.0 - 0.5 * x + std::sin(t) - 0.2 * c; }

struct Options {
  std::string config, participant, check;
  int vertices = 10;
  int substeps = 1;
  double tolerance = 1e-6;
  bool stiff = false;
  double dt = 0.0;       ///< solver time step; 0: the window size / substeps
  int sleepMs = 0;       ///< pretend each time step takes this long
  int failAtWindow = 0;  ///< write NaN in this time window (failure tests)
  bool expectInitialData = false;  ///< check that the peer's initial data arrived
  bool reverse = false;            ///< number the vertices from the far end (non-identity mappings)
  double startTime = -1.0;         ///< >= 0: a restarted run from this time
};

[[noreturn]] void usage(const char *message) {
  std::cerr << "couplet-solverdummy: " << message << "\n"
            << "usage: couplet-solverdummy CONFIG SolverOne|SolverTwo [--vertices N] [--substeps K]\n"
            << "       [--check implicit|serial-explicit|parallel-explicit] [--tolerance TOL] [--stiff]\n"
            << "       [--dt DT] [--sleep-ms MS] [--fail-at-window N] [--expect-initial-data]\n"
            << "       [--start-time T]\n"
            << "       [--reverse]\n";
  std::exit(2);
}

Options parse(int argc, char **argv) {
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value after " + a).c_str());
      return argv[++i];
    };
    if (a == "--vertices") o.vertices = std::atoi(value().c_str());
    else if (a == "--substeps") o.substeps = std::atoi(value().c_str());
    else if (a == "--check") o.check = value();
    else if (a == "--tolerance") o.tolerance = std::atof(value().c_str());
    else if (a == "--stiff") o.stiff = true;
    else if (a == "--expect-initial-data") o.expectInitialData = true;
    else if (a == "--reverse") o.reverse = true;
    else if (a == "--dt") o.dt = std::atof(value().c_str());
    else if (a == "--sleep-ms") o.sleepMs = std::atoi(value().c_str());
    else if (a == "--fail-at-window") o.failAtWindow = std::atoi(value().c_str());
    else if (a == "--start-time") o.startTime = std::atof(value().c_str());
    else if (a == "--help" || a == "-h") usage("help");
    else if (!a.empty() && a[0] == '-') usage(("unknown option " + a).c_str());
    else positional.push_back(a);
  }
  if (positional.size() != 2) usage("expected CONFIG and PARTICIPANT");
  o.config = positional[0];
  o.participant = positional[1];
  if (o.participant != "SolverOne" && o.participant != "SolverTwo")
    usage("the participant must be SolverOne or SolverTwo");
  if (o.vertices < 1 || o.substeps < 1) usage("--vertices and --substeps must be positive");
  if (!o.check.empty() && o.check != "implicit" && o.check != "serial-explicit" && o.check != "parallel-explicit")
    usage("--check takes implicit, serial-explicit or parallel-explicit");
  // The explicit checks need the values of the windows before the restart.
  if (o.startTime >= 0.0 && !o.check.empty() && o.check != "implicit")
    usage("--start-time checks only with --check implicit");
  return o;
}

} // namespace

int main(int argc, char **argv) {
  const Options opt = parse(argc, argv);
  // 1. The two roles: which mesh, what is read and written, and the local model.
  const Role one{"SolverOne-Mesh", "Data-Two", "Data-One", opt.stiff ? 1.5 : 0.5, fOne};
  const Role two{"SolverTwo-Mesh", "Data-One", "Data-Two", opt.stiff ? 1.2 : 0.8, fTwo};
  const bool isOne = opt.participant == "SolverOne";
  const Role &me = isOne ? one : two;
  const Role &peer = isOne ? two : one;

  try {
    couplet::Participant participant(opt.participant, opt.config, 0, 1);

    // 2. Define the interface mesh: N vertices on the x axis.
    const int dim = participant.getMeshDimensions(me.mesh);
    std::vector<double> coords(static_cast<std::size_t>(opt.vertices) * dim, 0.0);
    for (int i = 0; i < opt.vertices; ++i)
      coords[static_cast<std::size_t>(i) * dim] = opt.reverse ? opt.vertices - 1 - i : i;
    std::vector<int> ids(opt.vertices);
    participant.setMeshVertices(me.mesh, coords, ids);
    const int comps = participant.getDataDimensions(me.mesh, me.writeData);
    const std::size_t n = static_cast<std::size_t>(opt.vertices) * comps;
    std::vector<double> readValues(n, 0.0), writeValues(n, 0.0);
    // A restarted run starts the coupling at its restart time (before requiresInitialData():
    // a restart exchanges all data at initialize()).
    const double start = opt.startTime >= 0.0 ? opt.startTime : 0.0;
    if (opt.startTime >= 0.0) participant.setStartTime(start);
    // Initial data, if the configuration (or a restart) asks for them: the local model at the
    // start time with nothing read yet.
    for (int i = 0; i < opt.vertices; ++i)
      for (int c = 0; c < comps; ++c)
        writeValues[static_cast<std::size_t>(i) * comps + c] = me.f(coords[static_cast<std::size_t>(i) * dim], c, start);
    if (participant.requiresInitialData()) {
      participant.writeData(me.mesh, me.writeData, ids, writeValues);
      std::cout << opt.participant << ": initial data written at t = " << start << "\n";
    }

    // 3. Initialize: connect, exchange meshes, compute mappings.
    participant.initialize();
    double initialError = 0.0;
    if (opt.expectInitialData) {
      participant.readData(me.mesh, me.readData, ids, 0.0, readValues);
      for (int i = 0; i < opt.vertices; ++i)
        for (int c = 0; c < comps; ++c) {
          const double expected = peer.f(coords[static_cast<std::size_t>(i) * dim], c, 0.0);
          initialError = std::max(initialError, std::abs(readValues[static_cast<std::size_t>(i) * comps + c] - expected));
        }
    }

    // 4. The coupled time loop, with checkpoints as the library asks.
    double t = start, checkpointTime = start;
    int window = 0;
    std::vector<std::vector<double>> writes{std::vector<double>(n, 0.0)};  // w_0 = 0
    std::vector<double> windowEnds{start};
    double maxError = 0.0;
    double windowSize = participant.getMaxTimeStepSize();
    while (participant.isCouplingOngoing()) {
      if (participant.requiresWritingCheckpoint()) {
        checkpointTime = t;
        windowSize = participant.getMaxTimeStepSize();
      }
      const double solverDt = opt.dt > 0.0 ? opt.dt : windowSize / opt.substeps;
      const double dt = std::min(solverDt, participant.getMaxTimeStepSize());
      participant.readData(me.mesh, me.readData, ids, dt, readValues);
      for (int i = 0; i < opt.vertices; ++i)
        for (int c = 0; c < comps; ++c) {
          const std::size_t k = static_cast<std::size_t>(i) * comps + c;
          writeValues[k] = me.factor * readValues[k] + me.f(coords[static_cast<std::size_t>(i) * dim], c, t + dt);
        }
      if (opt.failAtWindow == window + 1) writeValues[0] = std::nan("");
      if (opt.sleepMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(opt.sleepMs));
      participant.writeData(me.mesh, me.writeData, ids, writeValues);
      participant.advance(dt);
      if (participant.requiresReadingCheckpoint()) {
        t = checkpointTime;
        continue;
      }
      t += dt;
      if (!participant.isTimeWindowComplete()) continue;
      ++window;
      writes.push_back(writeValues);
      windowEnds.push_back(t);
      if (opt.check.empty()) continue;
      // 5. Check what was read against the known solution: r_k = c_p w_{k-a} + f_p(t_{k-b}).
      int a = 0, b = 0;
      if (opt.check == "serial-explicit") {
        a = 1;
        b = isOne ? 1 : 0;
      } else if (opt.check == "parallel-explicit") {
        a = 2;
        b = 1;
      }
      for (int i = 0; i < opt.vertices; ++i)
        for (int c = 0; c < comps; ++c) {
          const std::size_t k = static_cast<std::size_t>(i) * comps + c;
          const double x = coords[static_cast<std::size_t>(i) * dim];
          double expected = 0.0;
          if (window - b >= 1) {
            const double wPrev = window - a >= 0 ? writes[window - a][k] : 0.0;
            expected = peer.factor * wPrev + peer.f(x, c, windowEnds[window - b]);
          }
          const double error = std::abs(readValues[k] - expected) / std::max(1.0, std::abs(expected));
          maxError = std::max(maxError, error);
        }
    }
    participant.finalize();
    if (opt.expectInitialData) {
      std::printf("%s: initial data of the peer read with max error %.3e\n", opt.participant.c_str(), initialError);
      if (initialError > opt.tolerance) {
        std::fprintf(stderr, "%s: CHECK FAILED: the peer's initial data did not arrive\n", opt.participant.c_str());
        return 1;
      }
      if (opt.check.empty()) std::printf("%s: check passed (initial data)\n", opt.participant.c_str());
    }
    std::printf("%s: %d time windows, t = %g, last value %.10g, max relative error %.3e\n",
                opt.participant.c_str(), window, t, writeValues[0], maxError);
    if (!opt.check.empty() && maxError > opt.tolerance) {
      std::fprintf(stderr, "%s: CHECK FAILED: max relative error %.3e exceeds %.3e\n", opt.participant.c_str(),
                   maxError, opt.tolerance);
      return 1;
    }
    if (!opt.check.empty()) std::printf("%s: check passed (tolerance %.1e)\n", opt.participant.c_str(), opt.tolerance);
  } catch (const couplet::Error &error) {
    std::fprintf(stderr, "%s: error: %s\n", opt.participant.c_str(), error.what());
    return 1;
  }
  return 0;
}

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// The adapter API of Couplet. It has the shape of preCICE v3's precice::Participant;
/// <precice/precice.hpp> maps preCICE's names onto it.
///
/// A typical coupled time loop (implicit coupling):
/// @code
///   couplet::Participant p("Solid", "couplet-config.xml", 0, 1);
///   p.setMeshVertices("Solid-Mesh", coords, ids);
///   p.initialize();
///   while (p.isCouplingOngoing()) {
///     if (p.requiresWritingCheckpoint()) saveState();
///     double dt = std::min(solverDt, p.getMaxTimeStepSize());
///     p.readData("Solid-Mesh", "Force", ids, dt, forces);
///     solve(dt);
///     p.writeData("Solid-Mesh", "Displacement", ids, displacements);
///     p.advance(dt);
///     if (p.requiresReadingCheckpoint()) restoreState();
///   }
///   p.finalize();
/// @endcode
/// Every method throws couplet::Error on misuse or failure; the message names the input
/// and the remedy. When a call fails after the peer connected, the peer is told.
#include <couplet/Error.hpp>
#include <couplet/Export.hpp>
#include <couplet/TimeBreakdown.hpp>
#include <couplet/span.hpp>

#include <memory>
#include <string_view>

namespace couplet {

using VertexID = int;

class ParticipantImpl;

class COUPLET_API Participant {
public:
  /// Reads and validates the configuration; nothing is connected yet.
  /// @param participantName    a <participant name=...> of the configuration
  /// @param configurationFile  path of the XML configuration (preCICE v3 dialect)
  /// @param solverProcessIndex rank of this process in the solver (0 today)
  /// @param solverProcessSize  number of solver processes (1 today)
  Participant(std::string_view participantName, std::string_view configurationFile, int solverProcessIndex,
              int solverProcessSize);
  ~Participant();
  Participant(const Participant &) = delete;
  Participant &operator=(const Participant &) = delete;

  /// Connects to the peers, exchanges meshes, computes mappings and initial data.
  /// @pre all provided meshes are defined; initial data written if requiresInitialData()
  void initialize();
  /// Ends a time step of the given size; exchanges data when the time window is complete.
  /// @pre 0 < computedTimeStepSize <= getMaxTimeStepSize()
  void advance(double computedTimeStepSize);
  /// Closes the connections; writes final logs. Called by the destructor if forgotten.
  void finalize();

  int getMeshDimensions(std::string_view meshName) const;
  int getDataDimensions(std::string_view meshName, std::string_view dataName) const;
  bool isCouplingOngoing() const;
  bool isTimeWindowComplete() const;
  /// The largest step the solver may take now (to the end of the time window).
  double getMaxTimeStepSize() const;
  bool requiresInitialData();
  bool requiresWritingCheckpoint();
  bool requiresReadingCheckpoint();
  bool requiresMeshConnectivityFor(std::string_view meshName) const;
  /// Gradient data are not supported yet: always false.
  bool requiresGradientDataFor(std::string_view meshName, std::string_view dataName) const;

  VertexID setMeshVertex(std::string_view meshName, span<const double> position);
  int getMeshVertexSize(std::string_view meshName) const;
  /// @param positions dimensions values per vertex; @param ids receives one id per vertex
  void setMeshVertices(std::string_view meshName, span<const double> positions, span<VertexID> ids);
  void setMeshEdge(std::string_view meshName, VertexID first, VertexID second);
  void setMeshEdges(std::string_view meshName, span<const VertexID> ids);
  void setMeshTriangle(std::string_view meshName, VertexID first, VertexID second, VertexID third);
  void setMeshTriangles(std::string_view meshName, span<const VertexID> ids);
  void setMeshQuad(std::string_view meshName, VertexID first, VertexID second, VertexID third, VertexID fourth);
  void setMeshQuads(std::string_view meshName, span<const VertexID> ids);
  void setMeshTetrahedron(std::string_view meshName, VertexID first, VertexID second, VertexID third,
                          VertexID fourth);
  void setMeshTetrahedra(std::string_view meshName, span<const VertexID> ids);

  /// @param values getDataDimensions() values per id
  void writeData(std::string_view meshName, std::string_view dataName, span<const VertexID> ids,
                 span<const double> values);
  /// Reads data at time t + relativeReadTime, interpolated in time within the window.
  /// @pre 0 <= relativeReadTime <= getMaxTimeStepSize()
  void readData(std::string_view meshName, std::string_view dataName, span<const VertexID> ids,
                double relativeReadTime, span<double> values) const;

  /// Couplet extension: continue a run that stopped, from the solver's restart state at
  /// @p time (the end of a time window of the earlier run). The coupling starts at that
  /// time in the window that follows; watch-point and iteration logs keep the earlier
  /// run's rows before it. Both participants must restart at the same time: initialize()
  /// fails otherwise. The acceleration starts without the earlier run's history.
  /// Every exchanged data is then initial data (requiresInitialData() is true): the solver
  /// writes the values of its restart state before initialize(), so the first iteration
  /// starts from the state the restart continues, as it would have in the earlier run.
  /// @pre before initialize(); a fixed <time-window-size value="..."/>
  void setStartTime(double time);

  /// Couplet extension, for restarts: writes the coupling history the next windows build
  /// on to @p path: the window-end values the first guess is extrapolated from, and the
  /// quasi-Newton columns kept for reuse with their preconditioner weights (IQN-IMVJ: its
  /// multi-vector Jacobian is not kept; it starts anew). An adapter writes it next to each
  /// restart file of its solver, at the end of the same window.
  /// @pre initialize() was called; at the end of a time window (isTimeWindowComplete())
  ///      or before the first; the file is replaced atomically
  void writeCouplingState(std::string_view path) const;
  /// Couplet extension: a restarted run continues the coupling history of the earlier run
  /// from @p path (writeCouplingState() at the restart time), so that its first windows
  /// iterate as in the run through: without it, the first window starts from the restart
  /// state held still (a jump in velocity for a moving interface) and the acceleration
  /// without columns. initialize() checks that the history fits this run's configuration
  /// (the data extrapolated, the acceleration's kind and size).
  /// @pre after setStartTime(), before initialize(); @throws couplet::Error if the file is
  ///      not the state of this participant at that time
  void readCouplingState(std::string_view path);

  /// Couplet extension: where this participant's time in the library went so far (also
  /// after finalize(), which logs it).
  TimeBreakdown timeBreakdown() const;

private:
  std::unique_ptr<ParticipantImpl> _impl;
};

/// Version string of the library, e.g. "0.1.0".
COUPLET_API const char *versionInformation();

} // namespace couplet

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace couplet::adapter {

/// What a coupling data field means to a solver, from its name in the adapter file
/// ("Force", "Force0", "Displacement-Flap", ... as the preCICE adapters name them).
enum class DataKind {
  Force,             ///< N per vertex (N/m per vertex on a 2D coupling mesh)
  Stress,            ///< traction, N/m^2
  Displacement,      ///< m, from the initial configuration
  DisplacementDelta, ///< m, the change over the time step
};

/// Where the vertices of a coupling mesh sit on the patch or surface.
enum class Location {
  FaceCentres, ///< one vertex per face (fluid: face centres)
  Points,      ///< one vertex per point / node
};

struct DataConfig {
  std::string name; ///< as in the coupling configuration
  DataKind kind = DataKind::Force;
};

/// One interface: a coupling mesh on a patch (fluid) or surface/node set (solid).
struct InterfaceConfig {
  std::string mesh;
  std::string patch;
  Location location = Location::Points;
  std::vector<DataConfig> read;
  std::vector<DataConfig> write;
  std::string where; ///< "file:line" of the entry, for messages
};

/// The adapter file of one participant.
struct AdapterConfig {
  std::string file;
  std::string participant;
  std::string couplingConfig; ///< path, relative paths resolved against the adapter file
  std::vector<InterfaceConfig> interfaces;
};

const char *kindName(DataKind kind);
const char *locationName(Location location);

/// Reads an adapter YAML file. Two layouts are accepted:
///
///     participant: Fluid                          # Couplet's layout
///     coupling-config: ../couplet-config.xml      # (or precice-config-file)
///     interfaces:
///       - {mesh: Fluid-Mesh-Centres, patch: flap, location: face-centres, write-data: [Force]}
///       - {mesh: Fluid-Mesh-Nodes, patch: flap, location: points, read-data: [Displacement]}
///
/// and the preCICE CalculiX adapter's config.yml (participants: NAME: interfaces: with
/// nodes-mesh / faces-mesh / mesh, patch, read-data, write-data; precice-config-file).
/// @param couplingConfig replaces the file's coupling configuration (--config).
/// @throws AdapterError naming the file, line and key of bad input, with the fix.
AdapterConfig readAdapterConfig(const std::string &file, const std::optional<std::string> &couplingConfig = {});

} // namespace couplet::adapter

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "flow/FlowState.hpp"
#include "mesh/MeshFingerprint.hpp"

#include <filesystem>
#include <istream>

namespace couplet::fluid::output {

/// A restart file of the fluid solver: one flow::FlowState (fields, old-time levels, face
/// fluxes and velocities, mesh points, swept volumes, mesh-motion state) with the
/// fingerprint of the mesh it belongs to, so that `couplet-fluid CASE.yml --restart`
/// continues a run exactly where it stopped: a run restarted from the state at t0 gives
/// the same numbers, bit for bit, as the run that went through t0 without stopping.
///
/// Format (native little-endian, version 1): the 8 bytes `CPLFST01`, the fingerprint
/// (hash, cells, faces, internal faces, points), the times and indices, then each array
/// as its name, length, components and values (IEEE doubles), the mesh-motion state, and
/// the 8 bytes `CPLFSEND`. The file is written to PATH.tmp and renamed, so a run killed
/// while writing keeps the previous restart file.
class FlowStateFile final {
public:
  /// @throws FluidError naming @p path when it cannot be written.
  static void write(const std::filesystem::path &path, const flow::FlowState &state, const mesh::MeshFingerprint &mesh);

  /// Reads a state written by write() for the mesh @p mesh.
  /// @throws FluidError naming @p path when it cannot be read, is not a restart file of
  ///         this version, is cut short, or belongs to another mesh (sizes or hash), with
  ///         what to do about it.
  static flow::FlowState read(const std::filesystem::path &path, const mesh::MeshFingerprint &mesh);

private:
  static flow::FlowState read(std::istream &in, const std::filesystem::path &path, const mesh::MeshFingerprint &mesh);
};

} // namespace couplet::fluid::output

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "meshio/GmshFile.hpp"

#include <string>

namespace couplet::fluid::meshio {

class GmshInput;

/// Reads a Gmsh .msh file, format 2.2 or 4.1, ASCII or binary, into a GmshFile: the
/// sections $MeshFormat, $PhysicalNames, $Entities (4.1), $Nodes and $Elements; others
/// ($Periodic, $NodeData, ...) are skipped. Binary files must be little-endian with 4-byte
/// ints and 8-byte doubles (the header's endianness int must read 1).
class GmshFileReader {
public:
  /// @throws FluidError naming the file, the line (text) or byte offset (binary), the
  ///         section and the fix: unknown version, other endianness, truncated file,
  ///         refused element type (higher order, ...), element naming an unknown node.
  static GmshFile read(const std::string &path);

private:
  static void readPhysicalNames(GmshInput &in, GmshFile &file);
};

} // namespace couplet::fluid::meshio

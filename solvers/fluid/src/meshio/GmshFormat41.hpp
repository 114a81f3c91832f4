// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "meshio/GmshFile.hpp"

#include <map>
#include <utility>
#include <vector>

namespace couplet::fluid::meshio {

class GmshInput;

/// The $Entities, $Nodes and $Elements sections of format 4.1 (ASCII and binary: the
/// layout is the same, binary with 4-byte ints and the header's size_t). Nodes and elements
/// come in blocks, one per entity; an element's physical groups are those of its entity in
/// $Entities (the element is listed once per group; 0 when the entity has none).
class GmshFormat41 {
public:
  void readEntities(GmshInput &in);
  void readNodes(GmshInput &in, GmshFile &file) const;
  void readElements(GmshInput &in, GmshFile &file) const;

private:
  std::map<std::pair<int, int>, std::vector<int>> _physicals; ///< (dim, tag) -> groups
};

} // namespace couplet::fluid::meshio

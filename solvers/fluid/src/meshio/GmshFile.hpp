// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace couplet::fluid::meshio {

/// One element of a .msh file as read (first order, type accepted by GmshElementType).
struct GmshElement {
  std::int64_t tag = 0;
  int type = 0;
  int dim = 0;
  int physical = 0;           ///< physical group tag, 0 when the element has none
  std::int64_t position = 0;  ///< line (text) or byte offset (binary), for messages
  std::size_t firstNode = 0;  ///< its node tags: GmshFile::elementNodes[firstNode ...]
};

/// The content of a .msh file (2.2 or 4.1) the fluid mesh needs, in a form independent of
/// the format. An element that belongs to several physical groups appears once per group
/// (as 2.2 writes it; the 4.1 reader expands the groups of its entity likewise).
struct GmshFile {
  std::string path;
  bool binary = false;
  std::map<std::pair<int, int>, std::string> physicalNames; ///< (dim, tag) -> name
  std::unordered_map<std::int64_t, Eigen::Vector3d> nodes;   ///< node tag -> coordinates
  std::vector<GmshElement> elements;
  std::vector<std::int64_t> elementNodes;

  /// "case.msh:12" or "case.msh: byte 1024" for an element's position.
  std::string where(const GmshElement &e) const
  {
    return binary ? path + ": byte " + std::to_string(e.position)
                  : path + ":" + std::to_string(e.position);
  }
};

} // namespace couplet::fluid::meshio

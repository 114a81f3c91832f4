// SPDX-License-Identifier: LGPL-3.0-or-later
#include "analysis/InterfaceSurface.hpp"

#include "element/ReferenceElement.hpp"
#include "util/SolidError.hpp"

#include <algorithm>
#include <cctype>
#include <unordered_map>

namespace couplet::solid::analysis {

InterfaceSurface InterfaceSurface::of(const model::Model &model, const std::string &name)
{
  std::string key = name;
  std::transform(key.begin(), key.end(), key.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  const auto it = model.surfaces.find(key);
  if (it == model.surfaces.end()) {
    std::string known;
    for (const auto &[n, s] : model.surfaces) {
      known += (known.empty() ? "" : ", ") + n;
    }
    throw SolidError("the deck defines no *SURFACE named " + name + " (defined: " +
                     (known.empty() ? "none" : known) +
                     "); add e.g.\n*SURFACE, NAME=" + key + "\n<element>, S2");
  }
  InterfaceSurface out;
  out.name = key;
  std::unordered_map<int, bool> seen;
  for (const model::ElementFace &f : it->second.faces) {
    const model::Element &e = model.elements[model.elementIndex.at(f.element)];
    const element::ElementFace &face = element::ReferenceElement::of(e.type).face(f.face);
    InterfaceSurface::Face entry{f.element, f.face, {}};
    for (int a = 0; a < face.nodeCount; ++a) {
      const int id = e.nodes[static_cast<std::size_t>(face.nodes[static_cast<std::size_t>(a)])];
      entry.nodes.push_back(id);
      if (!seen[id]) {
        seen[id] = true;
        out.nodes.push_back(id);
      }
    }
    out.faces.push_back(std::move(entry));
  }
  out.coordinates.resize(static_cast<Eigen::Index>(out.nodes.size()), 3);
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    const auto &x = model.nodes[model.nodeIndex.at(out.nodes[i])].x;
    out.coordinates.row(static_cast<Eigen::Index>(i)) << x[0], x[1], x[2];
  }
  return out;
}

} // namespace couplet::solid::analysis

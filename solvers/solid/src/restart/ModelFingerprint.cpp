// SPDX-License-Identifier: LGPL-3.0-or-later
#include "restart/ModelFingerprint.hpp"

#include "fe/DofMap.hpp"

#include <cstring>

namespace couplet::solid::restart {
namespace {

class Fnv1a {
public:
  template <class T> void add(T value)
  {
    unsigned char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);
    for (unsigned char b : bytes) {
      _hash = (_hash ^ b) * 1099511628211ULL;
    }
  }
  std::uint64_t value() const { return _hash; }

private:
  std::uint64_t _hash = 14695981039346656037ULL;
};

} // namespace

ModelFingerprint ModelFingerprint::of(const model::Model &model)
{
  Fnv1a h;
  for (const model::Node &n : model.nodes) {
    h.add(static_cast<std::int64_t>(n.id));
    for (double x : n.x) {
      h.add(x);
    }
  }
  for (const model::Element &e : model.elements) {
    h.add(static_cast<std::int64_t>(e.id));
    h.add(static_cast<std::int32_t>(e.type));
    h.add(static_cast<std::uint64_t>(e.nodes.size()));
    for (int n : e.nodes) {
      h.add(static_cast<std::int64_t>(n));
    }
  }
  ModelFingerprint f;
  f.hash = h.value();
  f.nodes = static_cast<std::int64_t>(model.nodes.size());
  f.dofs = fe::DofMap(model).size();
  f.elements = static_cast<std::int64_t>(model.elements.size());
  return f;
}

std::string ModelFingerprint::describe() const
{
  return std::to_string(nodes) + " nodes, " + std::to_string(dofs) + " dofs, " + std::to_string(elements) +
         " elements";
}

} // namespace couplet::solid::restart

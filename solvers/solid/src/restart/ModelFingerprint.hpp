// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "model/Model.hpp"

#include <cstdint>
#include <string>

namespace couplet::solid::restart {

/// What a restart file checks about the model it continues: the counts and a hash
/// (64-bit FNV-1a) of the node ids and coordinates (bit patterns) and of the element ids,
/// types and connectivity, in deck order. Another mesh, a moved node or a renumbered
/// element gives another fingerprint; loads, materials and steps do not enter it.
struct ModelFingerprint {
  std::uint64_t hash = 0;
  std::int64_t nodes = 0;
  std::int64_t dofs = 0;
  std::int64_t elements = 0;

  static ModelFingerprint of(const model::Model &model);
  bool operator==(const ModelFingerprint &o) const
  {
    return hash == o.hash && nodes == o.nodes && dofs == o.dofs && elements == o.elements;
  }
  bool operator!=(const ModelFingerprint &o) const { return !(*this == o); }
  /// "273 nodes, 819 dofs, 40 elements" for messages.
  std::string describe() const;
};

} // namespace couplet::solid::restart

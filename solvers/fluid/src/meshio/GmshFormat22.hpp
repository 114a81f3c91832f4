// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "meshio/GmshFile.hpp"

namespace couplet::fluid::meshio {

class GmshInput;

/// The $Nodes and $Elements sections of the legacy format 2.2 (ASCII and binary). An
/// element's first tag is its physical group (0: none), the second its elementary entity.
class GmshFormat22 {
public:
  static void readNodes(GmshInput &in, GmshFile &file);
  static void readElements(GmshInput &in, GmshFile &file);
};

} // namespace couplet::fluid::meshio

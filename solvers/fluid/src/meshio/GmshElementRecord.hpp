// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "meshio/GmshElementType.hpp"
#include "meshio/GmshInput.hpp"

namespace couplet::fluid::meshio {

/// The accepted type @p type, or a FluidError at the input's position naming the type and
/// the fix (shared by the 2.2 and 4.1 element readers).
inline const GmshElementType &acceptedElementType(const GmshInput &in, int type)
{
  const GmshElementType *t = GmshElementType::find(type);
  if (t == nullptr)
    in.fail("unsupported " + GmshElementType::describe(type) + "; " +
            GmshElementType::fixFor(type));
  return *t;
}

} // namespace couplet::fluid::meshio

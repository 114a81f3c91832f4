// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/GmshFormat22.hpp"

#include "meshio/GmshElementRecord.hpp"
#include "meshio/GmshInput.hpp"

namespace couplet::fluid::meshio {

void GmshFormat22::readNodes(GmshInput &in, GmshFile &file)
{
  const std::int64_t count = in.textInteger();
  if (in.binary())
    in.endLine();
  file.nodes.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t tag = in.integer();
    Eigen::Vector3d x;
    x.x() = in.real();
    x.y() = in.real();
    x.z() = in.real();
    file.nodes[tag] = x;
  }
}

namespace {

/// Reads one element of type @p t (its tag and, in text, its type already read).
void readElement(GmshInput &in, GmshFile &file, const GmshElementType &t, std::int64_t tag,
                 int tagCount, std::int64_t position)
{
  GmshElement e;
  e.tag = tag;
  e.type = t.type;
  e.dim = t.dim;
  e.position = position;
  for (int k = 0; k < tagCount; ++k) {
    const int value = in.integer();
    if (k == 0)
      e.physical = value;
  }
  e.firstNode = file.elementNodes.size();
  for (int n = 0; n < t.nodeCount; ++n)
    file.elementNodes.push_back(in.integer());
  if (t.dim >= 2)
    file.elements.push_back(e);
  else
    file.elementNodes.resize(e.firstNode);
}

} // namespace

void GmshFormat22::readElements(GmshInput &in, GmshFile &file)
{
  const std::int64_t count = in.textInteger();
  if (!in.binary()) {
    for (std::int64_t i = 0; i < count; ++i) {
      in.skipSpace();
      const std::int64_t position = in.position();
      const std::int64_t tag = in.integer();
      const GmshElementType &t = acceptedElementType(in, in.integer());
      const int tagCount = in.integer();
      readElement(in, file, t, tag, tagCount, position);
    }
    return;
  }
  in.endLine();
  std::int64_t done = 0;
  while (done < count) {
    // binary 2.2: blocks headed by (type, number of elements, number of tags)
    const std::int64_t headerPosition = in.position();
    const int type = in.integer();
    const int blockCount = in.integer();
    const int tagCount = in.integer();
    if (blockCount <= 0 || tagCount < 0)
      in.fail("damaged element block header at byte " + std::to_string(headerPosition) +
              "; write the mesh again");
    const GmshElementType &t = acceptedElementType(in, type);
    for (int i = 0; i < blockCount; ++i) {
      const std::int64_t position = in.position();
      const std::int64_t tag = in.integer();
      readElement(in, file, t, tag, tagCount, position);
    }
    done += blockCount;
  }
}

} // namespace couplet::fluid::meshio

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/GmshFormat41.hpp"

#include "meshio/GmshElementRecord.hpp"
#include "meshio/GmshInput.hpp"

namespace couplet::fluid::meshio {

namespace {

std::int64_t count(GmshInput &in, const char *what)
{
  const std::int64_t n = in.size();
  if (n < 0)
    in.fail(std::string("negative number of ") + what + "; the file is damaged: write it again");
  return n;
}

} // namespace

void GmshFormat41::readEntities(GmshInput &in)
{
  std::int64_t counts[4];
  for (auto &c : counts)
    c = count(in, "entities");
  for (int dim = 0; dim < 4; ++dim) {
    for (std::int64_t i = 0; i < counts[dim]; ++i) {
      const int tag = in.integer();
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k)
        in.real(); // point coordinates or bounding box
      std::vector<int> &groups = _physicals[{dim, tag}];
      const std::int64_t physicalCount = count(in, "physical tags");
      for (std::int64_t k = 0; k < physicalCount; ++k)
        groups.push_back(in.integer());
      if (dim > 0) {
        const std::int64_t boundCount = count(in, "bounding entities");
        for (std::int64_t k = 0; k < boundCount; ++k)
          in.integer();
      }
    }
  }
}

void GmshFormat41::readNodes(GmshInput &in, GmshFile &file) const
{
  const std::int64_t blocks = count(in, "node blocks");
  const std::int64_t total = count(in, "nodes");
  in.size(); // minimum and maximum node tags: the tags are mapped, gaps allowed
  in.size();
  file.nodes.reserve(static_cast<std::size_t>(total));
  std::vector<std::int64_t> tags;
  for (std::int64_t b = 0; b < blocks; ++b) {
    const int dim = in.integer();
    in.integer(); // entity tag
    const int parametric = in.integer();
    const std::int64_t n = count(in, "nodes in a block");
    tags.resize(static_cast<std::size_t>(n));
    for (auto &tag : tags)
      tag = in.size();
    for (const std::int64_t tag : tags) {
      Eigen::Vector3d x;
      x.x() = in.real();
      x.y() = in.real();
      x.z() = in.real();
      for (int k = 0; parametric != 0 && k < dim; ++k)
        in.real(); // parametric coordinates on the entity, unused
      file.nodes[tag] = x;
    }
  }
}

void GmshFormat41::readElements(GmshInput &in, GmshFile &file) const
{
  const std::int64_t blocks = count(in, "element blocks");
  count(in, "elements");
  in.size(); // minimum and maximum element tags
  in.size();
  static const std::vector<int> none{0};
  for (std::int64_t b = 0; b < blocks; ++b) {
    const int dim = in.integer();
    const int entity = in.integer();
    const GmshElementType &t = acceptedElementType(in, in.integer());
    const std::int64_t n = count(in, "elements in a block");
    const auto groups = _physicals.find({dim, entity});
    const std::vector<int> &physicals =
        groups == _physicals.end() || groups->second.empty() ? none : groups->second;
    for (std::int64_t i = 0; i < n; ++i) {
      in.skipSpaceIfText();
      GmshElement e;
      e.position = in.position();
      e.tag = in.size();
      e.type = t.type;
      e.dim = t.dim;
      e.firstNode = file.elementNodes.size();
      for (int k = 0; k < t.nodeCount; ++k)
        file.elementNodes.push_back(in.size());
      if (t.dim < 2) {
        file.elementNodes.resize(e.firstNode);
        continue;
      }
      // once per physical group (volumes: the cell is kept once by the mesh builder)
      for (const int physical : physicals) {
        e.physical = physical;
        file.elements.push_back(e);
      }
    }
  }
}

} // namespace couplet::fluid::meshio

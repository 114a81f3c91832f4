// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/GmshPolyMeshBuilder.hpp"

#include "meshio/GmshElementType.hpp"
#include "util/FluidError.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace couplet::fluid::meshio {

namespace {

using FaceKey = std::array<int, 4>; ///< sorted point indices, -1 after a triangle's three

struct FaceKeyHash {
  std::size_t operator()(const FaceKey &k) const
  {
    std::size_t h = 0;
    for (const int v : k)
      h = h * 1000003u ^ static_cast<std::size_t>(v + 1);
    return h;
  }
};

FaceKey keyOf(const std::vector<int> &points)
{
  FaceKey k{-1, -1, -1, -1};
  // insertion sort of 3 or 4 values (std::sort on a part of the array draws a false
  // -Warray-bounds from GCC 12)
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t j = i;
    for (; j > 0 && k[j - 1] > points[i]; --j)
      k[j] = k[j - 1];
    k[j] = points[i];
  }
  return k;
}

/// One face of the cells: its points in the owner's outward order.
struct CellFace {
  int owner = 0;
  int localFace = 0;
  int neighbour = -1;
  int patch = -1; ///< index into the patch list, -1 until a boundary element claims it
  std::vector<int> points;
};

const char *const surfaceFix =
    "list every boundary surface in a physical group in the .geo, e.g. "
    "`Physical Surface(\"walls\", 3) = {1, 2};`, and mesh again";

class Builder {
public:
  Builder(const GmshFile &file) : _file(file) {}

  mesh::PolyMesh run(const std::map<std::string, mesh::PatchType> &patchTypes)
  {
    collectCells();
    numberPoints();
    buildFaces();
    makePatches(patchTypes);
    claimBoundaryFaces();
    return assemble();
  }

private:
  const std::int64_t *nodesOf(const GmshElement &e) const
  {
    return _file.elementNodes.data() + e.firstNode;
  }

  void collectCells()
  {
    for (const GmshElement &e : _file.elements)
      if (e.dim == 3)
        _cells.push_back(&e);
    if (_cells.empty())
      throw FluidError(_file.path + ": the mesh has no 3D elements (tetrahedra, hexahedra, "
                       "prisms, pyramids); mesh in 3D (`gmsh -3`), extrude a 2D case one "
                       "cell thick (`Extrude {0, 0, h} { Surface{1}; Layers{1}; Recombine; }`)"
                       " and, if it has physical groups, add a `Physical Volume(\"fluid\") = "
                       "{...};` (Gmsh saves only elements in a physical group then)");
    // Order by the sorted node tags, not by element tag: 2.2 files renumber elements type by
    // type, 4.1 keeps Gmsh's numbering, but both keep the node tags.
    std::vector<std::pair<std::vector<std::int64_t>, const GmshElement *>> keyed;
    keyed.reserve(_cells.size());
    for (const GmshElement *e : _cells) {
      const std::int64_t *n = nodesOf(*e);
      std::vector<std::int64_t> key(n, n + GmshElementType::find(e->type)->nodeCount);
      std::sort(key.begin(), key.end());
      keyed.emplace_back(std::move(key), e);
    }
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto &a, const auto &b) { return a.first < b.first; });
    _cells.clear();
    for (std::size_t i = 0; i < keyed.size(); ++i)
      if (i == 0 || keyed[i].first != keyed[i - 1].first) // once per physical volume
        _cells.push_back(keyed[i].second);
  }

  void numberPoints()
  {
    std::vector<std::int64_t> used;
    for (const GmshElement *e : _cells) {
      const int n = GmshElementType::find(e->type)->nodeCount;
      for (int k = 0; k < n; ++k) {
        const std::int64_t tag = nodesOf(*e)[k];
        if (_file.nodes.find(tag) == _file.nodes.end())
          throw FluidError(_file.where(*e) + ": element " + std::to_string(e->tag) +
                           " names node " + std::to_string(tag) +
                           ", which $Nodes does not list; the file is damaged: write it "
                           "again with gmsh");
        used.push_back(tag);
      }
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    _points.reserve(used.size());
    for (const std::int64_t tag : used) {
      _pointOf[tag] = static_cast<int>(_points.size());
      _points.push_back(_file.nodes.at(tag));
    }
  }

  std::vector<int> pointsOf(const GmshElement &e, const std::vector<int> &local) const
  {
    std::vector<int> p;
    for (const int k : local)
      p.push_back(_pointOf.at(nodesOf(e)[k]));
    return p;
  }

  void buildFaces()
  {
    for (std::size_t c = 0; c < _cells.size(); ++c) {
      const GmshElement &e = *_cells[c];
      const auto &faces = gmshCellFaces(e.type);
      for (std::size_t f = 0; f < faces.size(); ++f) {
        CellFace face;
        face.owner = static_cast<int>(c);
        face.localFace = static_cast<int>(f);
        face.points = pointsOf(e, faces[f]);
        const FaceKey key = keyOf(face.points);
        const auto [it, inserted] = _faceOf.try_emplace(key, static_cast<int>(_faces.size()));
        if (inserted) {
          _faces.push_back(std::move(face));
          continue;
        }
        CellFace &first = _faces[static_cast<std::size_t>(it->second)];
        if (first.owner == face.owner || first.neighbour != -1)
          throw FluidError(_file.where(e) + ": element " + std::to_string(e.tag) +
                           (first.owner == face.owner
                                ? " has two faces on the same points (repeated nodes)"
                                : " shares its face " + coordinates(face.points) +
                                      " with two other cells") +
                           "; the mesh is not a valid volume mesh: check the .geo for "
                           "overlapping or duplicated volumes and mesh again");
        first.neighbour = face.owner;
      }
    }
  }

  std::string coordinates(const std::vector<int> &points) const
  {
    std::ostringstream s;
    s.precision(6);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d &x = _points[static_cast<std::size_t>(points[i])];
      s << (i == 0 ? "" : " ") << "(" << x.x() << " " << x.y() << " " << x.z()
        << ")";
    }
    return s.str();
  }

  std::string groupName(int tag) const
  {
    const auto it = _file.physicalNames.find({2, tag});
    return it == _file.physicalNames.end() ? "physical surface " + std::to_string(tag)
                                           : "'" + it->second + "'";
  }

  void makePatches(const std::map<std::string, mesh::PatchType> &patchTypes)
  {
    std::set<int> tags;
    for (const auto &[key, name] : _file.physicalNames)
      if (key.first == 2)
        tags.insert(key.second);
    for (const GmshElement &e : _file.elements)
      if (e.dim == 2 && e.physical != 0) {
        if (_file.physicalNames.find({2, e.physical}) == _file.physicalNames.end())
          throw FluidError(_file.where(e) + ": physical surface " +
                           std::to_string(e.physical) +
                           " has no name in $PhysicalNames; patches are named after their "
                           "group: give it one in the .geo, `Physical Surface(\"inlet\", " +
                           std::to_string(e.physical) + ") = {...};`");
        tags.insert(e.physical);
      }
    std::map<std::string, int> byName;
    for (const int tag : tags) {
      mesh::Patch p;
      p.name = _file.physicalNames.at({2, tag});
      if (!byName.emplace(p.name, tag).second)
        throw FluidError(_file.path + ": physical surfaces " + std::to_string(byName[p.name]) +
                         " and " + std::to_string(tag) + " are both named '" + p.name +
                         "'; a patch is one group: merge them in the .geo "
                         "(`Physical Surface(\"" + p.name + "\") = {1, 2};`)");
      _patchOf[tag] = static_cast<int>(_patches.size());
      _patches.push_back(p);
    }
    for (const auto &[name, type] : patchTypes) {
      const auto it = std::find_if(_patches.begin(), _patches.end(),
                                   [&](const mesh::Patch &p) { return p.name == name; });
      if (it == _patches.end()) {
        std::string names;
        for (const auto &p : _patches)
          names += (names.empty() ? "" : ", ") + p.name;
        throw FluidError(_file.path + ": a type is given for patch '" + name +
                         "', but the mesh has no physical surface of that name; its patches "
                         "are: " + (names.empty() ? "(none)" : names) +
                         "; correct the name in the case file or the .geo");
      }
      it->type = type;
    }
  }

  void claimBoundaryFaces()
  {
    int unmatched = 0;
    std::string example;
    for (const GmshElement &e : _file.elements) {
      if (e.dim != 2 || e.physical == 0)
        continue;
      const int n = GmshElementType::find(e.type)->nodeCount;
      std::vector<int> points;
      for (int k = 0; k < n; ++k) {
        const auto it = _pointOf.find(nodesOf(e)[k]);
        if (it == _pointOf.end())
          break;
        points.push_back(it->second);
      }
      const auto it = points.size() == static_cast<std::size_t>(n) ? _faceOf.find(keyOf(points))
                                                                    : _faceOf.end();
      if (it == _faceOf.end()) {
        if (unmatched++ == 0)
          example = _file.where(e) + " (element " + std::to_string(e.tag) + " of " +
                    groupName(e.physical) + ")";
        continue;
      }
      CellFace &face = _faces[static_cast<std::size_t>(it->second)];
      const int patch = _patchOf.at(e.physical);
      if (face.neighbour != -1)
        throw FluidError(_file.where(e) + ": element " + std::to_string(e.tag) + " of " +
                         groupName(e.physical) + " lies between two cells, at " +
                         coordinates(face.points) +
                         "; patches must be on the boundary (internal surfaces are not read): "
                         "remove the surface from the physical group, or split the volume");
      if (face.patch != -1 && face.patch != patch)
        throw FluidError(_file.where(e) + ": the face " + coordinates(face.points) +
                         " is in two physical surfaces, '" +
                         _patches[static_cast<std::size_t>(face.patch)].name + "' and '" +
                         _patches[static_cast<std::size_t>(patch)].name +
                         "'; a boundary face belongs to one patch: list its surface in one "
                         "Physical Surface only");
      face.patch = patch;
    }
    if (unmatched > 0)
      throw FluidError(_file.path + ": " + std::to_string(unmatched) +
                       " boundary element(s) in physical surfaces match no face of a 3D cell, "
                       "e.g. " + example +
                       "; a patch must lie on the boundary of the meshed volume: check the "
                       "surfaces listed in the physical group, and that the volume is meshed "
                       "conformally with them (`Physical Volume` present, mesh again)");
    int orphans = 0;
    std::string orphan;
    for (const CellFace &f : _faces)
      if (f.neighbour == -1 && f.patch == -1 && orphans++ == 0)
        orphan = coordinates(f.points) + " (a face of cell element " +
                 std::to_string(_cells[static_cast<std::size_t>(f.owner)]->tag) + ")";
    if (orphans > 0)
      throw FluidError(_file.path + ": " + std::to_string(orphans) +
                       " boundary face(s) are in no physical surface, e.g. the face at " +
                       orphan + "; " + surfaceFix);
  }

  mesh::PolyMesh assemble()
  {
    std::vector<const CellFace *> order;
    order.reserve(_faces.size());
    for (const CellFace &f : _faces)
      order.push_back(&f);
    // internal first (by owner, neighbour), then boundary by patch and owner
    const auto rank = [](const CellFace *f) {
      return std::make_tuple(f->neighbour == -1 ? 1 : 0, f->patch, f->owner, f->neighbour,
                             f->localFace);
    };
    std::sort(order.begin(), order.end(),
              [&](const CellFace *a, const CellFace *b) { return rank(a) < rank(b); });
    std::vector<int> offsets{0}, facePoints, owner, neighbour;
    for (const CellFace *f : order) {
      facePoints.insert(facePoints.end(), f->points.begin(), f->points.end());
      offsets.push_back(static_cast<int>(facePoints.size()));
      owner.push_back(f->owner);
      if (f->neighbour != -1)
        neighbour.push_back(f->neighbour);
    }
    int start = static_cast<int>(neighbour.size());
    for (std::size_t p = 0; p < _patches.size(); ++p) {
      _patches[p].start = start;
      _patches[p].size = static_cast<int>(
          std::count_if(_faces.begin(), _faces.end(), [&](const CellFace &f) {
            return f.neighbour == -1 && f.patch == static_cast<int>(p);
          }));
      start += _patches[p].size;
    }
    return mesh::PolyMesh(std::move(_points), std::move(offsets), std::move(facePoints),
                          std::move(owner), std::move(neighbour), std::move(_patches),
                          _file.path);
  }

  const GmshFile &_file;
  std::vector<const GmshElement *> _cells;
  std::unordered_map<std::int64_t, int> _pointOf;
  std::vector<Eigen::Vector3d> _points;
  std::vector<CellFace> _faces;
  std::unordered_map<FaceKey, int, FaceKeyHash> _faceOf;
  std::vector<mesh::Patch> _patches;
  std::map<int, int> _patchOf;
};

} // namespace

mesh::PolyMesh GmshPolyMeshBuilder::build(const GmshFile &file,
                                          const std::map<std::string, mesh::PatchType> &patchTypes)
{
  return Builder(file).run(patchTypes);
}

} // namespace couplet::fluid::meshio

// SPDX-License-Identifier: LGPL-3.0-or-later
// Structured box meshes of any solid element type, written as .inp text, for the
// linear static tests. Nodes live on a lattice with twice the element resolution (so
// that mid-side nodes are shared between elements); corner nodes inside the box can be
// moved to distort the mesh while keeping the box faces plane.
#pragma once
#include "element/ReferenceElement.hpp"
#include "model/ElementType.hpp"

#include <array>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace couplet::solid::testing {

using Lattice = std::array<int, 3>;

/// *BOUNDARY data lines "node, first, last" for every node of @p nodes.
inline std::string boundaryLines(const std::vector<int> &nodes, int first, int last)
{
  std::ostringstream s;
  for (int n : nodes) {
    s << n << ", " << first << ", " << last << "\n";
  }
  return s.str();
}

class BoxMesh {
public:
  /// @param cells elements per direction (tetrahedra: 6 per cell, Kuhn subdivision)
  /// @param size box edge lengths
  /// @param distortion interior corner nodes move by up to this fraction of a cell
  BoxMesh(model::ElementType type, Lattice cells, std::array<double, 3> size,
          double distortion = 0.0)
      : _type(type), _cells(cells), _size(size), _distortion(distortion)
  {
    const bool tet = type == model::ElementType::C3D4 || type == model::ElementType::C3D10;
    for (int k = 0; k < cells[2]; ++k) {
      for (int j = 0; j < cells[1]; ++j) {
        for (int i = 0; i < cells[0]; ++i) {
          const Lattice o{2 * i, 2 * j, 2 * k};
          if (tet) {
            addTets(o);
          } else {
            addHex(o);
          }
        }
      }
    }
  }

  model::ElementType type() const { return _type; }
  const Lattice &cells() const { return _cells; }

  /// Physical position of a lattice point.
  std::array<double, 3> position(const Lattice &L) const
  {
    Lattice odd{L[0] % 2, L[1] % 2, L[2] % 2};
    if (odd[0] + odd[1] + odd[2] > 0) {
      const auto a = position({L[0] - odd[0], L[1] - odd[1], L[2] - odd[2]});
      const auto b = position({L[0] + odd[0], L[1] + odd[1], L[2] + odd[2]});
      return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    }
    std::array<double, 3> x{};
    for (int c = 0; c < 3; ++c) {
      const double h = _size[c] / _cells[c];
      x[c] = L[c] / 2 * h;
      if (L[c] > 0 && L[c] < 2 * _cells[c]) {
        const int hash = (L[0] * 7 + L[1] * 13 + L[2] * 5 + c * 11) % 7;
        x[c] += _distortion * h * (hash - 3) / 3.0;
      }
    }
    return x;
  }

  int nodeId(const Lattice &L) const
  {
    return 1 + L[0] + (2 * _cells[0] + 1) * (L[1] + (2 * _cells[1] + 1) * L[2]);
  }

  /// Lattice coordinates of the used nodes, by node id.
  const std::map<int, Lattice> &nodes() const { return _nodes; }

  /// Ids of the nodes whose lattice point satisfies @p pred.
  std::vector<int> nodesWhere(const std::function<bool(const Lattice &)> &pred) const
  {
    std::vector<int> ids;
    for (const auto &[id, L] : _nodes) {
      if (pred(L)) {
        ids.push_back(id);
      }
    }
    return ids;
  }

  /// (element id, face number) of the element faces whose nodes all satisfy @p pred.
  std::vector<std::pair<int, int>>
  facesWhere(const std::function<bool(const Lattice &)> &pred) const
  {
    const element::ReferenceElement &ref = element::ReferenceElement::of(_type);
    std::vector<std::pair<int, int>> faces;
    for (std::size_t e = 0; e < _elements.size(); ++e) {
      for (int f = 1; f <= ref.faceCount(); ++f) {
        const element::ElementFace &face = ref.face(f);
        bool all = true;
        for (int i = 0; i < face.nodeCount; ++i) {
          all = all && pred(_elements[e][static_cast<std::size_t>(face.nodes[i])]);
        }
        if (all) {
          faces.emplace_back(static_cast<int>(e) + 1, f);
        }
      }
    }
    return faces;
  }

  /// *NODE and *ELEMENT (ELSET=EALL) blocks.
  std::string deck() const
  {
    std::ostringstream s;
    s.precision(17);
    s << "*NODE, NSET=NALL\n";
    for (const auto &[id, L] : _nodes) {
      const auto x = position(L);
      s << id << ", " << x[0] << ", " << x[1] << ", " << x[2] << "\n";
    }
    s << "*ELEMENT, TYPE=" << model::elementTypeName(_type) << ", ELSET=EALL\n";
    for (std::size_t e = 0; e < _elements.size(); ++e) {
      s << e + 1;
      for (std::size_t a = 0; a < _elements[e].size(); ++a) {
        // At most 16 entries per line (as ccx): a line ending with a comma continues.
        s << (a == 15 ? ",\n" : ", ") << nodeId(_elements[e][a]);
      }
      s << "\n";
    }
    return s.str();
  }

private:
  static Lattice mid(const Lattice &a, const Lattice &b)
  {
    return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
  }

  void add(std::vector<Lattice> element)
  {
    for (const Lattice &L : element) {
      _nodes[nodeId(L)] = L;
    }
    _elements.push_back(std::move(element));
  }

  void addHex(const Lattice &o)
  {
    static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                     {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    static const int edge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                    {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::vector<Lattice> e;
    for (const auto &c : corner) {
      e.push_back({o[0] + 2 * c[0], o[1] + 2 * c[1], o[2] + 2 * c[2]});
    }
    if (model::nodesPerElement(_type) == 20) {
      for (const auto &ed : edge) {
        e.push_back(mid(e[static_cast<std::size_t>(ed[0])], e[static_cast<std::size_t>(ed[1])]));
      }
    }
    add(std::move(e));
  }

  void addTets(const Lattice &o)
  {
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                   {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    static const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    for (int p = 0; p < 6; ++p) {
      std::vector<Lattice> e{o};
      Lattice v = o;
      for (int s = 0; s < 3; ++s) {
        v[static_cast<std::size_t>(perm[p][s])] += 2;
        e.push_back(v);
      }
      // Keep det J > 0: swap two corners of a left-handed tetrahedron.
      std::array<int, 3> d1{}, d2{}, d3{};
      for (std::size_t c = 0; c < 3; ++c) {
        d1[c] = e[1][c] - e[0][c];
        d2[c] = e[2][c] - e[0][c];
        d3[c] = e[3][c] - e[0][c];
      }
      const int volume = d1[0] * (d2[1] * d3[2] - d2[2] * d3[1]) -
                         d1[1] * (d2[0] * d3[2] - d2[2] * d3[0]) +
                         d1[2] * (d2[0] * d3[1] - d2[1] * d3[0]);
      if (volume < 0) {
        std::swap(e[1], e[2]);
      }
      if (model::nodesPerElement(_type) == 10) {
        for (const auto &ed : edge) {
          e.push_back(mid(e[static_cast<std::size_t>(ed[0])], e[static_cast<std::size_t>(ed[1])]));
        }
      }
      add(std::move(e));
    }
  }

  model::ElementType _type;
  Lattice _cells;
  std::array<double, 3> _size;
  double _distortion;
  std::map<int, Lattice> _nodes;
  std::vector<std::vector<Lattice>> _elements;
};

} // namespace couplet::solid::testing

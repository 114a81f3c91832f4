// SPDX-License-Identifier: LGPL-3.0-or-later
#include "mesh/PolyMeshGeometry.hpp"

#include <Eigen/Geometry>

#include <cstddef>

namespace couplet::fluid::mesh {

void PolyMeshGeometry::faces(const std::vector<Eigen::Vector3d> &points,
                             const std::vector<int> &faceOffsets, const std::vector<int> &facePoints,
                             std::vector<Eigen::Vector3d> &centres, std::vector<Eigen::Vector3d> &areas)
{
  const std::size_t n = faceOffsets.empty() ? 0 : faceOffsets.size() - 1;
  centres.assign(n, Eigen::Vector3d::Zero());
  areas.assign(n, Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < n; ++f) {
    const int begin = faceOffsets[f];
    const int count = faceOffsets[f + 1] - begin;
    const int *ids = facePoints.data() + begin;
    if (count == 3) {
      // A triangle exactly: no fan (it would give the same area, and a centroid only to round-off).
      const Eigen::Vector3d &a = points[ids[0]], &b = points[ids[1]], &c = points[ids[2]];
      centres[f] = (a + b + c) / 3.0;
      areas[f] = 0.5 * (b - a).cross(c - a);
      continue;
    }
    Eigen::Vector3d estimate = Eigen::Vector3d::Zero();
    for (int i = 0; i < count; ++i)
      estimate += points[ids[i]];
    estimate /= count;
    Eigen::Vector3d sumN = Eigen::Vector3d::Zero();
    Eigen::Vector3d sumAc = Eigen::Vector3d::Zero();
    double sumA = 0.0;
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector3d &a = points[ids[i]];
      const Eigen::Vector3d &b = points[ids[i + 1 < count ? i + 1 : 0]];
      const Eigen::Vector3d c = a + b + estimate; // 3 x the triangle's centroid
      const Eigen::Vector3d normal = (b - a).cross(estimate - a);
      const double area = normal.norm();
      sumN += normal;
      sumA += area;
      sumAc += area * c;
    }
    // A collapsed face (sumA = 0) keeps its point average; PolyMesh reports its zero area.
    centres[f] = sumA > 0.0 ? Eigen::Vector3d(sumAc / (3.0 * sumA)) : estimate;
    areas[f] = 0.5 * sumN;
  }
}

void PolyMeshGeometry::cells(int cellCount, const std::vector<int> &owner,
                             const std::vector<int> &neighbour,
                             const std::vector<Eigen::Vector3d> &faceCentres,
                             const std::vector<Eigen::Vector3d> &faceAreas,
                             std::vector<Eigen::Vector3d> &centres, std::vector<double> &volumes)
{
  const std::size_t nFaces = owner.size();
  const std::size_t nInternal = neighbour.size();
  // The apex: the average of the cell's face centres.
  std::vector<Eigen::Vector3d> apex(cellCount, Eigen::Vector3d::Zero());
  std::vector<int> faceCount(cellCount, 0);
  for (std::size_t f = 0; f < nFaces; ++f) {
    apex[owner[f]] += faceCentres[f];
    ++faceCount[owner[f]];
  }
  for (std::size_t f = 0; f < nInternal; ++f) {
    apex[neighbour[f]] += faceCentres[f];
    ++faceCount[neighbour[f]];
  }
  for (int c = 0; c < cellCount; ++c)
    if (faceCount[c] > 0)
      apex[c] /= faceCount[c];

  centres.assign(cellCount, Eigen::Vector3d::Zero());
  volumes.assign(cellCount, 0.0);
  auto addPyramid = [&](int cell, std::size_t f, double sign) {
    // 3 x the pyramid's volume, positive when S_f points away from the apex.
    const double volume3 = sign * faceAreas[f].dot(faceCentres[f] - apex[cell]);
    centres[cell] += volume3 * (0.75 * faceCentres[f] + 0.25 * apex[cell]);
    volumes[cell] += volume3;
  };
  for (std::size_t f = 0; f < nFaces; ++f)
    addPyramid(owner[f], f, 1.0);
  for (std::size_t f = 0; f < nInternal; ++f)
    addPyramid(neighbour[f], f, -1.0);
  for (int c = 0; c < cellCount; ++c) {
    // A flat or inverted cell keeps its apex as centre; PolyMesh reports its volume.
    centres[c] = volumes[c] > 0.0 ? Eigen::Vector3d(centres[c] / volumes[c]) : apex[c];
    volumes[c] /= 3.0;
  }
}

} // namespace couplet::fluid::mesh

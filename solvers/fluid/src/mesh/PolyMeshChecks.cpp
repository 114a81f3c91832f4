// SPDX-License-Identifier: LGPL-3.0-or-later
#include "mesh/PolyMeshChecks.hpp"

#include "util/FluidError.hpp"

#include <algorithm>
#include <cstddef>
#include <set>
#include <sstream>

namespace couplet::fluid::mesh {
namespace {

[[noreturn]] void fail(const std::string &source, const std::string &message)
{
  throw FluidError(source + ": " + message);
}

std::string facePointList(const std::vector<int> &faceOffsets, const std::vector<int> &facePoints,
                          std::size_t f)
{
  std::ostringstream out;
  out << "(";
  for (int i = faceOffsets[f]; i < faceOffsets[f + 1]; ++i)
    out << (i > faceOffsets[f] ? " " : "") << facePoints[i];
  out << ")";
  return out.str();
}

} // namespace

void PolyMeshChecks::faces(int pointCount, const std::vector<int> &faceOffsets,
                           const std::vector<int> &facePoints, const std::string &source)
{
  if (pointCount == 0)
    fail(source, "the mesh has no points; give the point coordinates");
  if (faceOffsets.empty() || faceOffsets.front() != 0)
    fail(source, "face offsets must start with 0 (faceOffsets has size faceCount + 1)");
  if (faceOffsets.back() != static_cast<int>(facePoints.size()))
    fail(source, "the last face offset is " + std::to_string(faceOffsets.back()) + " but there are " +
                     std::to_string(facePoints.size()) + " face point indices; they must be equal");
  for (std::size_t f = 0; f + 1 < faceOffsets.size(); ++f) {
    const int count = faceOffsets[f + 1] - faceOffsets[f];
    if (count < 3)
      fail(source, "face " + std::to_string(f) + " has " + std::to_string(count) +
                       " points; a face needs at least 3 (remove collapsed faces)");
    for (int i = faceOffsets[f]; i < faceOffsets[f + 1]; ++i)
      if (facePoints[i] < 0 || facePoints[i] >= pointCount)
        fail(source, "face " + std::to_string(f) + " " + facePointList(faceOffsets, facePoints, f) +
                         ": point index " + std::to_string(facePoints[i]) + " is out of range 0.." +
                         std::to_string(pointCount - 1) + " (the mesh has " +
                         std::to_string(pointCount) + " points)");
  }
}

int PolyMeshChecks::cells(int faceCount, const std::vector<int> &owner,
                          const std::vector<int> &neighbour, const std::string &source)
{
  if (static_cast<int>(owner.size()) != faceCount)
    fail(source, "there are " + std::to_string(faceCount) + " faces but " +
                     std::to_string(owner.size()) + " owners; give one owner cell per face");
  if (neighbour.size() > owner.size())
    fail(source, "there are " + std::to_string(neighbour.size()) + " neighbours but only " +
                     std::to_string(faceCount) +
                     " faces; give one neighbour per internal face (internal faces first)");
  const int nInternal = static_cast<int>(neighbour.size());
  int cellCount = 0;
  for (int f = 0; f < faceCount; ++f) {
    if (owner[f] < 0)
      fail(source, "face " + std::to_string(f) + ": owner cell " + std::to_string(owner[f]) +
                       " is negative; cells are numbered from 0");
    cellCount = std::max(cellCount, owner[f] + 1);
  }
  for (int f = 0; f < nInternal; ++f) {
    const std::string face = "internal face " + std::to_string(f);
    if (neighbour[f] <= owner[f])
      fail(source, face + ": neighbour " + std::to_string(neighbour[f]) + " is not greater than owner " +
                       std::to_string(owner[f]) +
                       "; the owner of an internal face is the lower-numbered cell (swap them and "
                       "reverse the face's point order)");
    if (f > 0 && (owner[f] < owner[f - 1] || (owner[f] == owner[f - 1] && neighbour[f] < neighbour[f - 1])))
      fail(source, face + " (owner " + std::to_string(owner[f]) + ", neighbour " +
                       std::to_string(neighbour[f]) + ") comes after internal face " +
                       std::to_string(f - 1) + " (owner " + std::to_string(owner[f - 1]) +
                       ", neighbour " + std::to_string(neighbour[f - 1]) +
                       "): internal faces must be in upper-triangular order, sorted by owner then "
                       "neighbour (OpenFOAM: renumberMesh)");
    cellCount = std::max(cellCount, neighbour[f] + 1);
  }
  if (cellCount == 0)
    fail(source, "the mesh has no cells; give at least one face with an owner");
  std::vector<int> faces(cellCount, 0);
  for (int f = 0; f < faceCount; ++f)
    ++faces[owner[f]];
  for (int f = 0; f < nInternal; ++f)
    ++faces[neighbour[f]];
  for (int c = 0; c < cellCount; ++c) {
    if (faces[c] == 0)
      fail(source, "cell " + std::to_string(c) + " has no faces, but cells up to " +
                       std::to_string(cellCount - 1) +
                       " are named: number the cells 0..n-1 without gaps");
    if (faces[c] < 4)
      fail(source, "cell " + std::to_string(c) + " has " + std::to_string(faces[c]) +
                       " faces; a closed cell needs at least 4");
  }
  return cellCount;
}

void PolyMeshChecks::patches(int faceCount, int internalFaceCount, const std::vector<Patch> &patches,
                             const std::string &source)
{
  std::set<std::string> names;
  int expectedStart = internalFaceCount;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const Patch &patch = patches[p];
    const std::string where = "patch " + std::to_string(p) + " '" + patch.name + "'";
    if (patch.name.empty())
      fail(source, "patch " + std::to_string(p) + " has no name; give every patch a name");
    if (!names.insert(patch.name).second)
      fail(source, where + ": the name is used by an earlier patch; patch names must be distinct");
    if (patch.size < 0)
      fail(source, where + ": size " + std::to_string(patch.size) + " is negative");
    if (patch.start != expectedStart)
      fail(source, where + ": starts at face " + std::to_string(patch.start) + ", expected " +
                       std::to_string(expectedStart) +
                       (p == 0 ? " (the first boundary face, after the internal faces)"
                               : " (right after the previous patch)") +
                       "; patches are contiguous and in face order");
    expectedStart += patch.size;
  }
  if (expectedStart != faceCount)
    fail(source, "the patches cover faces " + std::to_string(internalFaceCount) + ".." +
                     std::to_string(expectedStart - 1) + " but the boundary faces are " +
                     std::to_string(internalFaceCount) + ".." + std::to_string(faceCount - 1) +
                     "; every boundary face must belong to exactly one patch");
}

void PolyMeshChecks::geometry(const std::vector<int> &faceOffsets, const std::vector<int> &facePoints,
                              const std::vector<Eigen::Vector3d> &faceAreas,
                              const std::vector<Eigen::Vector3d> &cellCentres,
                              const std::vector<double> &cellVolumes, const std::string &source)
{
  for (std::size_t f = 0; f < faceAreas.size(); ++f)
    if (!(faceAreas[f].norm() > 0.0))
      fail(source, "face " + std::to_string(f) + " " + facePointList(faceOffsets, facePoints, f) +
                       " has zero area; its points are collapsed or collinear (merge or remove it)");
  for (std::size_t c = 0; c < cellVolumes.size(); ++c)
    if (!(cellVolumes[c] > 0.0)) {
      std::ostringstream out;
      out << "cell " << c << " (near " << cellCentres[c].transpose() << ") has volume "
          << cellVolumes[c]
          << "; a cell's volume must be positive: check that each face's points run "
             "counter-clockwise seen from outside its owner (right-hand rule normal out of the "
             "owner, into the neighbour)";
      fail(source, out.str());
    }
}

} // namespace couplet::fluid::mesh

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "mesh/PolyMesh.hpp"

#include "mesh/PolyMeshChecks.hpp"
#include "mesh/PolyMeshGeometry.hpp"
#include "util/FluidError.hpp"

#include <utility>

namespace couplet::fluid::mesh {

PolyMesh::PolyMesh(std::vector<Eigen::Vector3d> points, std::vector<int> faceOffsets,
                   std::vector<int> facePoints, std::vector<int> owner, std::vector<int> neighbour,
                   std::vector<Patch> patches, std::string source)
    : _points(std::move(points)), _faceOffsets(std::move(faceOffsets)),
      _facePoints(std::move(facePoints)), _owner(std::move(owner)), _neighbour(std::move(neighbour)),
      _patches(std::move(patches)), _source(std::move(source))
{
  PolyMeshChecks::faces(pointCount(), _faceOffsets, _facePoints, _source);
  _cellCount = PolyMeshChecks::cells(static_cast<int>(_faceOffsets.size()) - 1, _owner, _neighbour, _source);
  PolyMeshChecks::patches(faceCount(), internalFaceCount(), _patches, _source);
  computeGeometry();
}

const Patch &PolyMesh::patch(const std::string &name) const
{
  std::string names;
  for (const Patch &p : _patches) {
    if (p.name == name)
      return p;
    names += (names.empty() ? "" : ", ") + p.name;
  }
  throw FluidError(_source + ": no patch '" + name + "'; the patches are: " +
                   (names.empty() ? "(none)" : names));
}

void PolyMesh::movePoints(std::vector<Eigen::Vector3d> points)
{
  if (points.size() != _points.size())
    throw FluidError(_source + ": movePoints got " + std::to_string(points.size()) +
                     " points but the mesh has " + std::to_string(_points.size()) +
                     "; give new coordinates for every point, in the same order");
  // Strong guarantee: a move that inverts a cell leaves the mesh as it was.
  std::swap(_points, points);
  try {
    computeGeometry();
  } catch (...) {
    std::swap(_points, points);
    throw;
  }
}

PolyMesh::Snapshot PolyMesh::snapshot() const
{
  return Snapshot{_points, _faceCentres, _faceAreas, _cellCentres, _cellVolumes};
}

void PolyMesh::restore(const Snapshot &s)
{
  if (s.points.size() != _points.size() || s.faceCentres.size() != _faceCentres.size() ||
      s.cellVolumes.size() != _cellVolumes.size())
    throw FluidError(_source + ": restore() got the snapshot of another mesh (" + std::to_string(s.points.size()) +
                     " points, " + std::to_string(s.cellVolumes.size()) + " cells; this mesh has " +
                     std::to_string(_points.size()) + " and " + std::to_string(_cellVolumes.size()) + ")");
  _points = s.points;
  _faceCentres = s.faceCentres;
  _faceAreas = s.faceAreas;
  _cellCentres = s.cellCentres;
  _cellVolumes = s.cellVolumes;
}

void PolyMesh::computeGeometry()
{
  // Computed aside and committed only when valid, so that a failed check changes nothing.
  std::vector<Eigen::Vector3d> faceCentres, faceAreas, cellCentres;
  std::vector<double> cellVolumes;
  PolyMeshGeometry::faces(_points, _faceOffsets, _facePoints, faceCentres, faceAreas);
  PolyMeshGeometry::cells(_cellCount, _owner, _neighbour, faceCentres, faceAreas, cellCentres,
                          cellVolumes);
  PolyMeshChecks::geometry(_faceOffsets, _facePoints, faceAreas, cellCentres, cellVolumes, _source);
  _faceCentres = std::move(faceCentres);
  _faceAreas = std::move(faceAreas);
  _cellCentres = std::move(cellCentres);
  _cellVolumes = std::move(cellVolumes);
}

} // namespace couplet::fluid::mesh

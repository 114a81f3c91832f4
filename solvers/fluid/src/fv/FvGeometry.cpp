// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fv/FvGeometry.hpp"

#include "util/FluidError.hpp"

#include <algorithm>
#include <cmath>

namespace couplet::fluid::fv {

FvGeometry::FvGeometry(const mesh::PolyMesh &mesh)
    : _mesh(mesh), _addressing(std::make_shared<const linalg::LduAddressing>(
                       mesh.cellCount(),
                       std::vector<int>(mesh.owner().begin(), mesh.owner().begin() + mesh.internalFaceCount()),
                       mesh.neighbour()))
{
  const int nInternal = mesh.internalFaceCount();
  _patchOfFace.assign(static_cast<std::size_t>(mesh.faceCount() - nInternal), -1);
  _activePatch.assign(mesh.patches().size(), true);
  Eigen::Vector3d emptyNormals = Eigen::Vector3d::Zero();
  bool hasEmpty = false;
  for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
    const mesh::Patch &patch = mesh.patches()[p];
    for (int f = patch.start; f < patch.start + patch.size; ++f)
      _patchOfFace[static_cast<std::size_t>(f - nInternal)] = static_cast<int>(p);
    if (patch.type == mesh::PatchType::Empty) {
      _activePatch[p] = false;
      for (int f = patch.start; f < patch.start + patch.size; ++f) {
        emptyNormals += mesh.faceAreas()[f].cwiseAbs();
        hasEmpty = true;
      }
    }
  }
  if (hasEmpty) {
    // 2D: the empty faces must all face one Cartesian axis, as in OpenFOAM.
    Eigen::Index axis = 0;
    emptyNormals.maxCoeff(&axis);
    const double total = emptyNormals.sum();
    if (emptyNormals[axis] < (1.0 - 1e-6) * total)
      throw FluidError(mesh.source() + ": the empty patches do not all face one Cartesian " +
                       "axis (normal sums " + std::to_string(emptyNormals[0]) + ", " +
                       std::to_string(emptyNormals[1]) + ", " + std::to_string(emptyNormals[2]) +
                       "); a 2D mesh must be one cell thick along x, y or z");
    _solved[axis] = 0;
  }
  update();
}

FvGeometry::Snapshot FvGeometry::snapshot() const { return _v; }

void FvGeometry::restore(const Snapshot &s)
{
  if (s.magSf.size() != _v.magSf.size())
    throw FluidError("FvGeometry::restore: the snapshot has " + std::to_string(s.magSf.size()) +
                     " faces, the mesh " + std::to_string(_v.magSf.size()));
  _v = s;
}

void FvGeometry::update()
{
  const std::size_t nFaces = static_cast<std::size_t>(_mesh.faceCount());
  const int nInternal = _mesh.internalFaceCount();
  const auto &sf = _mesh.faceAreas();
  const auto &cf = _mesh.faceCentres();
  const auto &cc = _mesh.cellCentres();
  const auto &own = _mesh.owner();
  const auto &nei = _mesh.neighbour();
  _v.magSf.resize(nFaces);
  _v.normals.resize(nFaces);
  _v.weights.assign(nFaces, 1.0);
  _v.deltaCoeffs.resize(nFaces);
  _v.correction.assign(nFaces, Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < nFaces; ++f) {
    _v.magSf[f] = sf[f].norm();
    _v.normals[f] = sf[f] / _v.magSf[f];
  }
  for (int f = 0; f < nInternal; ++f) {
    const std::size_t i = static_cast<std::size_t>(f);
    const Eigen::Vector3d &cP = cc[static_cast<std::size_t>(own[i])];
    const Eigen::Vector3d &cN = cc[static_cast<std::size_t>(nei[i])];
    const double nfO = std::abs(sf[i].dot(cf[i] - cP));
    const double nfN = std::abs(sf[i].dot(cN - cf[i]));
    _v.weights[i] = nfN / (nfO + nfN);
    const Eigen::Vector3d d = cN - cP;
    const double coeff = 1.0 / std::max(_v.normals[i].dot(d), 0.05 * d.norm());
    _v.deltaCoeffs[i] = coeff;
    _v.correction[i] = _v.normals[i] - d * coeff;
  }
  double largestCorrection = 0.0;
  for (int f = 0; f < nInternal; ++f)
    largestCorrection = std::max(largestCorrection, _v.correction[static_cast<std::size_t>(f)].norm());
  _v.orthogonal = largestCorrection < 1e-10;
  double volume = 0.0, emptyArea = 0.0;
  for (std::size_t f = static_cast<std::size_t>(nInternal); f < nFaces; ++f) {
    const double dn = _v.normals[f].dot(cf[f] - cc[static_cast<std::size_t>(own[f])]);
    _v.deltaCoeffs[f] = 1.0 / dn;
    if (!_activePatch[static_cast<std::size_t>(_patchOfFace[f - static_cast<std::size_t>(nInternal)])])
      emptyArea += _v.magSf[f];
  }
  // The depth of the mesh as constructed: in-plane motion keeps it, and recomputing it
  // would change it at round-off with every step (and a restarted run's forces with it).
  if (_solved.sum() < 3 && _depth == 0.0) {
    for (double v : _mesh.cellVolumes())
      volume += v;
    // Front and back both are empty: the area of one of them is half the total.
    _depth = volume / (0.5 * emptyArea);
  }
}

} // namespace couplet::fluid::fv

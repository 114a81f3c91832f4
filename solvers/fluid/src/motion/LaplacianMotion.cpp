// SPDX-License-Identifier: LGPL-3.0-or-later
#include "motion/LaplacianMotion.hpp"

#include "fv/SolverFactory.hpp"
#include "fv/FvMatrix.hpp"
#include "fv/LaplacianScheme.hpp"
#include "motion/PatchDistance.hpp"
#include "util/FluidError.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace couplet::fluid::motion {

namespace {

field::PatchKind kindOf(config::MotionBc::Type t)
{
  switch (t) {
  case config::MotionBc::Type::Slip:
    return field::PatchKind::Slip;
  case config::MotionBc::Type::Empty:
    return field::PatchKind::Empty;
  default:
    return field::PatchKind::Fixed;
  }
}

/// Priority of a point's condition when it lies on several patches.
int rankOf(config::MotionBc::Type t)
{
  switch (t) {
  case config::MotionBc::Type::Fixed:
    return 4;
  case config::MotionBc::Type::Oscillating:
    return 3;
  case config::MotionBc::Type::Coupled:
    return 2;
  case config::MotionBc::Type::Slip:
    return 1;
  case config::MotionBc::Type::Empty:
    return 0;
  }
  return 0;
}

std::vector<field::PatchKind> kinds(const mesh::PolyMesh &mesh, const config::MotionConfig &config)
{
  std::vector<field::PatchKind> k;
  for (const mesh::Patch &p : mesh.patches()) {
    if (p.type == mesh::PatchType::Empty) {
      k.push_back(field::PatchKind::Empty);
      continue;
    }
    auto it = config.boundary.find(p.name);
    if (it == config.boundary.end())
      throw FluidError(config.where, "mesh-motion: patch '" + p.name + "' has no point displacement condition; " +
                                         "add `" + p.name + ": fixed` (or coupled, slip, oscillating) under " +
                                         "`mesh-motion: boundary:`");
    k.push_back(kindOf(it->second.type));
  }
  return k;
}

} // namespace

LaplacianMotion::LaplacianMotion(const mesh::PolyMesh &mesh, const fv::FvGeometry &geometry,
                                 const config::MotionConfig &config)
    : _points0(mesh.points()), _config(config),
      _cellDisplacement(mesh, "cellDisplacement", kinds(mesh, config), Eigen::Vector3d::Zero()),
      _pointDisplacement(mesh.points().size(), Eigen::Vector3d::Zero())
{
  if (config.discretisation == config::MotionConfig::Discretisation::InitialMesh) {
    _mesh0 = std::make_unique<mesh::PolyMesh>(mesh);
    _geometry0 = std::make_unique<fv::FvGeometry>(*_mesh0);
  }
  const std::size_t nPatches = mesh.patches().size();
  _slipNormal.assign(nPatches, Eigen::Vector3d::Zero());
  _pointRank.assign(mesh.points().size(), 0);
  std::vector<int> pointPatch(mesh.points().size(), -1);
  for (std::size_t p = 0; p < nPatches; ++p) {
    const mesh::Patch &patch = mesh.patches()[p];
    config::MotionBc bc;
    bc.type = config::MotionBc::Type::Empty;
    if (patch.type != mesh::PatchType::Empty)
      bc = config.boundary.at(patch.name);
    _bc.push_back(bc);
    _patchNames.push_back(patch.name);
    std::set<int> points;
    for (int f = patch.start; f < patch.start + patch.size; ++f)
      for (int i = 0; i < mesh.facePointCount(f); ++i)
        points.insert(mesh.facePoint(f, i));
    _patchPoints[patch.name] = std::vector<int>(points.begin(), points.end());
    if (bc.type == config::MotionBc::Type::Coupled)
      _coupled[patch.name] = std::vector<Eigen::Vector3d>(points.size(), Eigen::Vector3d::Zero());
    if (bc.type == config::MotionBc::Type::Slip) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int f = patch.start; f < patch.start + patch.size; ++f)
        sum += mesh.faceAreas()[static_cast<std::size_t>(f)];
      const Eigen::Vector3d n = sum.normalized();
      for (int f = patch.start; f < patch.start + patch.size; ++f)
        if (geometry.unitNormals()[static_cast<std::size_t>(f)].dot(n) < 1.0 - 1e-8)
          throw FluidError(bc.where, "mesh-motion: slip patch '" + patch.name + "' is not planar (face " +
                                         std::to_string(f) + " is inclined to the mean normal); points can " +
                                         "slide only in a plane: use `" + patch.name + ": fixed` instead");
      _slipNormal[p] = n;
    }
    const int rank = rankOf(bc.type);
    for (int i : points) {
      const std::size_t pi = static_cast<std::size_t>(i);
      if (rank > 1 && rank > _pointRank[pi]) {
        _pointRank[pi] = rank;
        pointPatch[pi] = static_cast<int>(p);
      } else if (rank == 1 && _pointRank[pi] == 0) {
        _pointRank[pi] = 1;
        pointPatch[pi] = static_cast<int>(p);
      }
    }
  }
  _slipPatchOfPoint = pointPatch;
  // Diffusivity on the faces of the initial mesh.
  _diffusivity.assign(static_cast<std::size_t>(mesh.faceCount()), 1.0);
  if (config.diffusivity != config::MotionConfig::Diffusivity::Uniform) {
    const PatchDistance distance(mesh, config.distancePatches);
    for (std::size_t f = 0; f < _diffusivity.size(); ++f) {
      const double r = std::max(distance(mesh.faceCentres()[f]), 0.5 / geometry.deltaCoeffs()[f]);
      _diffusivity[f] = config.diffusivity == config::MotionConfig::Diffusivity::InverseDistance ? 1.0 / r
                                                                                                : 1.0 / (r * r);
    }
  }
  // Point -> cells.
  std::vector<std::set<int>> cellsOf(mesh.points().size());
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int i = 0; i < mesh.facePointCount(f); ++i) {
      const std::size_t pi = static_cast<std::size_t>(mesh.facePoint(f, i));
      cellsOf[pi].insert(mesh.owner()[static_cast<std::size_t>(f)]);
      if (f < mesh.internalFaceCount())
        cellsOf[pi].insert(mesh.neighbour()[static_cast<std::size_t>(f)]);
    }
  _pointCellOffsets.push_back(0);
  for (const std::set<int> &cells : cellsOf) {
    _pointCells.insert(_pointCells.end(), cells.begin(), cells.end());
    _pointCellOffsets.push_back(static_cast<int>(_pointCells.size()));
  }
  _solver = fv::makeSolver(config.solver, "cellDisplacement");
}

LaplacianMotion::~LaplacianMotion() = default;

const std::vector<int> &LaplacianMotion::patchPoints(const std::string &patch) const
{
  auto it = _patchPoints.find(patch);
  if (it == _patchPoints.end())
    throw FluidError("mesh-motion: no patch '" + patch + "'");
  return it->second;
}

void LaplacianMotion::setPatchDisplacement(const std::string &patch, const std::vector<Eigen::Vector3d> &d)
{
  auto it = _coupled.find(patch);
  if (it == _coupled.end())
    throw FluidError("mesh-motion: patch '" + patch + "' is not `coupled`; only coupled patches take " +
                     "displacements from outside (write `" + patch + ": coupled` under `mesh-motion: boundary:`)");
  if (d.size() != it->second.size())
    throw FluidError("mesh-motion: " + std::to_string(d.size()) + " displacements for patch '" + patch +
                     "', which has " + std::to_string(it->second.size()) + " points");
  it->second = d;
}

void LaplacianMotion::prescribed(double t, std::vector<Eigen::Vector3d> &value, std::vector<char> &isSet) const
{
  value.assign(_points0.size(), Eigen::Vector3d::Zero());
  isSet.assign(_points0.size(), 0);
  std::vector<int> setRank(_points0.size(), 0);
  for (std::size_t p = 0; p < _bc.size(); ++p) {
    const config::MotionBc &bc = _bc[p];
    const int rank = rankOf(bc.type);
    if (rank < 2)
      continue;
    const std::vector<int> &points = _patchPoints.at(_patchNames[p]);
    const std::vector<Eigen::Vector3d> *coupled =
        bc.type == config::MotionBc::Type::Coupled ? &_coupled.at(_patchNames[p]) : nullptr;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::size_t i = static_cast<std::size_t>(points[k]);
      if (rank <= setRank[i])
        continue;
      setRank[i] = rank;
      isSet[i] = 1;
      switch (bc.type) {
      case config::MotionBc::Type::Fixed:
        value[i].setZero();
        break;
      case config::MotionBc::Type::Coupled:
        value[i] = (*coupled)[k];
        break;
      case config::MotionBc::Type::Oscillating: {
        double shape = 1.0;
        if (bc.wavelength > 0.0)
          shape = std::sin(2.0 * M_PI * _points0[i].dot(bc.waveDirection) / bc.wavelength);
        value[i] = bc.amplitude * (std::sin(2.0 * M_PI * bc.frequency * t) * shape);
        break;
      }
      default:
        break;
      }
    }
  }
}

bool LaplacianMotion::atRest(double t) const
{
  auto zero = [](const std::vector<Eigen::Vector3d> &v) {
    return std::all_of(v.begin(), v.end(), [](const Eigen::Vector3d &x) { return x.isZero(0.0); });
  };
  if (!zero(_cellDisplacement.cells()) || !zero(_cellDisplacement.boundary()) || !zero(_pointDisplacement))
    return false;
  std::vector<Eigen::Vector3d> fixed;
  std::vector<char> isSet;
  prescribed(t, fixed, isSet);
  return zero(fixed);
}

std::vector<Eigen::Vector3d> LaplacianMotion::solve(const fv::FvGeometry &moved, double t)
{
  // The geometry the equation is discretised on: the current mesh, or the initial one.
  const fv::FvGeometry &current = _geometry0 ? *_geometry0 : moved;
  const mesh::PolyMesh &mesh = current.mesh();
  std::vector<Eigen::Vector3d> fixed;
  std::vector<char> isSet;
  prescribed(t, fixed, isSet);
  // Face values of the cell displacement on prescribed patches: the mean of their points.
  const int nInternal = mesh.internalFaceCount();
  for (std::size_t p = 0; p < _bc.size(); ++p) {
    if (_cellDisplacement.kind(static_cast<int>(p)) != field::PatchKind::Fixed)
      continue;
    const mesh::Patch &patch = mesh.patches()[p];
    for (int f = patch.start; f < patch.start + patch.size; ++f) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i = 0; i < mesh.facePointCount(f); ++i)
        sum += fixed[static_cast<std::size_t>(mesh.facePoint(f, i))];
      _cellDisplacement.boundary()[static_cast<std::size_t>(f - nInternal)] = sum / mesh.facePointCount(f);
    }
  }
  _cellDisplacement.correctBoundary(mesh);
  // laplacian(gamma, d) = 0, assembled negated (symmetric positive definite), without
  // non-orthogonal correction: the motion only needs to be smooth, not accurate.
  fv::FvVectorMatrix eqn(current);
  const fv::LaplacianScheme laplacian(current, 0.0);
  laplacian.add(eqn, _diffusivity, _cellDisplacement, {}, -1.0);
  eqn.solve(_cellDisplacement, *_solver, current.solvedDirections());
  _cellDisplacement.correctBoundary(mesh);
  // Cells -> points by inverse distance on the current mesh, then the point conditions.
  const auto &cc = mesh.cellCentres();
  const auto &x = mesh.points();
  const Eigen::Vector3i &solved = current.solvedDirections();
  for (std::size_t i = 0; i < x.size(); ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    if (isSet[i]) {
      d = fixed[i];
    } else {
      double wsum = 0.0;
      for (int k = _pointCellOffsets[i]; k < _pointCellOffsets[i + 1]; ++k) {
        const std::size_t c = static_cast<std::size_t>(_pointCells[static_cast<std::size_t>(k)]);
        const double w = 1.0 / (cc[c] - x[i]).norm();
        d += w * _cellDisplacement.cells()[c];
        wsum += w;
      }
      d /= wsum;
      if (_pointRank[i] == 1) {
        const Eigen::Vector3d &n = _slipNormal[static_cast<std::size_t>(_slipPatchOfPoint[i])];
        d -= n * n.dot(d);
      }
    }
    for (int c = 0; c < 3; ++c)
      if (solved[c] == 0)
        d[c] = 0.0;
    _pointDisplacement[i] = d;
  }
  std::vector<Eigen::Vector3d> points(_points0);
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i] += _pointDisplacement[i];
  return points;
}

LaplacianMotion::State LaplacianMotion::saveState() const
{
  return State{_cellDisplacement.cells(), _pointDisplacement, _coupled};
}

void LaplacianMotion::restoreState(const State &state)
{
  _cellDisplacement.cells() = state.cellDisplacement;
  _pointDisplacement = state.pointDisplacement;
  _coupled = state.coupled;
}

} // namespace couplet::fluid::motion

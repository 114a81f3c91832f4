// SPDX-License-Identifier: LGPL-3.0-or-later
#include "flow/PimpleSolver.hpp"

#include "fv/SolverFactory.hpp"
#include "fv/BoundaryCoeffs.hpp"
#include "fv/FvMatrix.hpp"
#include "fv/Interpolation.hpp"
#include "mesh/SweptVolume.hpp"
#include "mesh/PolyMeshGeometry.hpp"
#include "util/FluidError.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace couplet::fluid::flow {

namespace {

fv::GradientScheme::Method gradientMethod(config::SchemesConfig::Gradient g)
{
  return g == config::SchemesConfig::Gradient::LeastSquares ? fv::GradientScheme::Method::LeastSquares
                                                            : fv::GradientScheme::Method::GaussLinear;
}

fv::ConvectionScheme::Method convectionMethod(config::SchemesConfig::Convection c)
{
  using C = config::SchemesConfig::Convection;
  switch (c) {
  case C::Upwind:
    return fv::ConvectionScheme::Method::Upwind;
  case C::Linear:
    return fv::ConvectionScheme::Method::Linear;
  case C::LinearUpwind:
    return fv::ConvectionScheme::Method::LinearUpwind;
  case C::LimitedLinear:
    return fv::ConvectionScheme::Method::LimitedLinear;
  }
  return fv::ConvectionScheme::Method::LinearUpwind;
}

double seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

PimpleSolver::PimpleSolver(const config::CaseConfig &config, mesh::PolyMesh mesh)
    : _mesh(std::move(mesh)), _geometry(_mesh), _nu(config.fluid.viscosity), _rho(config.fluid.density),
      _pimple(config.pimple), _bc(_mesh, config.boundary),
      _gradScheme(_geometry, gradientMethod(config.schemes.gradient), config.schemes.gradientLimiter),
      _laplacian(_geometry, config.schemes.laplacianLimiter),
      _convection(_geometry, convectionMethod(config.schemes.convection), config.schemes.limitedLinearCoefficient),
      _timeScheme(config.schemes.time == config::SchemesConfig::Time::Euler ? fv::TimeScheme::Method::Euler
                                                                            : fv::TimeScheme::Method::Backward),
      _u(_mesh, "U", _bc.velocityKinds(), Eigen::Vector3d::Zero()),
      _p(_mesh, "p", _bc.pressureKinds(), 0.0)
{
  _pSolver = fv::makeSolver(config.pressureSolver, "p");
  _pFinalSolver = fv::makeSolver(config.pressureFinalSolver, "pFinal");
  _uSolver = fv::makeSolver(config.velocitySolver, "U");
  _uFinalSolver = fv::makeSolver(config.velocityFinalSolver, "UFinal");
  _needReference = !_bc.pressureFixedSomewhere();
  if (_needReference && (_pimple.referenceCell < 0 || _pimple.referenceCell >= _mesh.cellCount()))
    throw FluidError(_pimple.where, "pimple reference-cell " + std::to_string(_pimple.referenceCell) +
                                        " is not a cell of the mesh (0 .. " + std::to_string(_mesh.cellCount() - 1) +
                                        "); no patch fixes the pressure, so its level is set in that cell");
  if (config.motion)
    _motion = std::make_unique<motion::LaplacianMotion>(_mesh, _geometry, *config.motion);
  _time = config.time.start;
  _initialPoints = _mesh.points();
  const std::size_t nFaces = static_cast<std::size_t>(_mesh.faceCount());
  _phi.assign(nFaces, 0.0);
  _uf.assign(nFaces, Eigen::Vector3d::Zero());
  _meshPhi.assign(nFaces, 0.0);
  _swept.assign(nFaces, 0.0);
  _swept0.assign(nFaces, 0.0);
  _v0 = _mesh.cellVolumes();
  _v00 = _v0;
  std::fill(_p.cells().begin(), _p.cells().end(), config.initialPressure);
  _bc.setVelocity(_u, _time, {});
  _bc.setPressure(_p);
  _p.correctBoundary(_mesh);
  setInitialVelocity(config.initialVelocity);
}

void PimpleSolver::setInitialVelocity(const Eigen::Vector3d &u)
{
  std::fill(_u.cells().begin(), _u.cells().end(), u);
  zeroEmptyDirection(_u.cells());
  _u.correctBoundary(_mesh);
  fv::faceFlux(_geometry, _u, _phi);
  updateFaceVelocity();
}

void PimpleSolver::preSolve(double dt)
{
  if (!(dt > 0.0))
    throw FluidError("fluid time step " + std::to_string(dt) + " at t = " + std::to_string(_time) +
                     " is not positive; give a positive `time: step:`");
  _dt0 = _timeIndex > 0 ? _dt : dt;
  _dt = dt;
  _u00 = _timeIndex > 0 ? _u0 : _u.cells();
  _u0 = _u.cells();
  _uf00 = _timeIndex > 0 ? _uf0 : _uf;
  _uf0 = _uf;
  _v00 = _v0;
  _v0 = _mesh.cellVolumes();
  _swept0 = _swept;
  std::fill(_swept.begin(), _swept.end(), 0.0);
  _points0 = _mesh.points();
  // The boundary face centres at the step start, for the wall velocities of a mesh that
  // moves in this step (by the mesh motion or by movePoints()).
  _boundaryCentres0.assign(_mesh.faceCentres().begin() + _mesh.internalFaceCount(), _mesh.faceCentres().end());
  _movedThisStep = false;
  if (_timeIndex == 0 || dt != _dt0) {
    _baseTime = _time;
    _baseIndex = _timeIndex;
  }
  ++_timeIndex;
  _time = _baseTime + (_timeIndex - _baseIndex) * dt;
  _report = StepReport{};
  _report.timeIndex = _timeIndex;
  _report.time = _time;
  _report.dt = dt;
}

void PimpleSolver::movePoints(const std::vector<Eigen::Vector3d> &points)
{
  const auto start = std::chrono::steady_clock::now();
  _mesh.movePoints(points);
  _geometry.update();
  _gradScheme.update();
  _swept = mesh::SweptVolume::of(_mesh, _points0);
  _moving = true;
  _movedThisStep = true;
  // The absolute flux on the new faces from the face velocities (pimpleFoam: phi = Sf & Uf).
  const auto &sf = _mesh.faceAreas();
  for (std::size_t f = 0; f < _phi.size(); ++f)
    _phi[f] = sf[f].dot(_uf[f]);
  const int nInternal = _mesh.internalFaceCount();
  for (int f = nInternal; f < _mesh.faceCount(); ++f)
    if (!_geometry.isActivePatch(_geometry.patchOfBoundaryFace(f - nInternal)))
      _phi[static_cast<std::size_t>(f)] = 0.0;
  _report.motionSeconds += seconds(start);
}

void PimpleSolver::updateMeshFlux()
{
  if (!_moving) {
    return;
  }
  const fv::TimeScheme::Coefficients k = _timeScheme.coefficients(_dt, _dt0, _timeIndex > 1);
  for (std::size_t f = 0; f < _meshPhi.size(); ++f)
    _meshPhi[f] = (k.c * _swept[f] - k.c00 * _swept0[f]) / _dt;
}

void PimpleSolver::wallVelocities(std::vector<Eigen::Vector3d> &faceVelocity) const
{
  // OpenFOAM's movingWallVelocity: the face centre velocity, with the normal part replaced
  // by the mesh flux, so that no-slip walls carry exactly the swept flux.
  faceVelocity.clear();
  if (!_moving)
    return;
  const int nInternal = _mesh.internalFaceCount();
  faceVelocity.resize(static_cast<std::size_t>(_mesh.faceCount() - nInternal));
  for (int f = nInternal; f < _mesh.faceCount(); ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    const Eigen::Vector3d up = (_mesh.faceCentres()[fi] - _boundaryCentres0[fi - static_cast<std::size_t>(nInternal)]) / _dt;
    const Eigen::Vector3d &n = _geometry.unitNormals()[fi];
    const double un = _meshPhi[fi] / _geometry.magSf()[fi];
    faceVelocity[fi - static_cast<std::size_t>(nInternal)] = up + n * (un - n.dot(up));
  }
}

void PimpleSolver::zeroEmptyDirection(std::vector<Eigen::Vector3d> &v) const
{
  const Eigen::Vector3i &d = _geometry.solvedDirections();
  for (int c = 0; c < 3; ++c)
    if (d[c] == 0)
      for (Eigen::Vector3d &x : v)
        x[c] = 0.0;
}

void PimpleSolver::updateFaceVelocity()
{
  // Uf = interpolate(U) with its normal part replaced by phi (OpenFOAM's correctUf); on a
  // static mesh S . Uf = phi, which is what the time-derivative coupling needs.
  fv::interpolate(_geometry, _u, _uf);
  const auto &n = _geometry.unitNormals();
  const auto &magSf = _geometry.magSf();
  for (std::size_t f = 0; f < _uf.size(); ++f)
    _uf[f] += n[f] * (_phi[f] / magSf[f] - n[f].dot(_uf[f]));
}

void PimpleSolver::solve()
{
  const auto start = std::chrono::steady_clock::now();
  if (_timeIndex == 0)
    throw FluidError("PimpleSolver::solve() called before preSolve(dt); call preSolve first");
  // Mesh motion by movePoints() before solve() is outside this step's clock: add it.
  const double motionBefore = _report.motionSeconds;
  // A mesh that never moved and whose motion is at rest (a coupled patch run alone, say)
  // stays the static mesh it is: no motion solve, no geometry update.
  if (_motion && !_movedThisStep && !(!_moving && _motion->atRest(_time))) {
    const auto motionStart = std::chrono::steady_clock::now();
    std::vector<Eigen::Vector3d> points = _motion->solve(_geometry, _time);
    const double solveSeconds = seconds(motionStart);
    movePoints(points);
    _report.motionSeconds += solveSeconds;
  }
  updateMeshFlux();
  std::vector<Eigen::Vector3d> wall;
  wallVelocities(wall);
  _bc.setVelocity(_u, _time, wall);
  _bc.setPressure(_p);
  _u.correctBoundary(_mesh);
  _p.correctBoundary(_mesh);
  const int nOuter = std::max(1, _pimple.outerCorrectors);
  for (int outer = 0; outer < nOuter; ++outer) {
    const bool finalOuter = outer == nOuter - 1;
    fv::FvVectorMatrix ueqn(_geometry);
    momentumEquation(ueqn, outer == 0, finalOuter);
    const int nCorr = std::max(1, _pimple.correctors);
    for (int corr = 0; corr < nCorr; ++corr)
      pressureCorrector(ueqn, finalOuter, corr == nCorr - 1);
    _report.outerIterations = outer + 1;
    // Residual control: later outer correctors stop once both initial residuals are small.
    if (!finalOuter && outer > 0 && _pimple.velocityResidualControl > 0.0 && _pimple.pressureResidualControl > 0.0) {
      const double ru = std::max({_report.velocityResidual[0], _report.velocityResidual[1], _report.velocityResidual[2]});
      if (ru < _pimple.velocityResidualControl && _report.pressureResidual < _pimple.pressureResidualControl)
        break;
    }
  }
  courant();
  _report.wallSeconds = seconds(start) + motionBefore;
}

void PimpleSolver::momentumEquation(fv::FvVectorMatrix &ueqn, bool firstOuter, bool finalOuter)
{
  const std::size_t nFaces = static_cast<std::size_t>(_mesh.faceCount());
  const std::size_t nInternal = static_cast<std::size_t>(_mesh.internalFaceCount());
  std::vector<double> phiRel(_phi);
  const bool extrapolate =
      firstOuter && _timeIndex > 1 && _pimple.convectingFlux == config::PimpleConfig::ConvectingFlux::Extrapolated;
  if (extrapolate) {
    // The convecting flux extrapolated to the new time from the face velocities of the
    // last two steps (S . Uf = phi on a static mesh), on the faces of this step. Fixed-
    // velocity patches keep the flux of their condition.
    const double r = _dt / _dt0;
    const auto &sf = _mesh.faceAreas();
    for (std::size_t f = 0; f < nFaces; ++f) {
      if (f >= nInternal) {
        const int patch = _geometry.patchOfBoundaryFace(static_cast<int>(f - nInternal));
        if (!_geometry.isActivePatch(patch) || _u.kind(patch) == field::PatchKind::Fixed)
          continue;
      }
      phiRel[f] = sf[f].dot((1.0 + r) * _uf0[f] - r * _uf00[f]);
    }
  }
  if (_moving)
    for (std::size_t f = 0; f < nFaces; ++f)
      phiRel[f] -= _meshPhi[f];
  if (extrapolate) {
    // The explicit parts (linear-upwind correction, non-orthogonal and dev2 terms) from
    // the velocity extrapolated the same way, so that nothing of the step lags by dt.
    field::VolVectorField uStar(_u);
    const double r = _dt / _dt0;
    for (std::size_t c = 0; c < uStar.cells().size(); ++c)
      uStar.cells()[c] = (1.0 + r) * _u0[c] - r * _u00[c];
    uStar.correctBoundary(_mesh);
    _gradScheme.cellGradient(uStar, _gradU);
  } else {
    _gradScheme.cellGradient(_u, _gradU);
  }
  const fv::TimeScheme::Coefficients k = _timeScheme.coefficients(_dt, _dt0, _timeIndex > 1);
  _timeScheme.add(ueqn, k, _dt, _mesh.cellVolumes(), _v0, _v00, _u0, _u00);
  _convection.add(ueqn, phiRel, _u, _gradU, 1.0);
  const std::vector<double> nuFace(nFaces, _nu);
  _laplacian.add(ueqn, nuFace, _u, _gradU, -1.0);
  // - div(nu dev2(grad(U)^T)): S . (G^T - 2/3 tr(G) I) = G S - 2/3 tr(G) S per face.
  std::vector<Eigen::Matrix3d> gradB;
  _gradScheme.boundaryGradient(_u, _gradU, gradB);
  const auto &own = _mesh.owner();
  const auto &nei = _mesh.neighbour();
  const auto &w = _geometry.weights();
  const auto &sf = _mesh.faceAreas();
  auto &source = ueqn.source();
  auto term = [&](const Eigen::Matrix3d &g, const Eigen::Vector3d &s) -> Eigen::Vector3d {
    return _nu * (g * s - (2.0 / 3.0) * g.trace() * s);
  };
  for (std::size_t f = 0; f < nInternal; ++f) {
    const std::size_t p = static_cast<std::size_t>(own[f]), q = static_cast<std::size_t>(nei[f]);
    const Eigen::Vector3d t = term(w[f] * _gradU[p] + (1.0 - w[f]) * _gradU[q], sf[f]);
    source[p] += t;
    source[q] -= t;
  }
  for (std::size_t f = nInternal; f < nFaces; ++f) {
    if (!_geometry.isActivePatch(_geometry.patchOfBoundaryFace(static_cast<int>(f - nInternal))))
      continue;
    source[static_cast<std::size_t>(own[f])] += term(gradB[f - nInternal], sf[f]);
  }
  const double alpha = finalOuter ? 1.0 : _pimple.velocityRelaxation;
  ueqn.relax(alpha, _u);
  if (_pimple.momentumPredictor) {
    fv::FvVectorMatrix predictor(ueqn);
    std::vector<Eigen::Vector3d> gradP;
    _gradScheme.cellGradient(_p, gradP);
    for (Eigen::Vector3d &g : gradP)
      g = -g;
    predictor.addVolumeSource(gradP);
    linalg::LinearSolver &solver = finalOuter ? *_uFinalSolver : *_uSolver;
    const auto perf = predictor.solve(_u, solver, _geometry.solvedDirections());
    int c = 0;
    for (int d = 0; d < 3; ++d) {
      if (_geometry.solvedDirections()[d] == 0)
        continue;
      if (_report.velocityIterations == 0 || _report.outerIterations == 0)
        _report.velocityResidual[d] = perf[static_cast<std::size_t>(c)].initialResidual;
      _report.velocityIterations += perf[static_cast<std::size_t>(c)].iterations;
      ++c;
    }
    _u.correctBoundary(_mesh);
  }
}

void PimpleSolver::pressureCorrector(fv::FvVectorMatrix &ueqn, bool finalOuter, bool finalCorrector)
{
  const std::size_t nFaces = static_cast<std::size_t>(_mesh.faceCount());
  const std::size_t nInternal = static_cast<std::size_t>(_mesh.internalFaceCount());
  const std::size_t nCells = static_cast<std::size_t>(_mesh.cellCount());
  const auto &own = _mesh.owner();
  const auto &sf = _mesh.faceAreas();
  const std::vector<double> a = ueqn.A();
  std::vector<double> rAU(nCells);
  for (std::size_t c = 0; c < nCells; ++c)
    rAU[c] = 1.0 / a[c];
  // HbyA with the fixed velocities on their patches (constrainHbyA), zero normal part on
  // slip patches, extrapolated elsewhere.
  std::vector<Eigen::Vector3d> h = ueqn.H(_u);
  field::VolVectorField hbyA(_mesh, "HbyA", _u.kinds(), Eigen::Vector3d::Zero());
  for (std::size_t c = 0; c < nCells; ++c)
    hbyA.cells()[c] = rAU[c] * h[c];
  zeroEmptyDirection(hbyA.cells());
  hbyA.correctBoundary(_mesh);
  for (std::size_t b = 0; b < hbyA.boundary().size(); ++b)
    if (_u.kind(_geometry.patchOfBoundaryFace(static_cast<int>(b))) == field::PatchKind::Fixed)
      hbyA.boundary()[b] = _u.boundary()[b];
  std::vector<double> phiHbyA;
  fv::faceFlux(_geometry, hbyA, phiHbyA);
  // Rhie-Chow time coupling (OpenFOAM's ddtCorr with Uf): rAU_f * coupling * (S . (c0 Uf0 -
  // c00 Uf00) - S . interpolate(c0 U0 - c00 U00)) / dt; zero on fixed-velocity patches.
  {
    const fv::TimeScheme::Coefficients k = _timeScheme.coefficients(_dt, _dt0, _timeIndex > 1);
    std::vector<Eigen::Vector3d> uOld(nCells), ufOld(nFaces), uOldFace, u0Face;
    for (std::size_t c = 0; c < nCells; ++c)
      uOld[c] = k.c0 * _u0[c] - k.c00 * _u00[c];
    for (std::size_t f = 0; f < nFaces; ++f)
      ufOld[f] = k.c0 * _uf0[f] - k.c00 * _uf00[f];
    // Boundary values of the old-time combination: the old cell values extrapolated
    // (only used on patches that do not fix the velocity).
    std::vector<Eigen::Vector3d> uOldB(nFaces - nInternal), u0B(nFaces - nInternal);
    for (std::size_t b = 0; b < uOldB.size(); ++b) {
      uOldB[b] = uOld[static_cast<std::size_t>(own[nInternal + b])];
      u0B[b] = _u0[static_cast<std::size_t>(own[nInternal + b])];
    }
    fv::interpolate(_geometry, uOld, uOldB, uOldFace);
    fv::interpolate(_geometry, _u0, u0B, u0Face);
    const auto &w = _geometry.weights();
    const auto &nei = _mesh.neighbour();
    for (std::size_t f = 0; f < nFaces; ++f) {
      double rAUf;
      if (f < nInternal) {
        rAUf = w[f] * rAU[static_cast<std::size_t>(own[f])] + (1.0 - w[f]) * rAU[static_cast<std::size_t>(nei[f])];
      } else {
        const int patch = _geometry.patchOfBoundaryFace(static_cast<int>(f - nInternal));
        if (!_geometry.isActivePatch(patch) || _u.kind(patch) == field::PatchKind::Fixed)
          continue;
        rAUf = rAU[static_cast<std::size_t>(own[f])];
      }
      const double phi0 = sf[f].dot(_uf0[f]);
      const double phiCorr0 = phi0 - sf[f].dot(u0Face[f]);
      const double coupling = 1.0 - std::min(std::abs(phiCorr0) / (std::abs(phi0) + 1e-300), 1.0);
      phiHbyA[f] += rAUf * coupling * (sf[f].dot(ufOld[f]) - sf[f].dot(uOldFace[f])) / _dt;
    }
  }
  // rAU on the faces for the pressure Laplacian.
  std::vector<double> rAUBoundary(nFaces - nInternal), rAUFace;
  for (std::size_t b = 0; b < rAUBoundary.size(); ++b)
    rAUBoundary[b] = rAU[static_cast<std::size_t>(own[nInternal + b])];
  fv::interpolate(_geometry, rAU, rAUBoundary, rAUFace);
  std::vector<double> divPhi;
  fv::surfaceSum(_geometry, phiHbyA, divPhi);
  const int nNonOrth = std::max(0, _pimple.nonOrthogonalCorrectors);
  std::vector<double> pPrev = _p.cells();
  for (int nonOrth = 0; nonOrth <= nNonOrth; ++nonOrth) {
    const bool finalInner = finalOuter && finalCorrector && nonOrth == nNonOrth;
    // -laplacian(rAU, p) = -div(phiHbyA): symmetric positive definite for the CG solvers.
    fv::FvScalarMatrix peqn(_geometry);
    std::vector<Eigen::Vector3d> gradP;
    if (_laplacian.usesCorrection())
      _gradScheme.cellGradient(_p, gradP);
    _laplacian.add(peqn, rAUFace, _p, gradP, -1.0);
    for (std::size_t c = 0; c < nCells; ++c)
      peqn.source()[c] -= divPhi[c];
    if (_needReference)
      peqn.setReference(_pimple.referenceCell, _pimple.referenceValue);
    linalg::LinearSolver &solver = finalInner ? *_pFinalSolver : *_pSolver;
    const auto perf = peqn.solve(_p, solver, Eigen::Vector3i::Ones());
    if (_report.pressureIterations == 0 && _report.pressureResidual == 0.0)
      _report.pressureResidual = perf[0].initialResidual;
    _report.pressureIterations += perf[0].iterations;
    _p.correctBoundary(_mesh);
    if (nonOrth == nNonOrth) {
      // phi = phiHbyA - pEqn.flux(), the flux of laplacian(rAU, p) including its explicit
      // non-orthogonal part (the equation was assembled negated).
      const std::vector<double> pflux = peqn.flux(_p);
      std::vector<double> corr;
      if (_laplacian.usesCorrection())
        _laplacian.correctionFlux(rAUFace, _p, gradP, corr);
      for (std::size_t f = 0; f < nFaces; ++f) {
        double flux = -pflux[f];
        if (!corr.empty())
          flux += corr[f];
        _phi[f] = phiHbyA[f] - flux;
      }
      for (std::size_t b = 0; b < nFaces - nInternal; ++b)
        if (!_geometry.isActivePatch(_geometry.patchOfBoundaryFace(static_cast<int>(b))))
          _phi[nInternal + b] = 0.0;
    }
  }
  // Continuity error of the corrected flux (relative to the total volume).
  {
    std::vector<double> div;
    fv::surfaceSum(_geometry, _phi, div);
    double sum = 0.0, volume = 0.0;
    for (std::size_t c = 0; c < nCells; ++c) {
      sum += std::abs(div[c]) * _dt;
      volume += _mesh.cellVolumes()[c];
    }
    _report.continuityError = sum / volume;
  }
  // Explicit pressure relaxation (1 on the final outer corrector).
  const double alphaP = finalOuter ? 1.0 : _pimple.pressureRelaxation;
  if (alphaP < 1.0) {
    for (std::size_t c = 0; c < nCells; ++c)
      _p.cells()[c] = pPrev[c] + alphaP * (_p.cells()[c] - pPrev[c]);
    _p.correctBoundary(_mesh);
  }
  std::vector<Eigen::Vector3d> gradP;
  _gradScheme.cellGradient(_p, gradP);
  for (std::size_t c = 0; c < nCells; ++c)
    _u.cells()[c] = hbyA.cells()[c] - rAU[c] * gradP[c];
  zeroEmptyDirection(_u.cells());
  _u.correctBoundary(_mesh);
  updateFaceVelocity();
}

void PimpleSolver::courant()
{
  std::vector<double> sumPhi(static_cast<std::size_t>(_mesh.cellCount()), 0.0);
  const auto &own = _mesh.owner();
  const auto &nei = _mesh.neighbour();
  for (std::size_t f = 0; f < _phi.size(); ++f) {
    const double a = std::abs(_phi[f] - (_moving ? _meshPhi[f] : 0.0));
    sumPhi[static_cast<std::size_t>(own[f])] += a;
    if (f < nei.size())
      sumPhi[static_cast<std::size_t>(nei[f])] += a;
  }
  double maxCo = 0.0, sum = 0.0, volume = 0.0;
  for (std::size_t c = 0; c < sumPhi.size(); ++c) {
    const double v = _mesh.cellVolumes()[c];
    maxCo = std::max(maxCo, 0.5 * sumPhi[c] / v * _dt);
    sum += sumPhi[c];
    volume += v;
  }
  _report.courantMax = maxCo;
  _report.courantMean = 0.5 * sum / volume * _dt;
}

void PimpleSolver::postSolve()
{
  if (!std::isfinite(_report.courantMax))
    throw FluidError("the flow diverged at t = " + std::to_string(_time) +
                     " (non-finite Courant number); reduce `time: step:` or check the boundary conditions");
}

FlowState PimpleSolver::saveState() const
{
  FlowState s;
  s.time = _time;
  s.dt = _dt;
  s.dt0 = _dt0;
  s.timeIndex = _timeIndex;
  s.baseTime = _baseTime;
  s.baseIndex = _baseIndex;
  s.u = _u.cells();
  s.uBoundary = _u.boundary();
  s.u0 = _u0;
  s.u00 = _u00;
  s.p = _p.cells();
  s.pBoundary = _p.boundary();
  s.phi = _phi;
  s.uf = _uf;
  s.uf0 = _uf0;
  s.uf00 = _uf00;
  s.points = _mesh.points();
  s.points0 = _points0;
  s.v0 = _v0;
  s.v00 = _v00;
  s.swept = _swept;
  s.swept0 = _swept0;
  s.meshPhi = _meshPhi;
  s.moving = _moving;
  if (_motion)
    s.motion = _motion->saveState();
  if (_moving)
    s.geometry = std::make_shared<const MovedGeometry>(
        MovedGeometry{_mesh.snapshot(), _geometry.snapshot(), _gradScheme.snapshot()});
  return s;
}

void PimpleSolver::restoreState(const FlowState &s)
{
  if (s.u.size() != _u.cells().size() || s.points.size() != _mesh.points().size())
    throw FluidError("restoreState: the state is of another mesh (" + std::to_string(s.u.size()) + " cells, " +
                     std::to_string(s.points.size()) + " points; this mesh has " +
                     std::to_string(_u.cells().size()) + " and " + std::to_string(_mesh.points().size()) + ")");
  if (s.points != _mesh.points()) {
    if (s.geometry && s.geometry->mesh.points == s.points) {
      _mesh.restore(s.geometry->mesh);
      _geometry.restore(s.geometry->fv);
      _gradScheme.restore(s.geometry->gradient);
    } else {
      _mesh.movePoints(s.points);
      _geometry.update();
      _gradScheme.update();
    }
  }
  _time = s.time;
  _dt = s.dt;
  _dt0 = s.dt0;
  _timeIndex = s.timeIndex;
  _baseTime = s.baseTime;
  _baseIndex = s.baseIndex;
  _u.cells() = s.u;
  _u.boundary() = s.uBoundary;
  _u0 = s.u0;
  _u00 = s.u00;
  _p.cells() = s.p;
  _p.boundary() = s.pBoundary;
  _phi = s.phi;
  _uf = s.uf;
  _uf0 = s.uf0;
  _uf00 = s.uf00;
  _points0 = s.points0;
  _v0 = s.v0;
  _v00 = s.v00;
  _swept = s.swept;
  _swept0 = s.swept0;
  _meshPhi = s.meshPhi;
  _moving = s.moving;
  if (_motion)
    _motion->restoreState(s.motion);
}

void PimpleSolver::faceForces(const std::string &name, std::vector<Eigen::Vector3d> &pressure,
                              std::vector<Eigen::Vector3d> &viscous) const
{
  // As OpenFOAM's forces function object: rho p S and -rho nu S . dev(grad U + grad U^T)
  // with the boundary gradient (its normal part from the face-normal gradient).
  std::vector<Eigen::Matrix3d> grad, gradB;
  _gradScheme.cellGradient(_u, grad);
  _gradScheme.boundaryGradient(_u, grad, gradB);
  const mesh::Patch &patch = _mesh.patch(name);
  const int nInternal = _mesh.internalFaceCount();
  pressure.clear();
  viscous.clear();
  for (int f = patch.start; f < patch.start + patch.size; ++f) {
    const std::size_t b = static_cast<std::size_t>(f - nInternal);
    const Eigen::Vector3d &s = _mesh.faceAreas()[static_cast<std::size_t>(f)];
    const Eigen::Matrix3d &g = gradB[b];
    const Eigen::Matrix3d dev = g + g.transpose() - (2.0 / 3.0) * g.trace() * Eigen::Matrix3d::Identity();
    pressure.push_back(_rho * _p.boundary()[b] * s);
    viscous.push_back(-_rho * _nu * (dev.transpose() * s));
  }
}

Force PimpleSolver::force(const std::vector<std::string> &patches) const
{
  Force total;
  std::vector<Eigen::Vector3d> pressure, viscous;
  for (const std::string &name : patches) {
    faceForces(name, pressure, viscous);
    for (std::size_t f = 0; f < pressure.size(); ++f) {
      total.pressure += pressure[f];
      total.viscous += viscous[f];
    }
  }
  return total;
}

std::vector<Eigen::Vector3d> PimpleSolver::patchFaceCentres(const std::string &name, Positions at) const
{
  const mesh::Patch &patch = _mesh.patch(name);
  if (at == Positions::Current || _initialPoints == _mesh.points()) {
    const auto first = _mesh.faceCentres().begin() + patch.start;
    return std::vector<Eigen::Vector3d>(first, first + patch.size);
  }
  std::vector<Eigen::Vector3d> centres, areas;
  mesh::PolyMeshGeometry::faces(_initialPoints, _mesh.faceOffsets(), _mesh.facePoints(), centres, areas);
  const auto first = centres.begin() + patch.start;
  return std::vector<Eigen::Vector3d>(first, first + patch.size);
}

std::vector<Eigen::Vector3d> PimpleSolver::patchFaceAreas(const std::string &name) const
{
  const mesh::Patch &patch = _mesh.patch(name);
  const auto first = _mesh.faceAreas().begin() + patch.start;
  return std::vector<Eigen::Vector3d>(first, first + patch.size);
}

std::vector<Eigen::Vector3d> PimpleSolver::patchPoints(const std::string &name, Positions at) const
{
  const std::vector<Eigen::Vector3d> &points = at == Positions::Initial ? _initialPoints : _mesh.points();
  const mesh::Patch &patch = _mesh.patch(name);
  std::vector<int> ids;
  for (int f = patch.start; f < patch.start + patch.size; ++f)
    for (int i = 0; i < _mesh.facePointCount(f); ++i)
      ids.push_back(_mesh.facePoint(f, i));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<Eigen::Vector3d> x;
  x.reserve(ids.size());
  for (int i : ids)
    x.push_back(points[static_cast<std::size_t>(i)]);
  return x;
}

void PimpleSolver::setPatchDisplacement(const std::string &patch, const std::vector<Eigen::Vector3d> &displacement)
{
  if (!_motion)
    throw FluidError("setPatchDisplacement('" + patch + "'): the case has no mesh motion; add a `mesh-motion:` " +
                     "section with `" + patch + ": coupled` under its `boundary:`");
  _motion->setPatchDisplacement(patch, displacement);
}

std::vector<Eigen::Vector3d> PimpleSolver::faceTractions(const std::string &name) const
{
  std::vector<Eigen::Vector3d> pressure, viscous;
  faceForces(name, pressure, viscous);
  const std::vector<double> &magSf = _geometry.magSf();
  const int start = _mesh.patch(name).start;
  for (std::size_t f = 0; f < pressure.size(); ++f)
    pressure[f] = (pressure[f] + viscous[f]) / magSf[static_cast<std::size_t>(start) + f];
  return pressure;
}

} // namespace couplet::fluid::flow

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fe/SolidElement.hpp"

#include "element/ReferenceElement.hpp"
#include "element/IncompatibleModes.hpp"
#include "fe/ElementStiffness.hpp"
#include "util/SolidError.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace couplet::solid::fe {
namespace {

using StrainMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 60>;

/// B with rows xx, yy, zz, xy, yz, xz (engineering shear) of the variation of the
/// Green-Lagrange strain: dE = B du, for the deformation gradient F (identity: the
/// small-strain B_0).
void strainMatrix(const element::ShapeGradients &G, const Eigen::Matrix3d &F, StrainMatrix &B)
{
  const Eigen::Index n = G.rows();
  B.resize(6, 3 * n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const double g0 = G(a, 0), g1 = G(a, 1), g2 = G(a, 2);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Index c = 3 * a + i;
      B(0, c) = F(i, 0) * g0;
      B(1, c) = F(i, 1) * g1;
      B(2, c) = F(i, 2) * g2;
      B(3, c) = F(i, 0) * g1 + F(i, 1) * g0;
      B(4, c) = F(i, 1) * g2 + F(i, 2) * g1;
      B(5, c) = F(i, 0) * g2 + F(i, 2) * g0;
    }
  }
}

} // namespace

SolidElement::SolidElement(const element::ElementLabel &label, const element::NodeCoordinates &X,
                           const Matrix6d &D, Kinematics kinematics)
    : _label(label), _X(X), _D(D), _kinematics(kinematics)
{
  _LT = D.llt().matrixU(); // D = L L^T (D is positive definite for -1 < nu < 1/2)
  const element::ReferenceElement &ref = element::ReferenceElement::of(label.type);
  _nodeCount = ref.nodeCount();
  _kernelNodes = _nodeCount;
  element::IncompatibleModes::Centre centre;
  if (ref.hasIncompatibleModes()) {
    if (kinematics == Kinematics::Linear) {
      return; // evaluated through ElementStiffness (condensed modes)
    }
    // NLGEOM: the modes enter F like three more "nodes" whose gradients are the scaled
    // mode gradients; evaluate() solves for their amplitudes element by element.
    centre = element::IncompatibleModes::centre(label, X);
    _kernelNodes = _nodeCount + element::IncompatibleModes::count;
  }
  element::PointGeometry g;
  for (int q = 0; q < ref.rule().size(); ++q) {
    const Eigen::Vector3d &xi = ref.rule().point(q);
    element::ElementGeometry::evaluate(label, ref.gradients(q), X, xi, g);
    element::ShapeGradients G(_kernelNodes, 3);
    G.topRows(_nodeCount) = g.dNdX;
    if (_kernelNodes > _nodeCount) {
      G.bottomRows(element::IncompatibleModes::count) =
          element::IncompatibleModes::physicalGradients(xi, centre, g.detJ);
    }
    _dNdX.push_back(G);
    _dV.push_back(g.detJ * ref.rule().weight(q));
  }
}

void SolidElement::evaluate(const ElementVector &ue, ElementVector &fint,
                            ElementMatrix *tangent) const
{
  if (_dNdX.empty()) { // C3D8I, small strain
    const Eigen::MatrixXd K = ElementStiffness::compute(_label, _X, _D);
    fint = K * ue;
    if (tangent != nullptr) {
      *tangent = K;
    }
    return;
  }
  if (_kernelNodes == _nodeCount) {
    integrate(ue, fint, tangent);
    return;
  }
  // C3D8I under NLGEOM: the mode amplitudes alpha solve f_alpha(u, alpha) = 0 (Newton, from
  // alpha = 0: they are a function of u, so the element has no history to save); then
  // f = f_u and the consistent tangent is the condensed K_uu - K_ua K_aa^-1 K_au.
  const int m = dofCount();
  constexpr int ma = 3 * element::IncompatibleModes::count;
  ElementVector full = ElementVector::Zero(m + ma);
  full.head(m) = ue;
  ElementVector f;
  ElementMatrix K;
  double first = -1.0;
  double previous = 0.0;
  for (int iteration = 0;; ++iteration) {
    integrate(full, f, &K);
    const double r = f.tail(ma).cwiseAbs().maxCoeff();
    // Force scale: the nodal forces, or what the element's stiffness makes of its
    // displacements (a rigid motion leaves no stress, so f alone would be round-off).
    const double scale =
        std::max({f.head(m).cwiseAbs().maxCoeff(),
                  K.diagonal().cwiseAbs().maxCoeff() * full.cwiseAbs().maxCoeff(), 1e-300});
    if (first < 0.0) {
      first = r;
    }
    const Eigen::Matrix<double, ma, ma> Kaa =
        K.bottomRightCorner(ma, ma).selfadjointView<Eigen::Lower>();
    // Converged, or at the round-off floor (Newton stops gaining: r no longer halves).
    const bool floor = iteration >= 2 && r >= 0.5 * previous && r <= 1e-6 * scale;
    previous = r;
    if (r <= 1e-10 * scale || r <= 1e-12 * first || r == 0.0 || floor) {
      fint = f.head(m);
      if (tangent != nullptr) {
        const ElementMatrix Kuu = K.topLeftCorner(m, m).selfadjointView<Eigen::Lower>();
        const Eigen::Matrix<double, Eigen::Dynamic, ma, Eigen::ColMajor, 60, ma> Kua =
            K.bottomLeftCorner(ma, m).transpose();
        *tangent = Kuu - Kua * Kaa.ldlt().solve(Kua.transpose());
      }
      return;
    }
    if (iteration == 25) {
      throw SolidError("element " + std::to_string(_label.id) +
                       " (C3D8I): its incompatible modes did not converge in 25 iterations "
                       "(residual " + std::to_string(r / scale) +
                       " of the nodal forces); the element is too distorted for NLGEOM: "
                       "refine the mesh or use C3D20R");
    }
    full.tail(ma) -= Kaa.ldlt().solve(f.tail(ma));
  }
}

void SolidElement::integrate(const ElementVector &ue, ElementVector &fint,
                             ElementMatrix *tangent) const
{
  const int n = _kernelNodes;
  const int m = 3 * n;
  fint.setZero(m);
  if (tangent != nullptr) {
    tangent->setZero(m, m);
  }
  const bool large = _kinematics == Kinematics::TotalLagrangian;
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor, 20, 3>> U(
      ue.data(), n, 3);
  StrainMatrix B;
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 60> LB;
  for (std::size_t q = 0; q < _dV.size(); ++q) {
    const element::ShapeGradients &G = _dNdX[q];
    const double dV = _dV[q];
    const Eigen::Matrix3d H = U.transpose() * G; // H(i,J) = du_i/dX_J
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d E;
    if (large) {
      F += H;
      E = 0.5 * (F.transpose() * F - Eigen::Matrix3d::Identity());
    } else {
      E = 0.5 * (H + H.transpose());
    }
    Eigen::Matrix<double, 6, 1> e;
    e << E(0, 0), E(1, 1), E(2, 2), 2.0 * E(0, 1), 2.0 * E(1, 2), 2.0 * E(0, 2);
    const Eigen::Matrix<double, 6, 1> S = _D * e;
    strainMatrix(G, F, B);
    fint.noalias() += dV * (B.transpose() * S);
    if (tangent == nullptr) {
      continue;
    }
    // B^T D B dV = (L^T B)^T (L^T B) dV with D = L L^T: a symmetric rank-6 update of the
    // lower triangle only.
    LB.noalias() = std::sqrt(dV) * (_LT * B);
    tangent->selfadjointView<Eigen::Lower>().rankUpdate(LB.transpose());
    if (large) {
      Eigen::Matrix3d Smat;
      Smat << S(0), S(3), S(5), S(3), S(1), S(4), S(5), S(4), S(2);
      const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, 20, 3> GS =
          dV * (G * Smat);
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 20, 20> Kg =
          GS * G.transpose();
      for (int b = 0; b < n; ++b) {
        for (int a = b; a < n; ++a) {
          const double k = Kg(a, b);
          for (int i = 0; i < 3; ++i) {
            (*tangent)(3 * a + i, 3 * b + i) += k;
          }
        }
      }
    }
  }
}

} // namespace couplet::solid::fe

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fe/ElementStress.hpp"

#include "element/IncompatibleModes.hpp"
#include "element/ReferenceElement.hpp"
#include "element/ShapeFunctions.hpp"
#include "util/SolidError.hpp"

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace couplet::solid::fe {
namespace {

using Matrix3d = Eigen::Matrix3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Small-strain B (xx, yy, zz, xy, yz, xz, engineering shear) for gradient rows G (one
/// row per node or mode). The same matrix as in ElementStiffness, needed here only to
/// recover the C3D8I mode amplitudes.
Eigen::MatrixXd strainMatrix(const Eigen::Ref<const Eigen::MatrixXd> &G)
{
  const Eigen::Index n = G.rows();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 3 * n);
  for (Eigen::Index a = 0; a < n; ++a) {
    B(0, 3 * a) = G(a, 0);
    B(1, 3 * a + 1) = G(a, 1);
    B(2, 3 * a + 2) = G(a, 2);
    B(3, 3 * a) = G(a, 1);
    B(3, 3 * a + 1) = G(a, 0);
    B(4, 3 * a + 1) = G(a, 2);
    B(4, 3 * a + 2) = G(a, 1);
    B(5, 3 * a) = G(a, 2);
    B(5, 3 * a + 2) = G(a, 0);
  }
  return B;
}

/// Symmetric 3x3 tensor -> Voigt with engineering shear (for D).
Vector6d engineering(const Matrix3d &e)
{
  Vector6d v;
  v << e(0, 0), e(1, 1), e(2, 2), 2.0 * e(0, 1), 2.0 * e(1, 2), 2.0 * e(0, 2);
  return v;
}

/// Symmetric 3x3 tensor -> the 6 tensor components (xx, yy, zz, xy, yz, xz).
Eigen::Matrix<double, 1, 6> components(const Matrix3d &t)
{
  Eigen::Matrix<double, 1, 6> v;
  v << t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(0, 2);
  return v;
}

Matrix3d tensor(const Vector6d &s)
{
  Matrix3d t;
  t << s(0), s(3), s(5), //
      s(3), s(1), s(4),  //
      s(5), s(4), s(2);
  return t;
}

/// The C3D8I mode amplitudes alpha (row k: the displacement vector of mode k) that the
/// condensed small-strain element carries for the nodal displacements ue.
Matrix3d modeAmplitudes(const element::ElementLabel &label, const element::ReferenceElement &ref,
                        const element::NodeCoordinates &X,
                        const Eigen::Ref<const Eigen::VectorXd> &ue, const Matrix6d &D)
{
  constexpr int m = 3 * element::IncompatibleModes::count;
  const element::IncompatibleModes::Centre centre = element::IncompatibleModes::centre(label, X);
  Eigen::MatrixXd Kau = Eigen::MatrixXd::Zero(m, ue.size());
  Eigen::MatrixXd Kaa = Eigen::MatrixXd::Zero(m, m);
  element::PointGeometry g;
  for (int q = 0; q < ref.rule().size(); ++q) {
    const Eigen::Vector3d &xi = ref.rule().point(q);
    element::ElementGeometry::evaluate(label, ref.gradients(q), X, xi, g);
    const double dV = g.detJ * ref.rule().weight(q);
    const Eigen::MatrixXd Ba =
        strainMatrix(element::IncompatibleModes::physicalGradients(xi, centre, g.detJ));
    const Eigen::MatrixXd BaD = Ba.transpose() * D;
    Kau.noalias() += dV * (BaD * strainMatrix(g.dNdX));
    Kaa.noalias() += dV * (BaD * Ba);
  }
  const Eigen::VectorXd alpha = -Kaa.partialPivLu().solve(Kau * ue);
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(alpha.data());
}

ExtrapolationMatrix buildExtrapolation(element::ElementType type)
{
  const element::ReferenceElement &ref = element::ReferenceElement::of(type);
  const int n = ref.nodeCount();
  const int nq = ref.rule().size();
  if (type == element::ElementType::C3D4) {
    return ExtrapolationMatrix::Ones(n, nq); // one point: constant over the element
  }
  const element::CellType basisCell =
      type == element::ElementType::C3D10   ? element::CellType::Tet4
      : type == element::ElementType::C3D20 ? element::CellType::Hex20
                                            : element::CellType::Hex8;
  const element::ShapeFunctions basis(basisCell);
  const int nb = basis.nodeCount();
  Eigen::MatrixXd P(nq, nb), Nn(n, nb);
  element::ShapeValues N;
  for (int q = 0; q < nq; ++q) {
    basis.values(ref.rule().point(q), N);
    P.row(q) = N.transpose();
  }
  for (int a = 0; a < n; ++a) {
    // A linear basis evaluated at a mid-edge node is the mean of the edge's corners.
    basis.values(ref.shape().nodeCoordinates(a), N);
    Nn.row(a) = N.transpose();
  }
  // Least squares (P has full column rank for every type): c = (P^T P)^-1 P^T y.
  const Eigen::MatrixXd fit = (P.transpose() * P).partialPivLu().solve(P.transpose());
  return Nn * fit;
}

} // namespace

StressStrain ElementStress::compute(const element::ElementLabel &label,
                                    const element::NodeCoordinates &X,
                                    const Eigen::Ref<const Eigen::VectorXd> &ue, const Matrix6d &D,
                                    bool nonlinear)
{
  const element::ReferenceElement &ref = element::ReferenceElement::of(label.type);
  const int n = ref.nodeCount();
  const int nq = ref.rule().size();
  if (ue.size() != 3 * n || X.rows() != n) {
    throw std::invalid_argument("ElementStress: element " + std::to_string(label.id) + " has " +
                                std::to_string(n) + " nodes but " + std::to_string(X.rows()) +
                                " coordinates and " + std::to_string(ue.size()) +
                                " displacement entries were passed");
  }
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> U(ue.data(),
                                                                                     n, 3);
  const bool modes = ref.hasIncompatibleModes() && !nonlinear;
  Matrix3d alpha = Matrix3d::Zero();
  element::IncompatibleModes::Centre centre;
  if (modes) {
    alpha = modeAmplitudes(label, ref, X, ue, D);
    centre = element::IncompatibleModes::centre(label, X);
  }

  StressStrain out;
  out.stress.resize(nq, 6);
  out.strain.resize(nq, 6);
  element::PointGeometry g;
  for (int q = 0; q < nq; ++q) {
    const Eigen::Vector3d &xi = ref.rule().point(q);
    element::ElementGeometry::evaluate(label, ref.gradients(q), X, xi, g);
    Matrix3d H = U.transpose() * g.dNdX; // H(i, j) = du_i / dX_j
    if (modes) {
      H += alpha.transpose() * element::IncompatibleModes::physicalGradients(xi, centre, g.detJ);
    }
    if (!nonlinear) {
      const Matrix3d eps = 0.5 * (H + H.transpose());
      out.strain.row(q) = components(eps);
      out.stress.row(q) = (D * engineering(eps)).transpose();
      continue;
    }
    const Matrix3d F = Matrix3d::Identity() + H;
    const double J = F.determinant();
    if (!(J > 0.0)) {
      std::ostringstream s;
      s << "element " << label.id << " (" << model::elementTypeName(label.type)
        << "): the displacements invert it (det F = " << J << " at integration point " << q + 1
        << "); the deformation is too large for the increment: reduce the increment size";
      throw SolidError(s.str());
    }
    const Matrix3d E = 0.5 * (F.transpose() * F - Matrix3d::Identity());
    const Matrix3d S = tensor(D * engineering(E));
    out.strain.row(q) = components(E);
    out.stress.row(q) = components(F * S * F.transpose() / J);
  }
  return out;
}

const ExtrapolationMatrix &ElementStress::extrapolation(element::ElementType type)
{
  static const std::array<ExtrapolationMatrix, 6> table = [] {
    std::array<ExtrapolationMatrix, 6> t;
    for (element::ElementType e :
         {element::ElementType::C3D8, element::ElementType::C3D8I, element::ElementType::C3D20,
          element::ElementType::C3D20R, element::ElementType::C3D4, element::ElementType::C3D10}) {
      t[static_cast<std::size_t>(e)] = buildExtrapolation(e);
    }
    return t;
  }();
  return table[static_cast<std::size_t>(type)];
}

NodeTensors ElementStress::toNodes(element::ElementType type, const PointTensors &values)
{
  const ExtrapolationMatrix &E = extrapolation(type);
  if (values.rows() != E.cols()) {
    throw std::invalid_argument("ElementStress::toNodes: " + model::elementTypeName(type) +
                                " has " + std::to_string(E.cols()) +
                                " integration points, got " + std::to_string(values.rows()));
  }
  return E * values;
}

double ElementStress::vonMises(const Eigen::Ref<const Eigen::Matrix<double, 1, 6>> &s)
{
  const double a = s(0) - s(1), b = s(1) - s(2), c = s(2) - s(0);
  return std::sqrt(0.5 * (a * a + b * b + c * c) +
                   3.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

} // namespace couplet::solid::fe

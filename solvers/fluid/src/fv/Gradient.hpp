// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once

#include "field/VolField.hpp"
#include "fv/FvGeometry.hpp"

#include <Eigen/Core>

#include <vector>

namespace couplet::fluid::fv {

/// The gradient type of a value type: a vector for a scalar, for a vector U the tensor
/// G_ij = d U_j / d x_i (OpenFOAM's convention).
template <class T> struct GradientOf;
template <> struct GradientOf<double> { using type = Eigen::Vector3d; };
template <> struct GradientOf<Eigen::Vector3d> { using type = Eigen::Matrix3d; };
template <class T> using Gradient = typename GradientOf<T>::type;

/// d . G: the change of the field along d (for a vector field, (d . G)_j = d_i G_ij).
inline double alongDirection(const Eigen::Vector3d &d, const Eigen::Vector3d &g) { return d.dot(g); }
inline Eigen::Vector3d alongDirection(const Eigen::Vector3d &d, const Eigen::Matrix3d &g)
{
  return g.transpose() * d;
}

/// Cell gradients by the Gauss theorem with linear face interpolation (OpenFOAM's
/// "Gauss linear"), or by weighted least squares on the face neighbours (and boundary
/// face values), OpenFOAM's "leastSquares". Empty faces do not contribute.
/// The boundary values are the patch cell's gradient with the normal part replaced by the
/// face-normal gradient of the boundary condition (as OpenFOAM's gaussGrad does), which is
/// what wall shear stresses are computed from.
class GradientScheme final {
public:
  enum class Method { GaussLinear, LeastSquares };
  /// @param limiter OpenFOAM's cellLimited coefficient k in [0, 1]: 0 leaves the gradient
  ///        unlimited; k > 0 scales each cell's gradient (per component) so that it does not
  ///        extrapolate a face value beyond the range of the cell and its face neighbours,
  ///        widened by (1/k - 1) times that range.
  GradientScheme(const FvGeometry &geometry, Method method, double limiter = 0.0);
  /// Recomputes the least-squares vectors after the mesh moved.
  void update();
  /// The least-squares vectors (empty for Gauss), to go back to without recomputing.
  struct Snapshot {
    std::vector<Eigen::Vector3d> ownLs, neiLs;
  };
  Snapshot snapshot() const { return Snapshot{_ownLs, _neiLs}; }
  void restore(const Snapshot &s)
  {
    _ownLs = s.ownLs;
    _neiLs = s.neiLs;
  }

  template <class T>
  void cellGradient(const field::VolField<T> &psi, std::vector<Gradient<T>> &grad) const;
  /// Boundary face gradients from the cell gradients (see above).
  template <class T>
  void boundaryGradient(const field::VolField<T> &psi, const std::vector<Gradient<T>> &grad,
                        std::vector<Gradient<T>> &boundary) const;

private:
  template <class T> void limit(const field::VolField<T> &psi, std::vector<Gradient<T>> &grad) const;

  const FvGeometry &_geometry;
  Method _method;
  double _limiter;
  // Least squares: per face the owner's and the neighbour's weight vectors.
  std::vector<Eigen::Vector3d> _ownLs, _neiLs;
};

} // namespace couplet::fluid::fv

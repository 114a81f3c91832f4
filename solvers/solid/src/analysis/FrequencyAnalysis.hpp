// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "analysis/StructuralSystem.hpp"
#include "fe/ActiveConditions.hpp"
#include "model/Step.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <vector>

namespace couplet::solid::analysis {

/// The eigenmodes of a *FREQUENCY step, in ascending order of eigenvalue.
struct FrequencyResult {
  /// ccx's "MODE NO": the position (1-based) of each mode among the step.frequency.modes
  /// lowest modes that were computed. Without a frequency range these are 1, 2, ..., N;
  /// with one, the modes outside the range are left out and the numbers keep their gaps.
  std::vector<int> modeNumbers;
  /// lambda = omega^2 in (rad/time)^2 of K phi = lambda M phi.
  std::vector<double> eigenvalues;
  /// sqrt(lambda) / (2 pi) in cycles/time (Hz for seconds); 0 for lambda < 0 (a round-off
  /// small negative value of a rigid-body mode, or an unstable, buckled reference state:
  /// ccx prints sqrt(-lambda) as the imaginary part; the sign stays in eigenvalues).
  std::vector<double> frequenciesHz;
  /// Over all dofs (DofMap order), mass-normalised (phi^T M phi = 1), zero at the
  /// prescribed dofs and at nodes no element uses; the sign makes the component of largest
  /// magnitude positive (ARPACK and Spectra leave it arbitrary).
  std::vector<Eigen::VectorXd> modeShapes;
  double shift = 0.0; ///< sigma of the factorised K - sigma M, in (rad/time)^2
};

/// Modal analysis of a *FREQUENCY step: the lowest eigenpairs of K phi = lambda M phi.
///
/// As ccx: the free dofs are those of nodes used by an element and not prescribed by a
/// *BOUNDARY in force (the prescribed values are taken as zero); K is the tangent
/// stiffness of @p system at @p u0, M the consistent mass of StructuralSystem::assembleMass
/// (ccx's *FREQUENCY integrates it with each element's own scheme, e_c3d.f with
/// intscheme = 0: C3D4 1 point, C3D10 4, C3D20R 2x2x2). The step.frequency.modes lowest
/// modes are computed (ShiftInvertLanczos: Spectra, K - sigma M factorised once) and,
/// when the *FREQUENCY line gives a range (lower, upper in cycles/time), only those with
/// (2 pi lower)^2 <= lambda <= (2 pi upper)^2 are returned: ccx computes as many modes as
/// requested and filters them (ccx manual: "if the highest calculated frequency is smaller
/// than the upper value of the requested frequency range, there is no guarantee that all
/// eigenfrequencies within the requested range were calculated"); it does not shift to
/// the lower bound, and neither does this.
///
/// Reference state: ccx's *FREQUENCY uses the linear stiffness of the undeformed
/// structure, even after an NLGEOM step (frequencys.f resets the carried-over NLGEOM flag
/// iperturb(1) = 2 to 0); only *STEP, PERTURBATION takes the tangent at the displacement
/// of the previous step, with its stress stiffening (ccx 2.20: a cantilever after an NLGEOM
/// tension step has its unloaded frequencies; after the same step with PERTURBATION they
/// double). So pass a Linear-kinematics system for ccx's default (u0 is then irrelevant),
/// and a TotalLagrangian system with the previous step's displacement for PERTURBATION.
class FrequencyAnalysis final {
public:
  /// @param system the discretised model (K and M)
  /// @param step a *FREQUENCY step (procedure Frequency)
  /// @param conditions the boundary conditions in force in @p step
  /// @param u0 displacement of the reference state over all dofs (see above)
  /// @param progress when not null, receives a summary line and one line per mode
  /// @throws SolidError (naming step.where) for a frequency range that is negative or
  ///         empty, or that none of the computed modes falls in; for fewer free dofs than
  ///         modes + 1; for a shifted matrix that cannot be factorised; when the Lanczos
  ///         iteration does not converge. From StructuralSystem: a material without
  ///         *DENSITY.
  static FrequencyResult run(const StructuralSystem &system, const model::Step &step,
                             const fe::ActiveConditions &conditions, const Eigen::VectorXd &u0,
                             std::ostream *progress);
};

} // namespace couplet::solid::analysis

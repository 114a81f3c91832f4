// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// Diagonal scaling of the quasi-Newton least-squares system, one weight per data
/// block (preCICE <preconditioner type="..."/>). Named BlockPreconditioner because
/// `Preconditioner` is the configuration enum in Acceleration.hpp.
#include "acceleration/Acceleration.hpp"

#include <Eigen/Core>

#include <vector>

namespace couplet::acceleration {

class BlockPreconditioner final {
public:
  /// @param type          constant: w_b = 1 / scaling_b;
  ///                      value: w_b = 1 / ||x_b|| of the first iterate of each window;
  ///                      residual: w_b = 1 / ||r_b|| of every iteration;
  ///                      residual-sum: w_b = 1 / s_b, s_b = sum over the iterations of
  ///                      the current window of ||r_b|| / ||r|| (reset every window).
  /// @param freezeAfter   after this many completed windows the weights stay fixed; -1 never.
  /// @param updateOnThreshold new weights are only taken over when one of them differs
  ///                      from the weight in use by more than a factor 10 (preCICE 3.2,
  ///                      update-on-threshold): avoids recomputing the QR every iteration.
  BlockPreconditioner(Preconditioner type, std::vector<Block> blocks, int freezeAfter,
                      bool updateOnThreshold);

  /// Updates the weights for one iteration.
  /// @param firstIteration first iteration of a time window
  /// @return true if the weights in use changed (then the QR of P V must be rebuilt)
  bool update(bool firstIteration, const Eigen::VectorXd &x, const Eigen::VectorXd &residual);

  /// The current window converged.
  void windowConverged();

  /// v <- P v and v <- P^{-1} v, block by block.
  void apply(Eigen::Ref<Eigen::VectorXd> v) const;
  void revert(Eigen::Ref<Eigen::VectorXd> v) const;

  const std::vector<double> &weights() const { return _weights; }
  const std::vector<Block> &blocks() const { return _blocks; }
  bool frozen() const { return _freezeAfter >= 0 && _completedWindows >= _freezeAfter; }
  int completedWindows() const { return _completedWindows; }
  /// A restart continues with the weights and window count of the earlier run.
  /// @pre weights.size() == blocks().size()
  void restore(std::vector<double> weights, int completedWindows);

private:
  bool takeOver(const std::vector<double> &candidate);
  double blockNorm(const Eigen::VectorXd &v, const Block &block) const;

  Preconditioner _type;
  std::vector<Block> _blocks;
  int _freezeAfter;
  bool _updateOnThreshold;
  int _completedWindows = 0;
  std::vector<double> _weights;
  std::vector<double> _residualSums;
};

} // namespace couplet::acceleration

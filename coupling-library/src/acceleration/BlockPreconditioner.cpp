// SPDX-License-Identifier: LGPL-3.0-or-later
#include "acceleration/BlockPreconditioner.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace couplet::acceleration {

namespace {
constexpr double thresholdFactor = 10.0;
}

BlockPreconditioner::BlockPreconditioner(Preconditioner type, std::vector<Block> blocks,
                                         int freezeAfter, bool updateOnThreshold)
    : _type(type), _blocks(std::move(blocks)), _freezeAfter(freezeAfter),
      _updateOnThreshold(updateOnThreshold), _weights(_blocks.size(), 1.0),
      _residualSums(_blocks.size(), 0.0)
{
  if (_type == Preconditioner::Constant) {
    for (std::size_t b = 0; b < _blocks.size(); ++b) {
      _weights[b] = 1.0 / _blocks[b].scaling;
    }
  }
}

double BlockPreconditioner::blockNorm(const Eigen::VectorXd &v, const Block &block) const
{
  return v.segment(block.offset, block.size).norm();
}

bool BlockPreconditioner::takeOver(const std::vector<double> &candidate)
{
  bool change = !_updateOnThreshold;
  if (_updateOnThreshold) {
    for (std::size_t b = 0; b < candidate.size(); ++b) {
      const double ratio = candidate[b] / _weights[b];
      change = change || ratio > thresholdFactor || ratio < 1.0 / thresholdFactor;
    }
  }
  if (change && candidate != _weights) {
    _weights = candidate;
    return true;
  }
  return false;
}

bool BlockPreconditioner::update(bool firstIteration, const Eigen::VectorXd &x,
                                 const Eigen::VectorXd &residual)
{
  if (_type == Preconditioner::Constant || frozen()) {
    return false;
  }
  std::vector<double> candidate = _weights;
  if (_type == Preconditioner::Value) {
    if (!firstIteration) {
      return false;
    }
    for (std::size_t b = 0; b < _blocks.size(); ++b) {
      const double norm = blockNorm(x, _blocks[b]);
      if (norm > 0.0) { // all-zero data (e.g. the first window): keep the weight
        candidate[b] = 1.0 / norm;
      }
    }
  } else if (_type == Preconditioner::Residual) {
    for (std::size_t b = 0; b < _blocks.size(); ++b) {
      const double norm = blockNorm(residual, _blocks[b]);
      if (norm > 0.0) {
        candidate[b] = 1.0 / norm;
      }
    }
  } else { // ResidualSum
    const double total = residual.norm();
    if (!(total > 0.0)) {
      return false;
    }
    for (std::size_t b = 0; b < _blocks.size(); ++b) {
      _residualSums[b] += blockNorm(residual, _blocks[b]) / total;
      if (_residualSums[b] > 0.0) {
        candidate[b] = 1.0 / _residualSums[b];
      }
    }
  }
  return takeOver(candidate);
}

void BlockPreconditioner::windowConverged()
{
  ++_completedWindows;
  std::fill(_residualSums.begin(), _residualSums.end(), 0.0);
}

void BlockPreconditioner::restore(std::vector<double> weights, int completedWindows)
{
  if (_type != Preconditioner::Constant) { // constant: this run's scaling, whatever the earlier run used
    _weights = std::move(weights);
  }
  _completedWindows = completedWindows;
  std::fill(_residualSums.begin(), _residualSums.end(), 0.0);
}

void BlockPreconditioner::apply(Eigen::Ref<Eigen::VectorXd> v) const
{
  for (std::size_t b = 0; b < _blocks.size(); ++b) {
    v.segment(_blocks[b].offset, _blocks[b].size) *= _weights[b];
  }
}

void BlockPreconditioner::revert(Eigen::Ref<Eigen::VectorXd> v) const
{
  for (std::size_t b = 0; b < _blocks.size(); ++b) {
    v.segment(_blocks[b].offset, _blocks[b].size) /= _weights[b];
  }
}

} // namespace couplet::acceleration

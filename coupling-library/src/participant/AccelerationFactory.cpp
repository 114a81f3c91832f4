// SPDX-License-Identifier: LGPL-3.0-or-later
#include "participant/AccelerationFactory.hpp"

namespace couplet::participant {

acceleration::Settings accelerationSettings(const config::AccelerationConfig &c) {
  using namespace acceleration;
  Settings s;
  switch (c.type) {
  case config::AccelerationType::Constant: s.type = Type::Constant; break;
  case config::AccelerationType::Aitken: s.type = Type::Aitken; break;
  case config::AccelerationType::IQNILS: s.type = Type::IQNILS; break;
  case config::AccelerationType::IQNIMVJ: s.type = Type::IQNIMVJ; break;
  }
  s.relaxation = c.relaxation;
  s.initialRelaxation = c.initialRelaxation;
  s.enforceInitialRelaxation = c.enforceInitialRelaxation;
  s.maxUsedIterations = c.maxUsedIterations;
  s.timeWindowsReused = c.timeWindowsReused;
  switch (c.filter) {
  case config::FilterType::None: s.filter = Filter::None; break;
  case config::FilterType::QR1: s.filter = Filter::QR1; break;
  case config::FilterType::QR1Absolute: s.filter = Filter::QR1Absolute; break;
  case config::FilterType::QR2: s.filter = Filter::QR2; break;
  case config::FilterType::QR3: s.filter = Filter::QR3; break;
  }
  s.filterLimit = c.filterLimit;
  switch (c.preconditioner) {
  case config::PreconditionerType::Constant: s.preconditioner = Preconditioner::Constant; break;
  case config::PreconditionerType::Value: s.preconditioner = Preconditioner::Value; break;
  case config::PreconditionerType::Residual: s.preconditioner = Preconditioner::Residual; break;
  case config::PreconditionerType::ResidualSum: s.preconditioner = Preconditioner::ResidualSum; break;
  }
  s.preconditionerFreezeAfter = c.preconditionerFreezeAfter;
  s.preconditionerUpdateOnThreshold = c.preconditionerUpdateOnThreshold;
  s.alwaysBuildJacobian = c.alwaysBuildJacobian;
  switch (c.restartType) {
  case config::IMVJRestartType::NoRestart: s.restartMode = RestartMode::NoRestart; break;
  case config::IMVJRestartType::Zero: s.restartMode = RestartMode::Zero; break;
  case config::IMVJRestartType::LeastSquares: s.restartMode = RestartMode::LeastSquares; break;
  case config::IMVJRestartType::SVD: s.restartMode = RestartMode::SVD; break;
  case config::IMVJRestartType::Slide: s.restartMode = RestartMode::Slide; break;
  }
  s.restartChunkSize = c.restartChunkSize;
  s.restartReusedTimeWindows = c.restartReusedTimeWindows;
  s.restartTruncationThreshold = c.restartTruncationThreshold;
  return s;
}

} // namespace couplet::participant

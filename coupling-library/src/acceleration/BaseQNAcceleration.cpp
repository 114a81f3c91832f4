// SPDX-License-Identifier: LGPL-3.0-or-later
#include "acceleration/BaseQNAcceleration.hpp"

#include "com/ByteReader.hpp"
#include "com/ByteWriter.hpp"
#include "util/Check.hpp"

#include <algorithm>
#include <cmath>

namespace couplet::acceleration {

namespace {
Eigen::Index totalSize(const std::vector<Block> &blocks)
{
  Eigen::Index n = 0;
  for (const Block &b : blocks) {
    n += b.size;
  }
  return n;
}
} // namespace

BaseQNAcceleration::BaseQNAcceleration(const Settings &settings, std::vector<Block> blocks,
                                       int extraFields, const char *loggerName)
    : _log(loggerName), _settings(settings), _size(totalSize(blocks)),
      _preconditioner(settings.preconditioner, blocks, settings.preconditionerFreezeAfter,
                      settings.preconditionerUpdateOnThreshold),
      _columns(_size, 2 + extraFields), _qr(_size)
{
}

Eigen::VectorXd BaseQNAcceleration::accelerate(const Eigen::VectorXd &x, const Eigen::VectorXd &xTilde)
{
  Eigen::VectorXd values = xTilde;
  accelerateInPlace(x, values);
  return values;
}

void BaseQNAcceleration::accelerateInPlace(const Eigen::VectorXd &x, Eigen::VectorXd &values)
{
  COUPLET_CHECK(x.size() == _size && values.size() == _size,
                "The acceleration was configured for " << _size << " values (sum of its <data> blocks) "
                << "but received x of size " << x.size() << " and H(x) of size " << values.size()
                << "; the meshes of the accelerated data must not change during the run");
  const Eigen::VectorXd &xTilde = values; // read-only until the next input is written
  _residual.noalias() = xTilde - x;
  _qr.invalidateProjection(); // it belongs to the residual of the previous iteration
  const bool weightsChanged = _preconditioner.update(_firstIteration, x, _residual);
  prepareIteration(_residual);

  bool inserted = false;
  if (!_firstIteration) {
    _columns.insertFront(_window);
    const bool rebuildFollows = weightsChanged || _settings.filter == Filter::QR2;
    formNewColumn(xTilde, !rebuildFollows);
    fillNewColumn();
    inserted = true;
    if (!rebuildFollows) {
      // Q^T P r comes out of the Gram-Schmidt passes (no extra pass over Q)
      if (!_qr.insertColumn(0, _scaled, 0.0, &_scaledResidual)) { // dependent or zero: discard
        _columns.remove(0);
        ++_statistics.deletedColumns;
        ++_statistics.totalDeletedColumns;
        inserted = false;
      }
    }
  }
  applyFilter(weightsChanged, inserted);
  dropByMaxUsedIterations();
  if (_firstIteration) {
    _oldXTilde = xTilde; // later iterations copy it in formNewColumn()
  }

  const bool relax = !hasJacobianInformation() ||
                     (_firstIteration && _settings.enforceInitialRelaxation);
  if (relax) {
    values.noalias() = x + _settings.initialRelaxation * _residual;
  } else {
    addUpdate(_residual, values);
  }
  _oldResidual.swap(_residual); // _residual's storage is overwritten in the next call
  _firstIteration = false;
  _statistics.columns = _columns.cols();
}

void BaseQNAcceleration::formNewColumn(const Eigen::VectorXd &xTilde, bool scale)
{
  // Chunks small enough that the seven vectors involved stay in the L1/L2 cache between
  // the statements: one sweep over memory instead of five (the step is bandwidth-bound).
  constexpr Eigen::Index chunk = 512;
  auto v = _columns.column(fieldV, 0);
  auto w = _columns.column(fieldW, 0);
  if (scale) {
    _scaled.resize(_size);
    _scaledResidual.resize(_size);
  }
  const std::vector<Block> &blocks = _preconditioner.blocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const double weight = _preconditioner.weights()[b];
    const Eigen::Index end = blocks[b].offset + blocks[b].size;
    for (Eigen::Index start = blocks[b].offset; start < end; start += chunk) {
      const Eigen::Index length = std::min(chunk, end - start);
      v.segment(start, length) = _residual.segment(start, length) - _oldResidual.segment(start, length);
      w.segment(start, length) = xTilde.segment(start, length) - _oldXTilde.segment(start, length);
      _oldXTilde.segment(start, length) = xTilde.segment(start, length);
      if (scale) {
        _scaled.segment(start, length) = weight * v.segment(start, length);
        _scaledResidual.segment(start, length) = weight * _residual.segment(start, length);
      }
    }
  }
}

void BaseQNAcceleration::removeColumn(int k, int &counter)
{
  _qr.deleteColumn(k);
  _columns.remove(k);
  ++counter;
}

void BaseQNAcceleration::rebuildQR(double qr2Limit)
{
  _qr.reset(_size);
  int k = 0;
  while (k < _columns.cols()) {
    _scaled = _columns.column(fieldV, k);
    _preconditioner.apply(_scaled);
    if (_qr.insertColumn(_qr.cols(), _scaled, qr2Limit)) {
      ++k;
    } else {
      _columns.remove(k);
      ++_statistics.deletedColumns;
      ++_statistics.totalDeletedColumns;
    }
  }
}

void BaseQNAcceleration::applyFilter(bool weightsChanged, bool inserted)
{
  const double limit = _settings.filterLimit;
  const int before = _columns.cols();
  switch (_settings.filter) {
  case Filter::QR2:
    // preCICE QR2: rebuild the QR from the newest column on, discarding every column
    // whose part orthogonal to the newer ones is below limit * its norm. O(n m^2).
    if (inserted || weightsChanged) {
      rebuildQR(limit);
    }
    break;
  case Filter::QR3:
    // QR3: the QR is updated, not rebuilt; the QR2 criterion is evaluated on R
    // (|R_ii| = orthogonal part of column i w.r.t. the newer columns 0..i-1,
    // ||R(0:i,i)|| = its norm), and a flagged column is removed by Givens rotations.
    // A full QR2 rebuild only happens when the preconditioner weights changed.
    if (weightsChanged) {
      rebuildQR(limit);
    } else {
      int i = 1;
      while (i < _qr.cols()) {
        if (std::abs(_qr.matrixR()(i, i)) < limit * _qr.columnNorm(i)) {
          removeColumn(i, _statistics.deletedColumns);
          ++_statistics.totalDeletedColumns;
        } else {
          ++i;
        }
      }
    }
    break;
  case Filter::QR1:
  case Filter::QR1Absolute: {
    if (weightsChanged) {
      rebuildQR(0.0);
    }
    bool again = true;
    while (again && _qr.cols() > 1) {
      again = false;
      const double factor = _settings.filter == Filter::QR1 ? _qr.matrixR().norm() : 1.0;
      for (int i = 0; i < _qr.cols(); ++i) {
        if (std::abs(_qr.matrixR()(i, i)) < limit * factor) {
          removeColumn(i, _statistics.deletedColumns);
          ++_statistics.totalDeletedColumns;
          again = true;
          break;
        }
      }
    }
    break;
  }
  case Filter::None:
    if (weightsChanged) {
      rebuildQR(0.0);
    }
    break;
  }
  if (_columns.cols() < before) {
    COUPLET_DEBUG(_log, "filter removed " << before - _columns.cols() << " column(s)");
  }
}

void BaseQNAcceleration::dropOldWindows()
{
  // Keep the columns of the last timeWindowsReused completed windows.
  const int oldestKept = _window - _settings.timeWindowsReused;
  while (_columns.cols() > 0 && _columns.window(_columns.cols() - 1) < oldestKept) {
    removeColumn(_columns.cols() - 1, _statistics.droppedColumns);
    ++_statistics.totalDroppedColumns;
  }
}

void BaseQNAcceleration::dropByMaxUsedIterations()
{
  while (_columns.cols() > _settings.maxUsedIterations) {
    removeColumn(_columns.cols() - 1, _statistics.droppedColumns);
    ++_statistics.totalDroppedColumns;
  }
}

void BaseQNAcceleration::windowConverged()
{
  onWindowConverged();
  _preconditioner.windowConverged();
  ++_window;
  _statistics.deletedColumns = 0;
  _statistics.droppedColumns = 0;
  dropOldWindows();
  _statistics.columns = _columns.cols();
  onColumnsRetained();
  _firstIteration = true;
}

Statistics BaseQNAcceleration::statistics() const { return _statistics; }

namespace {
constexpr std::uint32_t historyTag = 0x514e4831; // "QNH1"
}

void BaseQNAcceleration::writeHistory(com::ByteWriter &out) const
{
  COUPLET_CHECK(_firstIteration, "the quasi-Newton history can only be written between two time windows");
  const int fields = static_cast<int>(_columns.fields());
  out.writeU32(historyTag).writeU64(static_cast<std::uint64_t>(_size)).writeI32(fields).writeI32(_window);
  out.writeDoubles(_preconditioner.weights()).writeI32(_preconditioner.completedWindows());
  out.writeI32(_columns.cols());
  for (int k = 0; k < _columns.cols(); ++k) {
    out.writeI32(_columns.window(k));
    for (int f = 0; f < fields; ++f) {
      out.writeDoubles(_columns.column(f, k).data(), static_cast<std::size_t>(_size));
    }
  }
}

void BaseQNAcceleration::readHistory(com::ByteReader &in)
{
  COUPLET_CHECK(in.readU32() == historyTag, "the coupling state holds no quasi-Newton history, but this run "
                "uses a quasi-Newton acceleration; restart with the configuration of the earlier run, or delete "
                "the coupling state file to restart without the history");
  const auto size = static_cast<Eigen::Index>(in.readU64());
  const int fields = in.readI32();
  COUPLET_CHECK(size == _size && fields == _columns.fields(),
                "the coupling state's quasi-Newton history is for " << size << " values and " << fields
                << " column fields, this run's acceleration has " << _size << " and " << _columns.fields()
                << " (other meshes, data or acceleration type); delete the coupling state file to restart without it");
  _window = in.readI32();
  std::vector<double> weights = in.readDoubles();
  const int completed = in.readI32();
  COUPLET_CHECK(weights.size() == _preconditioner.weights().size(),
                "the coupling state's preconditioner has " << weights.size() << " weights, this run's "
                << _preconditioner.weights().size() << "; delete the coupling state file to restart without it");
  _preconditioner.restore(std::move(weights), completed);
  const int cols = in.readI32();
  COUPLET_CHECK(cols >= 0, "malformed coupling state: " << cols << " columns");
  std::vector<int> windows(static_cast<std::size_t>(cols));
  std::vector<Eigen::MatrixXd> data(static_cast<std::size_t>(fields), Eigen::MatrixXd(_size, cols));
  for (int k = 0; k < cols; ++k) {
    windows[static_cast<std::size_t>(k)] = in.readI32();
    for (int f = 0; f < fields; ++f) {
      in.readDoublesInto(data[static_cast<std::size_t>(f)].col(k).data(), static_cast<std::size_t>(_size));
    }
  }
  _columns.clear();
  for (int k = cols - 1; k >= 0; --k) { // oldest first: insertFront() leaves the newest in front
    _columns.insertFront(windows[static_cast<std::size_t>(k)]);
    for (int f = 0; f < fields; ++f) {
      _columns.column(f, 0) = data[static_cast<std::size_t>(f)].col(k);
    }
  }
  rebuildQR(0.0); // the columns passed the filter in the earlier run
  // This run may keep fewer (max-used-iterations, time-windows-reused changed between the parts).
  dropOldWindows();
  dropByMaxUsedIterations();
  _firstIteration = true;
  _statistics = Statistics{};
  _statistics.columns = _columns.cols();
  onColumnsRetained();
}

void BaseQNAcceleration::leastSquaresCoefficients(const Eigen::VectorXd &residual, Eigen::VectorXd &alpha)
{
  if (_qr.projectionValid()) {
    // computed with the inserted column and kept through the filter deletions
    _qtr = -_qr.projection();
  } else {
    _scaled = residual;
    _preconditioner.apply(_scaled);
    _qr.applyQTranspose(_scaled, _qtr);
    _qtr = -_qtr;
  }
  _qr.solveR(_qtr, alpha);
}

} // namespace couplet::acceleration

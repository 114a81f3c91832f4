// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// What IQN-ILS and IQN-IMVJ share (Degroote et al. 2009; Lindner et al. 2015; preCICE
/// BaseQNAcceleration): residuals r = x~ - x, the difference columns V (of r) and W (of
/// x~), newest first, the updated QR factorisation of the preconditioned P V, the QR
/// filters, dropping of columns by max-used-iterations and time-windows-reused, and
/// the first-iteration relaxation. Subclasses only compute the quasi-Newton update.
#include "acceleration/Acceleration.hpp"
#include "acceleration/BlockPreconditioner.hpp"
#include "acceleration/ColumnStore.hpp"
#include "acceleration/QRFactorization.hpp"
#include "util/Logger.hpp"

namespace couplet::acceleration {

class BaseQNAcceleration : public Acceleration {
public:
  /// @param extraFields column fields beyond V and W that subclasses keep in the store
  /// @pre settings validated by createAcceleration()
  BaseQNAcceleration(const Settings &settings, std::vector<Block> blocks, int extraFields,
                     const char *loggerName);

  /// Copies xTilde and calls accelerateInPlace().
  Eigen::VectorXd accelerate(const Eigen::VectorXd &x, const Eigen::VectorXd &xTilde) final;
  /// One iteration without n-sized allocations after the first call.
  void accelerateInPlace(const Eigen::VectorXd &x, Eigen::VectorXd &values) final;
  void windowConverged() final;
  Statistics statistics() const override;
  /// The columns kept for the next windows (all fields, with their windows), the window
  /// count and the preconditioner's state; readHistory() rebuilds the QR from them.
  void writeHistory(com::ByteWriter &out) const override;
  void readHistory(com::ByteReader &in) override;

protected:
  static constexpr int fieldV = 0;
  static constexpr int fieldW = 1;
  static constexpr int firstExtraField = 2;

  /// Called every iteration with the residual before the new column is inserted.
  virtual void prepareIteration(const Eigen::VectorXd & /*residual*/) {}
  /// Fill the extra fields of the newly inserted column 0.
  virtual void fillNewColumn() {}
  /// True if a quasi-Newton step is possible (else the iteration is relaxed).
  virtual bool hasJacobianInformation() const { return _columns.cols() > 0; }
  /// The quasi-Newton update: adds it to values, which hold x~ on entry, so that they
  /// hold the next input on return.
  /// @param residual the current (unscaled) residual
  virtual void addUpdate(const Eigen::VectorXd &residual, Eigen::VectorXd &values) = 0;
  /// The window converged; columns are still those of the last iteration.
  virtual void onWindowConverged() {}
  /// After the window change, when old columns have been dropped.
  virtual void onColumnsRetained() {}
  /// Index of the current time window (0 for the first).
  int currentWindow() const { return _window; }

  /// alpha = argmin || P V alpha + P r || = -R^{-1} Q^T P r. Q^T P r is taken from the
  /// QR update of this iteration when it was computed there.
  /// @pre residual is the residual of the current iteration
  void leastSquaresCoefficients(const Eigen::VectorXd &residual, Eigen::VectorXd &alpha);

  Eigen::Index size() const { return _size; }
  const Settings &settings() const { return _settings; }
  ColumnStore &columns() { return _columns; }
  const ColumnStore &columns() const { return _columns; }
  const QRFactorization &qr() const { return _qr; }
  const BlockPreconditioner &preconditioner() const { return _preconditioner; }
  util::Logger _log;

private:
  /// V_0 = r - r_old, W_0 = x~ - x~_old and x~_old = x~ in one pass over the data,
  /// with P V_0 into _scaled and P r into _scaledResidual if scale is set.
  void formNewColumn(const Eigen::VectorXd &xTilde, bool scale);
  void rebuildQR(double qr2Limit);
  void applyFilter(bool weightsChanged, bool inserted);
  void removeColumn(int k, int &counter);
  void dropByMaxUsedIterations();
  /// Drops the columns of windows older than the last timeWindowsReused completed ones.
  void dropOldWindows();

  Settings _settings;
  Eigen::Index _size;
  BlockPreconditioner _preconditioner;
  ColumnStore _columns;
  QRFactorization _qr;
  bool _firstIteration = true;
  int _window = 0;
  /// n-sized work vectors, allocated in the first call and reused (swapped, never freed)
  Eigen::VectorXd _residual, _oldResidual, _oldXTilde, _scaled, _scaledResidual;
  Eigen::VectorXd _qtr;  ///< Q^T P r, length cols()
  Statistics _statistics;
};

} // namespace couplet::acceleration

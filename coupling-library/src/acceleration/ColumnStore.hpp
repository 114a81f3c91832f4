// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// The secant columns of a quasi-Newton method (V, W and, for IQN-IMVJ, J_prev V),
/// newest first. Columns live in preallocated n x capacity matrices and are addressed
/// through a slot table, so inserting in front or deleting any column moves no n-sized
/// data, and products M * alpha are one GEMV over contiguous storage.
#include <Eigen/Dense>

#include <vector>

namespace couplet::acceleration {

class ColumnStore final {
public:
  /// @param rows   n, the length of each column
  /// @param fields how many matrices share the column order (V, W, ...)
  ColumnStore(Eigen::Index rows, int fields);

  int cols() const { return static_cast<int>(_slot.size()); }
  Eigen::Index rows() const { return _rows; }
  int fields() const { return static_cast<int>(_data.size()); }

  /// Makes room for a new column 0 (all fields); the caller fills it through column().
  /// @param window the time window the column belongs to
  void insertFront(int window);

  /// Removes logical column k from all fields. @pre 0 <= k < cols()
  void remove(int k);

  /// Removes all columns.
  void clear();

  Eigen::Ref<Eigen::VectorXd> column(int field, int k) { return _data[field].col(_slot[k]); }
  Eigen::Ref<const Eigen::VectorXd> column(int field, int k) const { return _data[field].col(_slot[k]); }

  int window(int k) const { return _window[k]; }

  /// result += factor * M_field * alpha (alpha in logical order, length cols()),
  /// in one row-blocked pass over the columns.
  void multiplyAdd(int field, const Eigen::VectorXd &alpha, Eigen::VectorXd &result, double factor = 1.0) const;

  /// The columns of one field as a dense n x cols() matrix, newest first (copies).
  Eigen::MatrixXd dense(int field) const;

private:
  void scatter(const Eigen::VectorXd &alpha) const;

  Eigen::Index _rows;
  std::vector<Eigen::MatrixXd> _data;
  std::vector<int> _slot;       ///< logical -> physical column
  std::vector<int> _window;     ///< logical -> time window
  std::vector<int> _freeSlots;
  int _usedSlots = 0;
  mutable Eigen::VectorXd _physical;
};

} // namespace couplet::acceleration

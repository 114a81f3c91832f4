// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// Fixed-width text tables in the layout of preCICE's log files (iterations,
/// convergence, watch points), so existing plotting scripts read them.
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace couplet::util {

class TableWriter {
public:
  enum class Kind { Int, Double };
  struct Column {
    std::string name;
    Kind kind;
  };

  /// Creates (truncates) `path` and writes the header line. Throws couplet::Error if
  /// the file cannot be written.
  ///
  /// With `keepBefore` (a restarted run), an existing file with the same header keeps
  /// its rows whose first column is below `keepBefore` and the new rows follow them;
  /// the later rows, which the restarted run writes again, are dropped. A file with
  /// another header, or none, starts afresh.
  TableWriter(const std::string &path, std::vector<Column> columns, std::optional<double> keepBefore = std::nullopt);

  /// The values of the last row kept from an earlier run (empty when none was kept).
  const std::vector<double> &lastKeptRow() const { return _lastKept; }

  /// Writes one row; `values` has one entry per column (ints are written without decimals).
  void writeRow(const std::vector<double> &values);

  const std::string &path() const { return _path; }

private:
  std::string _path;
  std::vector<Column> _columns;
  std::vector<double> _lastKept;
  std::ofstream _out;
};

} // namespace couplet::util

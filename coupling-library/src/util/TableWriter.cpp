// SPDX-License-Identifier: LGPL-3.0-or-later
#include "util/TableWriter.hpp"

#include "util/Check.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace couplet::util {

namespace {

/// The rows of an earlier run's table at `path` to keep: those whose first value lies
/// below `keepBefore`, if the file has the header `header`.
std::vector<std::string> rowsToKeep(const std::string &path, const std::string &header, double keepBefore,
                                    std::vector<double> &lastKept) {
  std::vector<std::string> kept;
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || line != header) return kept;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> values;
    double v;
    while (fields >> v) values.push_back(v);
    if (values.empty() || !(values.front() < keepBefore)) break;  // rows are in time order
    kept.push_back(line);
    lastKept = std::move(values);
  }
  return kept;
}

} // namespace

TableWriter::TableWriter(const std::string &path, std::vector<Column> columns, std::optional<double> keepBefore)
    : _path(path), _columns(std::move(columns)) {
  std::string header;
  for (const auto &c : _columns) header += "  " + c.name;
  std::vector<std::string> kept;
  if (keepBefore) kept = rowsToKeep(path, header, *keepBefore, _lastKept);
  _out.open(path, std::ios::trunc);
  COUPLET_CHECK(_out.good(), "cannot write the log file '" << path
                             << "'; check that the working directory is writable");
  _out << header << "\n";
  for (const auto &row : kept) _out << row << "\n";
  _out.flush();
}

void TableWriter::writeRow(const std::vector<double> &values) {
  COUPLET_ASSERT(values.size() == _columns.size());
  char buffer[64];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (_columns[i].kind == Kind::Int)
      std::snprintf(buffer, sizeof buffer, "  %6lld", static_cast<long long>(std::llround(values[i])));
    else
      std::snprintf(buffer, sizeof buffer, "  %15.8e", values[i]);
    _out << buffer;
  }
  _out << "\n";
  _out.flush();
}

} // namespace couplet::util

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "coupling/IterationLogs.hpp"

namespace couplet::coupling {

using util::TableWriter;

IterationLogs::IterationLogs(const std::string &directory, const std::string &participant,
                             const std::vector<const ConvergenceMeasure *> &measures, bool withAcceleration,
                             int firstWindow)
    : _measures(measures), _withAcceleration(withAcceleration) {
  std::optional<double> keepBefore;
  if (firstWindow > 1) keepBefore = firstWindow - 0.5;
  const std::string prefix = directory + "/couplet-" + participant;
  std::vector<TableWriter::Column> columns{{"TimeWindow", TableWriter::Kind::Int},
                                           {"TotalIterations", TableWriter::Kind::Int},
                                           {"Iterations", TableWriter::Kind::Int},
                                           {"Convergence", TableWriter::Kind::Int}};
  if (withAcceleration) {
    columns.push_back({"QNColumns", TableWriter::Kind::Int});
    columns.push_back({"DeletedQNColumns", TableWriter::Kind::Int});
    columns.push_back({"DroppedQNColumns", TableWriter::Kind::Int});
  }
  _iterations = std::make_unique<TableWriter>(prefix + "-iterations.log", columns, keepBefore);
  if (!measures.empty()) {
    std::vector<TableWriter::Column> conv{{"TimeWindow", TableWriter::Kind::Int},
                                          {"Iteration", TableWriter::Kind::Int}};
    for (const auto *m : measures) conv.push_back({m->logHeader(), TableWriter::Kind::Double});
    _convergence = std::make_unique<TableWriter>(prefix + "-convergence.log", conv, keepBefore);
  }
}

int IterationLogs::totalIterationsBefore() const {
  const std::vector<double> &last = _iterations->lastKeptRow();
  return last.size() > 1 ? static_cast<int>(last[1]) : 0;
}

void IterationLogs::writeIteration(int window, int iteration) {
  if (!_convergence) return;
  std::vector<double> row{double(window), double(iteration)};
  for (const auto *m : _measures) row.push_back(m->logValue());
  _convergence->writeRow(row);
}

void IterationLogs::writeWindow(int window, int totalIterations, int iterations, bool converged,
                                const acceleration::Statistics &statistics) {
  std::vector<double> row{double(window), double(totalIterations), double(iterations), converged ? 1.0 : 0.0};
  if (_withAcceleration) {
    row.push_back(statistics.columns);
    row.push_back(statistics.deletedColumns);
    row.push_back(statistics.droppedColumns);
  }
  _iterations->writeRow(row);
}

} // namespace couplet::coupling

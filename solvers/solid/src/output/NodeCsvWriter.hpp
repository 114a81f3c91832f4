// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "fe/DofMap.hpp"
#include "output/NodalVariable.hpp"

#include <Eigen/Core>

#include <fstream>
#include <string>
#include <vector>

namespace couplet::solid::output {

/// One CSV file of a *NODE PRINT request and variable: a header line, then one row per
/// node of the set per output time, in set order, 12 significant digits:
///
///   U   JOB.<NSET>.csv     time,node,ux,uy,uz
///   RF  JOB.<NSET>.rf.csv  time,node,rfx,rfy,rfz
///   V   JOB.<NSET>.v.csv   time,node,vx,vy,vz
///
/// Rows are flushed after each output time (a killed run leaves whole rows).
class NodeCsvWriter final {
public:
  /// Creates (truncates) @p path and writes the header of @p variable; with @p append
  /// (a restarted job) adds rows to the existing file instead.
  /// @throws SolidError when the file cannot be written.
  NodeCsvWriter(std::string path, NodalVariable variable, bool append = false);

  /// "JOB.TIP.csv", "JOB.TIP.rf.csv", "JOB.TIP.v.csv" for @p job "JOB" and set "TIP".
  static std::string fileName(const std::string &job, const std::string &setName,
                              NodalVariable variable);
  /// "time,node,ux,uy,uz", "time,node,rfx,rfy,rfz", "time,node,vx,vy,vz".
  static std::string header(NodalVariable variable);

  const std::string &path() const { return _path; }

  /// @param values a nodal vector in DofMap order
  void write(double time, const std::vector<int> &nodeIds, const fe::DofMap &dofs,
             const Eigen::VectorXd &values);

private:
  std::string _path;
  std::ofstream _out;
};

} // namespace couplet::solid::output

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/NodeCsvWriter.hpp"

#include "common/IoError.hpp"
#include "util/SolidError.hpp"

#include <utility>

namespace couplet::solid::output {

NodeCsvWriter::NodeCsvWriter(std::string path, NodalVariable variable, bool append)
    : _path(std::move(path)), _out(_path, append ? std::ios::binary | std::ios::app : std::ios::binary)
{
  if (!_out) {
    throw SolidError(common::cannotWriteMessage(_path));
  }
  _out.precision(12);
  if (!append) {
    _out << header(variable) << "\n";
  }
}

std::string NodeCsvWriter::fileName(const std::string &job, const std::string &setName,
                                    NodalVariable variable)
{
  switch (variable) {
  case NodalVariable::U: return job + "." + setName + ".csv";
  case NodalVariable::V: return job + "." + setName + ".v.csv";
  case NodalVariable::RF: return job + "." + setName + ".rf.csv";
  }
  return job + "." + setName + ".csv";
}

std::string NodeCsvWriter::header(NodalVariable variable)
{
  switch (variable) {
  case NodalVariable::U: return "time,node,ux,uy,uz";
  case NodalVariable::V: return "time,node,vx,vy,vz";
  case NodalVariable::RF: return "time,node,rfx,rfy,rfz";
  }
  return "time,node,x,y,z";
}

void NodeCsvWriter::write(double time, const std::vector<int> &nodeIds, const fe::DofMap &dofs,
                          const Eigen::VectorXd &values)
{
  for (int node : nodeIds) {
    _out << time << "," << node;
    for (int c = 0; c < 3; ++c) {
      _out << "," << values(dofs.dofOfNode(node, c));
    }
    _out << "\n";
  }
  _out.flush();
  if (!_out) {
    throw SolidError("writing '" + _path + "' failed: check the free disk space");
  }
}

} // namespace couplet::solid::output

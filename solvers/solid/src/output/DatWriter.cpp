// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/DatWriter.hpp"

#include "common/IoError.hpp"
#include "output/FortranFormat.hpp"
#include "util/SolidError.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace couplet::solid::output {

DatWriter::DatWriter(std::string path, bool append)
    : _path(std::move(path)), _out(_path, append ? std::ios::binary | std::ios::app : std::ios::binary)
{
  if (!_out) {
    throw SolidError(common::cannotWriteMessage(_path));
  }
}

std::string DatWriter::title(NodalVariable variable)
{
  switch (variable) {
  case NodalVariable::U: return "displacements (vx,vy,vz)";
  case NodalVariable::V: return "velocities (vx,vy,vz)";
  case NodalVariable::RF: return "forces (fx,fy,fz)";
  }
  return "?";
}

void DatWriter::nodeBlock(NodalVariable variable, const std::string &setName,
                          const std::vector<int> &nodeIds, double time, const fe::DofMap &dofs,
                          const Eigen::VectorXd &values)
{
  _out << "\n " << title(variable) << " for set " << setName << " and time "
       << FortranFormat::exponent(time, 14, 7) << "\n\n";
  char id[32];
  for (int node : nodeIds) {
    std::snprintf(id, sizeof id, "%10d", node);
    _out << id;
    for (int c = 0; c < 3; ++c) {
      _out << ' ' << FortranFormat::scaled(values(dofs.dofOfNode(node, c)), 13, 6);
    }
    _out << '\n';
  }
  flush();
}

void DatWriter::eigenvalues(const std::vector<std::pair<int, double>> &modes)
{
  _out << "\n     E I G E N V A L U E   O U T P U T\n\n"
       << " MODE NO    EIGENVALUE                       FREQUENCY   \n"
       << "                                     REAL PART            IMAGINARY PART\n"
       << "                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)\n\n";
  const double twoPi = 8.0 * std::atan(1.0);
  char number[32];
  for (const auto &[mode, eigenvalue] : modes) {
    const double omega = eigenvalue >= 0.0 ? std::sqrt(eigenvalue) : 0.0;
    const double imaginary = eigenvalue < 0.0 ? std::sqrt(-eigenvalue) : 0.0;
    std::snprintf(number, sizeof number, "%7d", mode);
    _out << number;
    for (double v : {eigenvalue, omega, omega / twoPi, imaginary}) {
      _out << ' ' << FortranFormat::exponent(v, 15, 7);
    }
    _out << '\n';
  }
  _out << '\n';
  flush();
}

void DatWriter::modeHeader(int mode)
{
  char number[32];
  std::snprintf(number, sizeof number, "%6d", mode);
  _out << "\n                    E I G E N V A L U E    N U M B E R" << number << "\n\n";
  flush();
}

void DatWriter::flush()
{
  _out.flush();
  if (!_out) {
    throw SolidError("writing '" + _path + "' failed: check the free disk space");
  }
}

} // namespace couplet::solid::output

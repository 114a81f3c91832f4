// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/FrequencyTable.hpp"

#include "common/IoError.hpp"
#include "util/SolidError.hpp"

#include <cmath>

namespace couplet::solid::output {

FrequencyTable::FrequencyTable(std::string path, bool append)
    : _path(std::move(path)), _out(_path, append ? std::ios::binary | std::ios::app : std::ios::binary)
{
  if (!_out) {
    throw SolidError(common::cannotWriteMessage(_path));
  }
  _out.precision(12);
  if (!append) {
    _out << "mode,eigenvalue,frequency_hz\n";
  }
}

double FrequencyTable::hertz(double eigenvalue)
{
  return eigenvalue > 0.0 ? std::sqrt(eigenvalue) / (8.0 * std::atan(1.0)) : 0.0;
}

void FrequencyTable::write(const std::vector<std::pair<int, double>> &modes)
{
  for (const auto &[mode, eigenvalue] : modes) {
    _out << mode << "," << eigenvalue << "," << hertz(eigenvalue) << "\n";
  }
  _out.flush();
  if (!_out) {
    throw SolidError("writing '" + _path + "' failed: check the free disk space");
  }
}

} // namespace couplet::solid::output

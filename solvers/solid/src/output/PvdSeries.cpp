// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/PvdSeries.hpp"

#include "output/AtomicFile.hpp"

namespace couplet::solid::output {

void PvdSeries::add(double time, const std::string &file)
{
  _entries.emplace_back(time, file);
  AtomicFile pvd(_path);
  std::ofstream &out = pvd.stream();
  out.precision(15); // round-trips any decimal time written with <= 15 digits
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
      << "  <Collection>\n";
  for (const auto &[t, f] : _entries) {
    out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  pvd.commit();
}

} // namespace couplet::solid::output

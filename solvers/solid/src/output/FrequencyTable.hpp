// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace couplet::solid::output {

/// JOB.frequencies.csv: the eigenvalues of the *FREQUENCY steps of a job, header
/// `mode,eigenvalue,frequency_hz`, one row per mode (rows of later *FREQUENCY steps are
/// appended), frequency_hz = sqrt(eigenvalue) / (2 pi), 0 for a negative eigenvalue (as
/// the real part in ccx's table). 12 significant digits.
class FrequencyTable final {
public:
  /// Creates (truncates) @p path and writes the header; with @p append (a restarted job)
  /// adds rows to the existing file instead. @throws SolidError when it cannot.
  explicit FrequencyTable(std::string path, bool append = false);

  const std::string &path() const { return _path; }

  /// Appends (mode number, eigenvalue omega^2) rows.
  void write(const std::vector<std::pair<int, double>> &modes);

  /// sqrt(eigenvalue) / (2 pi); 0 for eigenvalue < 0.
  static double hertz(double eigenvalue);

private:
  std::string _path;
  std::ofstream _out;
};

} // namespace couplet::solid::output

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "fe/DofMap.hpp"
#include "output/NodalVariable.hpp"

#include <Eigen/Core>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace couplet::solid::output {

/// JOB.dat in the layout of CalculiX 2.20, so that tools reading ccx's .dat read ours and a
/// diff against ccx shows only the numbers.
///
/// *NODE PRINT block (one per node set, variable and output time), e.g.
///
///     (blank line)
///      displacements (vx,vy,vz) for set TIP and time  0.1000000E+01
///     (blank line)
///            273  9.866240E-18 -1.919521E-03  4.325150E-15
///
/// rows as Fortran (i10,1p,3(1x,e13.6)), the time as e14.7; "forces (fx,fy,fz)" for RF and
/// "velocities (vx,vy,vz)" for V. Nodes in the order of the *NSET.
///
/// *FREQUENCY: the eigenvalue table ("E I G E N V A L U E   O U T P U T", rows
/// (i7,4(1x,e15.7)): mode, eigenvalue, omega in rad/time, f in cycles/time, imaginary part)
/// and before each mode's print blocks the line "E I G E N V A L U E    N U M B E R     k".
/// ccx's participation factors and effective modal masses, which follow its table, are not
/// written.
///
/// Every block is flushed as written, so a killed run leaves the blocks of the frames it
/// finished.
class DatWriter final {
public:
  /// Creates (truncates) @p path; with @p append (a restarted job) adds to the existing
  /// file instead. @throws SolidError when it cannot be written.
  explicit DatWriter(std::string path, bool append = false);

  const std::string &path() const { return _path; }

  /// @param nodeIds the nodes of the set, in set order
  /// @param values a nodal vector in DofMap order (3 * node index + component)
  void nodeBlock(NodalVariable variable, const std::string &setName,
                 const std::vector<int> &nodeIds, double time, const fe::DofMap &dofs,
                 const Eigen::VectorXd &values);

  /// The eigenvalue table of a *FREQUENCY step: (mode number, eigenvalue omega^2). A
  /// negative eigenvalue (an unstable or rigid-body mode) is written with real parts 0 and
  /// imaginary part sqrt(-eigenvalue).
  void eigenvalues(const std::vector<std::pair<int, double>> &modes);

  /// The header ccx writes before the print blocks of mode @p mode.
  void modeHeader(int mode);

  /// The title of a node block: "displacements (vx,vy,vz)", "forces (fx,fy,fz)",
  /// "velocities (vx,vy,vz)".
  static std::string title(NodalVariable variable);

private:
  void flush();

  std::string _path;
  std::ofstream _out;
};

} // namespace couplet::solid::output

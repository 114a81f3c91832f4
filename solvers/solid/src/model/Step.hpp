// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "util/SolidError.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace couplet::solid::model {

/// *BOUNDARY, expanded to one entry per node and degree of freedom (1..3 = x, y, z).
struct Boundary {
  int node = 0;
  int dof = 1;
  double value = 0.0; ///< prescribed displacement (blank field: 0)
  SourceLine where;
};

/// *INITIAL CONDITIONS, TYPE=VELOCITY, expanded to one entry per node: the velocity of
/// degree of freedom @c dof (1..3 = x, y, z) at the start of the analysis.
struct InitialVelocity {
  int node = 0;
  int dof = 1;
  double value = 0.0;
  SourceLine where;
};

/// *CLOAD, expanded to one entry per node.
struct ConcentratedLoad {
  int node = 0;
  int dof = 1;
  double value = 0.0;
  SourceLine where;
};

/// *DLOAD, GRAV: body acceleration magnitude * direction on the listed elements.
struct GravityLoad {
  std::vector<int> elements;
  double magnitude = 0.0;
  std::array<double, 3> direction{0.0, 0.0, 0.0}; ///< as given (ccx normalises it)
  SourceLine where;
};

/// *DLOAD, Px: uniform pressure on face x of one element (positive pushes into the element).
struct PressureLoad {
  int element = 0;
  int face = 0;
  double value = 0.0;
  SourceLine where;
};

/// The analysis procedure of a step.
enum class Procedure { Static, Dynamic, Frequency };

/// Incrementation of *STATIC / *DYNAMIC (ccx defaults: initial 1, period 1,
/// minimum min(initial, 1e-5 * period), maximum 1e30).
struct Incrementation {
  double initial = 1.0;
  double period = 1.0;
  double minimum = 1.0e-5;
  double maximum = 1.0e30;
  bool direct = false; ///< DIRECT: fixed increments, no cut-back
};

/// *FREQUENCY: the number of modes and an optional frequency range in Hz.
struct FrequencyRequest {
  int modes = 0;
  std::optional<double> lower;
  std::optional<double> upper;
};

/// *NODE FILE, *NODE PRINT or *EL FILE.
struct OutputRequest {
  enum class Kind { NodeFile, NodePrint, ElementFile };
  Kind kind = Kind::NodeFile;
  std::string nodeSet;                ///< NSET= (required for *NODE PRINT, "" = all nodes)
  int frequency = 1;                  ///< FREQUENCY=: every Nth increment (the last always)
  std::vector<std::string> variables; ///< U, V, RF (nodal) or S, E (element), upper case
  SourceLine where;
};

/// *RESTART, WRITE, FREQUENCY=N inside a *STATIC or *DYNAMIC step: the job writes its
/// restart file every N accepted increments of the step and at its last increment.
struct RestartRequest {
  int frequency = 1; ///< FREQUENCY= (ccx's default 1)
  SourceLine where;  ///< the *RESTART line
};

/// *STEP ... *END STEP. Loads and boundary conditions are those written in this step;
/// carrying them over from earlier steps (ccx: loads accumulate, outputs persist) is up
/// to the solver.
struct Step {
  bool nlgeom = false;    ///< NLGEOM or NLGEOM=YES
  int maxIncrements = 100; ///< INC= (ccx default 100)
  Procedure procedure = Procedure::Static;
  Incrementation incrementation; ///< *STATIC / *DYNAMIC
  double alpha = -0.05;          ///< *DYNAMIC, ALPHA= in [-1/3, 0] (HHT)
  FrequencyRequest frequency;    ///< *FREQUENCY
  std::vector<Boundary> boundaries;
  std::vector<ConcentratedLoad> concentratedLoads;
  std::vector<GravityLoad> gravityLoads;
  std::vector<PressureLoad> pressureLoads;
  std::vector<OutputRequest> outputs;
  std::optional<RestartRequest> restart; ///< *RESTART, WRITE (this step only)
  SourceLine where; ///< the *STEP line
};

} // namespace couplet::solid::model

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// Acceleration of the fixed-point iteration x_{k+1} = H(x_k) of one time window, on
/// plain vectors. Knows nothing of schemes, meshes or sockets (ARCHITECTURE.md).
#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace couplet::com {
class ByteReader;
class ByteWriter;
} // namespace couplet::com

namespace couplet::acceleration {

/// One coupling data field inside the concatenated iteration vector.
struct Block {
  std::string name;       ///< for messages, e.g. "Displacement@Solid-Mesh"
  Eigen::Index offset = 0;
  Eigen::Index size = 0;
  double scaling = 1.0;   ///< factor of the constant preconditioner (<data scaling="..."/>)
};

enum class Type { Constant, Aitken, IQNILS, IQNIMVJ };
enum class Filter { None, QR1, QR1Absolute, QR2, QR3 };
enum class Preconditioner { Constant, Value, Residual, ResidualSum };
enum class RestartMode { NoRestart, Zero, LeastSquares, SVD, Slide };

struct Settings {
  Type type = Type::Constant;
  double relaxation = 0.5;          ///< constant relaxation factor
  double initialRelaxation = 0.5;   ///< Aitken / IQN first-iteration relaxation
  bool enforceInitialRelaxation = false;  ///< IQN: always relax the first iteration of a window
  int maxUsedIterations = 100;      ///< IQN: columns kept in V and W
  int timeWindowsReused = 10;       ///< IQN-ILS: past windows whose columns are kept
  Filter filter = Filter::QR3;
  double filterLimit = 1e-16;
  Preconditioner preconditioner = Preconditioner::ResidualSum;
  int preconditionerFreezeAfter = -1;  ///< time windows after which weights freeze; -1 never
  /// take over new preconditioner weights only if one changes by more than a factor 10
  /// (preCICE 3.2 <preconditioner update-on-threshold="true"/>); avoids a QR rebuild
  /// (O(n m^2)) in every iteration with the residual and residual-sum preconditioners
  bool preconditionerUpdateOnThreshold = true;
  // IQN-IMVJ
  bool alwaysBuildJacobian = false;
  RestartMode restartMode = RestartMode::NoRestart;
  int restartChunkSize = 8;
  int restartReusedTimeWindows = 8;
  double restartTruncationThreshold = 1e-4;
};

/// What the iterations log reports per window (preCICE columns QNColumns,
/// DeletedQNColumns, DroppedQNColumns).
struct Statistics {
  int columns = 0;         ///< columns in V/W after the last iteration
  int deletedColumns = 0;  ///< removed by the QR filter in the current window
  int droppedColumns = 0;  ///< dropped because of max-used-iterations / time-windows-reused
  // Couplet additions
  int totalDeletedColumns = 0;  ///< since construction
  int totalDroppedColumns = 0;  ///< since construction
  int restarts = 0;             ///< IQN-IMVJ restarts (RS-0, RS-LS, RS-SVD) and slides (RS-SLIDE)
  int jacobianRank = 0;         ///< IQN-IMVJ RS-SVD: rank of the truncated SVD of J_prev
};

class Acceleration {
public:
  virtual ~Acceleration() = default;

  /// One iteration of the current time window.
  /// @param x      the input of this iteration (what the fixed-point operator was given)
  /// @param xTilde the output H(x) of this iteration
  /// @return the input for the next iteration
  /// @pre x.size() == xTilde.size() == sum of the block sizes
  virtual Eigen::VectorXd accelerate(const Eigen::VectorXd &x, const Eigen::VectorXd &xTilde) = 0;

  /// As accelerate(), in place: `values` holds xTilde on entry and the next input on exit.
  /// The subclasses of this module override it without n-sized allocations (their work
  /// vectors are allocated in the first call and reused); the coupling scheme uses it.
  /// @pre x and values are distinct vectors of the same size
  virtual void accelerateInPlace(const Eigen::VectorXd &x, Eigen::VectorXd &values);

  /// The current time window converged; the next call to accelerate() starts a new one.
  virtual void windowConverged() = 0;

  virtual Statistics statistics() const { return {}; }

  /// Couplet extension, for restarts: what the next windows build on (the quasi-Newton
  /// columns kept after windowConverged(), the preconditioner's weights). Nothing for the
  /// relaxations, which start every window afresh.
  virtual void writeHistory(com::ByteWriter & /*out*/) const {}
  /// Takes over what writeHistory() wrote, before the first window of a restarted run.
  /// @throws couplet::Error if it was written by another kind of acceleration or for
  ///         another interface size
  virtual void readHistory(com::ByteReader &in);
};

/// Builds the acceleration of the given type. Throws couplet::Error on inconsistent
/// settings (e.g. no blocks, zero-sized vector, relaxation outside (0, 1]).
std::unique_ptr<Acceleration> createAcceleration(const Settings &settings, std::vector<Block> blocks);

} // namespace couplet::acceleration

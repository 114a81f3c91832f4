// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
/// Plain, validated configuration structs: what the XML parser produces and the
/// participant facade consumes. They know no runtime object. Every struct carries the
/// file:line it came from, so later (runtime) errors can still point at the input.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace couplet::config {

struct SourceLocation {
  std::string file;
  int line = 0;
  /// "file:line" for error messages.
  std::string str() const { return file + ":" + std::to_string(line); }
};

/// <data:scalar name="..."/> or <data:vector name="..."/>.
struct DataConfig {
  std::string name;
  bool isVector = false;
  int waveformDegree = 1;  ///< attribute waveform-degree (0..3 in preCICE; Couplet: 0 or 1)
  SourceLocation where;
};

/// <mesh name="..." dimensions="2|3"> with <use-data name="..."/>.
struct MeshConfig {
  std::string name;
  int dimensions = 3;
  std::vector<std::string> useData;
  std::vector<SourceLocation> useDataWhere;  ///< where each useData entry was written (same order)
  SourceLocation where;
};

/// <receive-mesh name="..." from="..." safety-factor="..." .../>.
struct ReceiveMeshConfig {
  std::string mesh;
  std::string from;
  double safetyFactor = 0.5;
  bool directAccess = false;  ///< accepted for compatibility; rejected at validation if true
  SourceLocation where;
};

/// <read-data name="..." mesh="..."/> or <write-data .../>.
struct DataAccessConfig {
  std::string data;
  std::string mesh;
  SourceLocation where;
};

enum class MappingConstraint { Consistent, Conservative, ScaledConsistentSurface, ScaledConsistentVolume };
enum class MappingDirection { Read, Write };

enum class RbfPolynomial { Separate, On, Off };

/// <basis-function:KIND support-radius="..." shape-parameter="..."/> inside an RBF mapping.
struct BasisFunctionConfig {
  std::string kind;  ///< the tag suffix, e.g. "compact-polynomial-c6"
  std::optional<double> supportRadius;
  std::optional<double> shapeParameter;
  SourceLocation where;
};

/// <mapping:METHOD direction="read|write" from="..." to="..." constraint="..."/>, with the
/// RBF settings where the method has them (defaults otherwise).
struct MappingConfig {
  std::string method;  ///< the tag suffix, e.g. "nearest-neighbor"
  MappingDirection direction = MappingDirection::Read;
  std::string from;
  std::string to;
  MappingConstraint constraint = MappingConstraint::Consistent;
  std::optional<BasisFunctionConfig> basis;
  RbfPolynomial polynomial = RbfPolynomial::Separate;
  std::array<bool, 3> deadAxes{};
  int verticesPerCluster = 50;
  double relativeOverlap = 0.15;
  bool projectToInput = true;
  SourceLocation where;

  bool isRbf() const { return method.rfind("rbf", 0) == 0; }
};

/// <watch-point name="..." mesh="..." coordinate="x;y[;z]"/>.
struct WatchPointConfig {
  std::string name;
  std::string mesh;
  std::vector<double> coordinate;
  SourceLocation where;
};

/// <export:vtu directory="..." every-n-time-windows="1" every-iteration="false"/>.
struct ExportConfig {
  std::string type = "vtu";
  std::string directory = ".";
  int everyNTimeWindows = 1;
  bool everyIteration = false;
  SourceLocation where;
};

struct ParticipantConfig {
  std::string name;
  std::vector<std::string> provideMeshes;
  std::vector<SourceLocation> provideMeshesWhere;  ///< where each provideMeshes entry was written (same order)
  std::vector<ReceiveMeshConfig> receiveMeshes;
  std::vector<DataAccessConfig> readData;
  std::vector<DataAccessConfig> writeData;
  std::vector<MappingConfig> mappings;
  std::vector<WatchPointConfig> watchPoints;
  std::vector<ExportConfig> exports;
  SourceLocation where;
};

/// <m2n:sockets acceptor="..." connector="..." port="0" exchange-directory="."
///              network="lo"/>; Couplet adds timeout (seconds to wait for the peer).
struct M2NConfig {
  std::string type = "sockets";
  std::string acceptor;
  std::string connector;
  int port = 0;  ///< 0: any free port
  std::string exchangeDirectory = ".";
  std::string network = "lo";
  double timeout = 300.0;  ///< Couplet extension: seconds to wait for the peer to connect
  SourceLocation where;
};

/// <exchange data="..." mesh="..." from="..." to="..." initialize="false" substeps="true"/>.
struct ExchangeConfig {
  std::string data;
  std::string mesh;
  std::string from;
  std::string to;
  bool initialize = false;
  bool substeps = true;
  SourceLocation where;
};

enum class MeasureKind { Absolute, Relative, ResidualRelative, AbsoluteOrRelative };

/// <relative-convergence-measure data="..." mesh="..." limit="..." strict="false"
///  suffices="false"/> and its siblings.
struct ConvergenceMeasureConfig {
  MeasureKind kind = MeasureKind::Relative;
  std::string data;
  std::string mesh;
  double limit = 0.0;     ///< absolute, relative and residual-relative measures
  double absLimit = 0.0;  ///< absolute-or-relative: abs-limit
  double relLimit = 0.0;  ///< absolute-or-relative: rel-limit
  bool strict = false;
  bool suffices = false;
  SourceLocation where;
};

/// <data name="..." mesh="..." scaling="1"/> inside an acceleration.
struct AccelerationDataConfig {
  std::string data;
  std::string mesh;
  double scaling = 1.0;  ///< used by the constant preconditioner
  SourceLocation where;
};

enum class AccelerationType { Constant, Aitken, IQNILS, IQNIMVJ };
enum class FilterType { None, QR1, QR1Absolute, QR2, QR3 };
enum class PreconditionerType { Constant, Value, Residual, ResidualSum };
enum class IMVJRestartType { NoRestart, Zero, LeastSquares, SVD, Slide };

struct AccelerationConfig {
  AccelerationType type = AccelerationType::Constant;
  std::vector<AccelerationDataConfig> data;
  double relaxation = 0.5;         ///< constant: <relaxation value="..."/>
  double initialRelaxation = 0.5;  ///< aitken/IQN: <initial-relaxation value="..."/>
  bool enforceInitialRelaxation = false;
  int maxUsedIterations = 0;   ///< IQN: <max-used-iterations value="..."/>
  int timeWindowsReused = 0;   ///< IQN: <time-windows-reused value="..."/>
  FilterType filter = FilterType::QR3;
  double filterLimit = 1e-16;
  PreconditionerType preconditioner = PreconditionerType::ResidualSum;
  int preconditionerFreezeAfter = -1;  ///< -1: never freeze
  bool preconditionerUpdateOnThreshold = true;  ///< <preconditioner update-on-threshold="true"/>
  // IQN-IMVJ only
  bool alwaysBuildJacobian = false;
  IMVJRestartType restartType = IMVJRestartType::NoRestart;
  int restartChunkSize = 8;
  int restartReusedTimeWindows = 8;
  double restartTruncationThreshold = 1e-4;
  SourceLocation where;
};

enum class CouplingSchemeType { SerialExplicit, ParallelExplicit, SerialImplicit, ParallelImplicit };
enum class TimeWindowMethod { Fixed, FirstParticipant };

struct CouplingSchemeConfig {
  CouplingSchemeType type = CouplingSchemeType::SerialExplicit;
  std::string first;
  std::string second;
  SourceLocation participantsWhere;  ///< the <participants> tag
  std::optional<double> timeWindowSize;
  SourceLocation timeWindowSizeWhere;  ///< the <time-window-size> tag  ///< unset only with method first-participant
  TimeWindowMethod timeWindowMethod = TimeWindowMethod::Fixed;
  std::optional<double> maxTime;
  std::optional<int> maxTimeWindows;
  std::vector<ExchangeConfig> exchanges;
  int minIterations = 1;
  int maxIterations = 100;
  int extrapolationOrder = 0;  ///< <extrapolation-order value=".."/> (Couplet extension)
  SourceLocation extrapolationWhere;
  std::vector<ConvergenceMeasureConfig> measures;
  std::optional<AccelerationConfig> acceleration;
  bool isImplicit() const {
    return type == CouplingSchemeType::SerialImplicit || type == CouplingSchemeType::ParallelImplicit;
  }
  bool isSerial() const {
    return type == CouplingSchemeType::SerialExplicit || type == CouplingSchemeType::SerialImplicit;
  }
  SourceLocation where;
};

/// The whole <precice-configuration>.
struct Configuration {
  std::string file;  ///< the path it was read from
  std::string hash;  ///< hex digest of the file contents; peers must agree on it
  std::vector<DataConfig> data;
  std::vector<MeshConfig> meshes;
  std::vector<ParticipantConfig> participants;
  std::vector<M2NConfig> m2ns;
  std::vector<CouplingSchemeConfig> couplingSchemes;

  const DataConfig *findData(const std::string &name) const;
  const MeshConfig *findMesh(const std::string &name) const;
  const ParticipantConfig *findParticipant(const std::string &name) const;
  /// Names in declaration order, e.g. for did-you-mean suggestions.
  std::vector<std::string> dataNames() const;
  std::vector<std::string> meshNames() const;
  std::vector<std::string> participantNames() const;
};

} // namespace couplet::config

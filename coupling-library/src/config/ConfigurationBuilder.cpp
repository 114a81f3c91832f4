// SPDX-License-Identifier: LGPL-3.0-or-later
#include "config/ConfigurationBuilder.hpp"

#include "config/Values.hpp"

namespace couplet::config {

namespace {

// Readers of normalised attributes. An attribute can only be missing when it was
// required and absent (already reported), so a neutral value is returned then.
std::string text(const XmlElement &e, const std::string &name) {
  const std::string *value = e.attribute(name);
  return value != nullptr ? trim(*value) : std::string();
}
int integer(const XmlElement &e, const std::string &name) {
  return static_cast<int>(parseInteger(text(e, name)).value_or(0));
}
double real(const XmlElement &e, const std::string &name) { return parseReal(text(e, name)).value_or(0.0); }
bool boolean(const XmlElement &e, const std::string &name) { return parseBoolean(text(e, name)).value_or(false); }

const XmlElement *child(const XmlElement &e, const std::string &name) {
  for (const auto &c : e.children)
    if (c.name == name) return &c;
  return nullptr;
}

/// The attribute of a child tag, or the declared default when the child is absent.
std::string childValue(const XmlElement &e, const TagSpec &spec, const std::string &childName,
                       const std::string &attribute) {
  if (const XmlElement *c = child(e, childName)) return text(*c, attribute);
  const TagSpec *childSpec = spec.findChild(childName);
  const AttributeSpec *attributeSpec = childSpec != nullptr ? childSpec->findAttribute(attribute) : nullptr;
  return attributeSpec != nullptr && attributeSpec->defaultText() ? *attributeSpec->defaultText() : std::string();
}

bool startsWith(const std::string &text, const std::string &prefix) { return text.rfind(prefix, 0) == 0; }

std::optional<double> optionalReal(const XmlElement &e, const std::string &name) {
  if (!e.hasAttribute(name)) return std::nullopt;
  return parseReal(text(e, name));
}

/// Basis function, polynomial, dead axes and cluster settings of an RBF mapping tag.
void buildRbfSettings(const XmlElement &e, MappingConfig &mapping) {
  for (const auto &c : e.children) {
    if (!startsWith(c.name, "basis-function:")) continue;
    BasisFunctionConfig basis;
    basis.kind = c.name.substr(std::string("basis-function:").size());
    basis.supportRadius = optionalReal(c, "support-radius");
    basis.shapeParameter = optionalReal(c, "shape-parameter");
    basis.where = SourceLocation{mapping.where.file, c.line};
    mapping.basis = basis;
  }
  if (e.hasAttribute("polynomial")) {
    const std::string p = text(e, "polynomial");
    mapping.polynomial = p == "on" ? RbfPolynomial::On : p == "off" ? RbfPolynomial::Off : RbfPolynomial::Separate;
  }
  const char *dead[] = {"x-dead", "y-dead", "z-dead"};
  for (int axis = 0; axis < 3; ++axis) mapping.deadAxes[axis] = e.hasAttribute(dead[axis]) && boolean(e, dead[axis]);
  if (e.hasAttribute("vertices-per-cluster")) mapping.verticesPerCluster = integer(e, "vertices-per-cluster");
  if (e.hasAttribute("relative-overlap")) mapping.relativeOverlap = real(e, "relative-overlap");
  if (e.hasAttribute("project-to-input")) mapping.projectToInput = boolean(e, "project-to-input");
}

MappingConstraint constraintOf(const std::string &value) {
  if (value == "conservative") return MappingConstraint::Conservative;
  if (value == "scaled-consistent-surface") return MappingConstraint::ScaledConsistentSurface;
  if (value == "scaled-consistent-volume") return MappingConstraint::ScaledConsistentVolume;
  return MappingConstraint::Consistent;
}

FilterType filterOf(const std::string &value) {
  if (value == "QR1") return FilterType::QR1;
  if (value == "QR1-absolute") return FilterType::QR1Absolute;
  if (value == "QR2") return FilterType::QR2;
  return FilterType::QR3;
}

PreconditionerType preconditionerOf(const std::string &value) {
  if (value == "constant") return PreconditionerType::Constant;
  if (value == "value") return PreconditionerType::Value;
  if (value == "residual") return PreconditionerType::Residual;
  return PreconditionerType::ResidualSum;
}

IMVJRestartType restartOf(const std::string &value) {
  if (value == "no-restart") return IMVJRestartType::NoRestart;
  if (value == "RS-0") return IMVJRestartType::Zero;
  if (value == "RS-LS") return IMVJRestartType::LeastSquares;
  if (value == "RS-SLIDE") return IMVJRestartType::Slide;
  return IMVJRestartType::SVD;
}

CouplingSchemeType schemeTypeOf(const std::string &tagName) {
  if (tagName == "coupling-scheme:parallel-explicit") return CouplingSchemeType::ParallelExplicit;
  if (tagName == "coupling-scheme:serial-implicit") return CouplingSchemeType::SerialImplicit;
  if (tagName == "coupling-scheme:parallel-implicit") return CouplingSchemeType::ParallelImplicit;
  return CouplingSchemeType::SerialExplicit;
}

} // namespace

ConfigurationBuilder::ConfigurationBuilder(const TagSpec &root, std::string file)
    : _root(root), _file(std::move(file)) {}

Configuration ConfigurationBuilder::build(const XmlElement &tree) const {
  Configuration config;
  config.file = _file;
  for (const auto &e : tree.children) {
    if (startsWith(e.name, "data:")) {
      config.data.push_back({text(e, "name"), e.name == "data:vector", integer(e, "waveform-degree"), where(e)});
    } else if (e.name == "mesh") {
      MeshConfig mesh;
      mesh.name = text(e, "name");
      mesh.dimensions = integer(e, "dimensions");
      for (const auto &use : e.children) {
        mesh.useData.push_back(text(use, "name"));
        mesh.useDataWhere.push_back(where(use));
      }
      mesh.where = where(e);
      config.meshes.push_back(std::move(mesh));
    } else if (e.name == "participant") {
      config.participants.push_back(buildParticipant(e));
    } else if (e.name == "m2n:sockets") {
      M2NConfig m2n;
      m2n.acceptor = text(e, "acceptor");
      m2n.connector = text(e, "connector");
      m2n.port = integer(e, "port");
      m2n.exchangeDirectory = text(e, "exchange-directory");
      m2n.network = text(e, "network");
      m2n.timeout = real(e, "timeout");
      m2n.where = where(e);
      config.m2ns.push_back(std::move(m2n));
    } else if (startsWith(e.name, "coupling-scheme:")) {
      config.couplingSchemes.push_back(buildCouplingScheme(e, *_root.findChild(e.name)));
    }
  }
  return config;
}

ParticipantConfig ConfigurationBuilder::buildParticipant(const XmlElement &element) const {
  ParticipantConfig participant;
  participant.name = text(element, "name");
  participant.where = where(element);
  for (const auto &e : element.children) {
    if (e.name == "provide-mesh") {
      participant.provideMeshes.push_back(text(e, "name"));
      participant.provideMeshesWhere.push_back(where(e));
    } else if (e.name == "receive-mesh") {
      ReceiveMeshConfig receive;
      receive.mesh = text(e, "name");
      receive.from = text(e, "from");
      receive.safetyFactor = real(e, "safety-factor");
      receive.directAccess = boolean(e, "direct-access") || boolean(e, "api-access");
      receive.where = where(e);
      participant.receiveMeshes.push_back(std::move(receive));
    } else if (e.name == "read-data" || e.name == "write-data") {
      auto &list = e.name == "read-data" ? participant.readData : participant.writeData;
      list.push_back({text(e, "name"), text(e, "mesh"), where(e)});
    } else if (startsWith(e.name, "mapping:")) {
      MappingConfig mapping;
      mapping.method = e.name.substr(std::string("mapping:").size());
      mapping.direction = text(e, "direction") == "write" ? MappingDirection::Write : MappingDirection::Read;
      mapping.from = text(e, "from");
      mapping.to = text(e, "to");
      mapping.constraint = constraintOf(text(e, "constraint"));
      mapping.where = where(e);
      buildRbfSettings(e, mapping);
      participant.mappings.push_back(std::move(mapping));
    } else if (e.name == "watch-point") {
      participant.watchPoints.push_back(
          {text(e, "name"), text(e, "mesh"), parseRealList(text(e, "coordinate")).value_or(std::vector<double>{}),
           where(e)});
    } else if (startsWith(e.name, "export:")) {
      ExportConfig exportConfig;
      exportConfig.type = e.name.substr(std::string("export:").size());
      exportConfig.directory = text(e, "directory");
      exportConfig.everyNTimeWindows = integer(e, "every-n-time-windows");
      exportConfig.everyIteration = boolean(e, "every-iteration");
      exportConfig.where = where(e);
      participant.exports.push_back(std::move(exportConfig));
    }
  }
  return participant;
}

CouplingSchemeConfig ConfigurationBuilder::buildCouplingScheme(const XmlElement &element, const TagSpec &spec) const {
  CouplingSchemeConfig scheme;
  scheme.type = schemeTypeOf(element.name);
  scheme.where = where(element);
  for (const auto &e : element.children) {
    if (e.name == "participants") {
      scheme.first = text(e, "first");
      scheme.second = text(e, "second");
      scheme.participantsWhere = where(e);
    } else if (e.name == "time-window-size") {
      if (e.hasAttribute("value")) scheme.timeWindowSize = real(e, "value");
      scheme.timeWindowSizeWhere = where(e);
      scheme.timeWindowMethod =
          text(e, "method") == "first-participant" ? TimeWindowMethod::FirstParticipant : TimeWindowMethod::Fixed;
    } else if (e.name == "max-time") {
      if (e.hasAttribute("value")) scheme.maxTime = real(e, "value");
    } else if (e.name == "max-time-windows") {
      if (e.hasAttribute("value")) scheme.maxTimeWindows = integer(e, "value");
    } else if (e.name == "exchange") {
      scheme.exchanges.push_back({text(e, "data"), text(e, "mesh"), text(e, "from"), text(e, "to"),
                                  boolean(e, "initialize"), boolean(e, "substeps"), where(e)});
    } else if (e.name == "min-iterations") {
      scheme.minIterations = integer(e, "value");
    } else if (e.name == "max-iterations") {
      scheme.maxIterations = integer(e, "value");
    } else if (e.name == "extrapolation-order") {
      scheme.extrapolationOrder = integer(e, "value");
      scheme.extrapolationWhere = where(e);
    } else if (e.name.size() > 20 && e.name.compare(e.name.size() - 20, 20, "-convergence-measure") == 0) {
      ConvergenceMeasureConfig measure;
      measure.kind = e.name == "absolute-convergence-measure"            ? MeasureKind::Absolute
                     : e.name == "residual-relative-convergence-measure" ? MeasureKind::ResidualRelative
                     : e.name == "absolute-or-relative-convergence-measure" ? MeasureKind::AbsoluteOrRelative
                                                                              : MeasureKind::Relative;
      measure.data = text(e, "data");
      measure.mesh = text(e, "mesh");
      if (e.hasAttribute("limit")) measure.limit = real(e, "limit");
      if (e.hasAttribute("abs-limit")) measure.absLimit = real(e, "abs-limit");
      if (e.hasAttribute("rel-limit")) measure.relLimit = real(e, "rel-limit");
      measure.strict = boolean(e, "strict");
      measure.suffices = boolean(e, "suffices");
      measure.where = where(e);
      scheme.measures.push_back(std::move(measure));
    } else if (startsWith(e.name, "acceleration:")) {
      scheme.acceleration = buildAcceleration(e, *spec.findChild(e.name));
    }
  }
  return scheme;
}

AccelerationConfig ConfigurationBuilder::buildAcceleration(const XmlElement &element, const TagSpec &spec) const {
  AccelerationConfig acceleration;
  acceleration.where = where(element);
  const std::string type = element.name.substr(std::string("acceleration:").size());
  acceleration.type = type == "aitken"     ? AccelerationType::Aitken
                      : type == "IQN-ILS"  ? AccelerationType::IQNILS
                      : type == "IQN-IMVJ" ? AccelerationType::IQNIMVJ
                                           : AccelerationType::Constant;
  for (const auto &e : element.children)
    if (e.name == "data") acceleration.data.push_back({text(e, "name"), text(e, "mesh"), real(e, "scaling"), where(e)});

  // Every value comes from the tag if present, else from the declared default in the
  // schema: the parser, not the struct initialiser, is the source of truth.
  const auto value = [&](const std::string &childName, const std::string &attribute) {
    return childValue(element, spec, childName, attribute);
  };
  if (acceleration.type == AccelerationType::Constant) {
    acceleration.relaxation = parseReal(value("relaxation", "value")).value_or(0.0);
    return acceleration;
  }
  acceleration.initialRelaxation = parseReal(value("initial-relaxation", "value")).value_or(0.0);
  acceleration.preconditioner = preconditionerOf(value("preconditioner", "type"));
  acceleration.preconditionerFreezeAfter = static_cast<int>(parseInteger(value("preconditioner", "freeze-after")).value_or(-1));
  acceleration.preconditionerUpdateOnThreshold = parseBoolean(value("preconditioner", "update-on-threshold")).value_or(true);
  if (acceleration.type == AccelerationType::Aitken) return acceleration;

  acceleration.enforceInitialRelaxation = parseBoolean(value("initial-relaxation", "enforce")).value_or(false);
  acceleration.maxUsedIterations = static_cast<int>(parseInteger(value("max-used-iterations", "value")).value_or(0));
  acceleration.timeWindowsReused = static_cast<int>(parseInteger(value("time-windows-reused", "value")).value_or(0));
  acceleration.filter = filterOf(value("filter", "type"));
  acceleration.filterLimit = parseReal(value("filter", "limit")).value_or(0.0);
  if (acceleration.type == AccelerationType::IQNIMVJ) {
    acceleration.alwaysBuildJacobian = boolean(element, "always-build-jacobian");
    const bool restartGiven = child(element, "imvj-restart-mode") != nullptr;
    // preCICE: without the tag, IMVJ restarts with RS-SVD unless the Jacobian is always built.
    acceleration.restartType = !restartGiven && acceleration.alwaysBuildJacobian
                                   ? IMVJRestartType::NoRestart
                                   : restartOf(value("imvj-restart-mode", "type"));
    acceleration.restartChunkSize = static_cast<int>(parseInteger(value("imvj-restart-mode", "chunk-size")).value_or(0));
    acceleration.restartReusedTimeWindows =
        static_cast<int>(parseInteger(value("imvj-restart-mode", "reused-time-windows-at-restart")).value_or(0));
    acceleration.restartTruncationThreshold =
        parseReal(value("imvj-restart-mode", "truncation-threshold")).value_or(0.0);
  }
  return acceleration;
}

} // namespace couplet::config

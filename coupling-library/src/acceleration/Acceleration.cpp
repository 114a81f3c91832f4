// SPDX-License-Identifier: LGPL-3.0-or-later
#include "acceleration/Acceleration.hpp"

#include "acceleration/AitkenRelaxation.hpp"
#include "acceleration/ConstantRelaxation.hpp"
#include "acceleration/IQNILSAcceleration.hpp"
#include "acceleration/IQNIMVJAcceleration.hpp"
#include "com/ByteReader.hpp"
#include "util/Check.hpp"

namespace couplet::acceleration {

namespace {

/// Largest interface for which IQN-IMVJ may hold J_prev as an n x n matrix (800 MB).
constexpr Eigen::Index maxDenseJacobianSize = 10000;

const char *tagOf(Type type)
{
  switch (type) {
  case Type::Constant: return "<acceleration:constant>";
  case Type::Aitken: return "<acceleration:aitken>";
  case Type::IQNILS: return "<acceleration:IQN-ILS>";
  case Type::IQNIMVJ: return "<acceleration:IQN-IMVJ>";
  }
  return "<acceleration>";
}

Eigen::Index checkBlocks(const Settings &settings, const std::vector<Block> &blocks)
{
  const char *tag = tagOf(settings.type);
  COUPLET_CHECK(!blocks.empty(), tag << " has no data to accelerate; add e.g. "
                << "<data name=\"Displacement\" mesh=\"Solid-Mesh\"/> inside " << tag);
  Eigen::Index offset = 0;
  for (const Block &b : blocks) {
    COUPLET_CHECK(b.size > 0, tag << ": <data name=\"" << b.name << "\"/> has no values (0 vertices?); "
                  << "define the mesh vertices before initialize() or remove the data from " << tag);
    COUPLET_CHECK(b.offset == offset, tag << ": internal block layout of \"" << b.name << "\" starts at "
                  << b.offset << " but " << offset << " was expected (blocks must be contiguous)");
    COUPLET_CHECK(b.scaling > 0.0, tag << ": <data name=\"" << b.name << "\" scaling=\"" << b.scaling
                  << "\"/> must be positive; use e.g. scaling=\"1\"");
    offset += b.size;
  }
  return offset;
}

void checkRelaxation(double value, const char *tagName, const Settings &settings)
{
  COUPLET_CHECK(value > 0.0 && value <= 1.0, tagOf(settings.type) << ": <" << tagName << " value=\"" << value
                << "\"/> is outside (0, 1]; use e.g. <" << tagName << " value=\"0.5\"/> (0.1 for "
                << "strongly coupled problems)");
}

void checkQuasiNewton(const Settings &s, Eigen::Index n)
{
  const char *tag = tagOf(s.type);
  checkRelaxation(s.initialRelaxation, "initial-relaxation", s);
  COUPLET_CHECK(s.maxUsedIterations >= 1, tag << ": <max-used-iterations value=\"" << s.maxUsedIterations
                << "\"/> must be at least 1; use e.g. <max-used-iterations value=\"100\"/>");
  COUPLET_CHECK(s.timeWindowsReused >= 0, tag << ": <time-windows-reused value=\"" << s.timeWindowsReused
                << "\"/> must be 0 or more; use e.g. <time-windows-reused value=\"10\"/>");
  COUPLET_CHECK(s.filterLimit >= 0.0, tag << ": <filter limit=\"" << s.filterLimit
                << "\"/> must not be negative; use e.g. <filter type=\"QR3\" limit=\"1e-2\"/>");
  COUPLET_CHECK(!((s.filter == Filter::QR2 || s.filter == Filter::QR3) && s.filterLimit >= 1.0),
                tag << ": <filter limit=\"" << s.filterLimit << "\"/> of QR2/QR3 compares ||v_orth|| / ||v|| "
                << "<= 1, so every column would be removed; use e.g. <filter type=\"QR2\" limit=\"1e-2\"/>");
  COUPLET_CHECK(s.preconditionerFreezeAfter >= -1, tag << ": <preconditioner freeze-after=\""
                << s.preconditionerFreezeAfter << "\"/> must be -1 (never) or a number of time windows >= 0");
  if (s.type != Type::IQNIMVJ) {
    return;
  }
  COUPLET_CHECK(s.restartChunkSize >= 1, tag << ": <imvj-restart-mode chunk-size=\"" << s.restartChunkSize
                << "\"/> must be at least 1; use e.g. chunk-size=\"8\"");
  const bool needsReuse = s.restartMode == RestartMode::LeastSquares || s.restartMode == RestartMode::Slide;
  COUPLET_CHECK(!needsReuse || s.restartReusedTimeWindows >= 1,
                tag << ": <imvj-restart-mode reused-time-windows-at-restart=\"" << s.restartReusedTimeWindows
                << "\"/> must be at least 1 for RS-LS and RS-SLIDE; use e.g. reused-time-windows-at-restart=\"8\"");
  COUPLET_CHECK(s.restartTruncationThreshold > 0.0 && s.restartTruncationThreshold < 1.0,
                tag << ": <imvj-restart-mode truncation-threshold=\"" << s.restartTruncationThreshold
                << "\"/> is outside (0, 1); use e.g. truncation-threshold=\"0.0001\"");
  COUPLET_CHECK(!s.alwaysBuildJacobian || s.restartMode == RestartMode::NoRestart,
                tag << ": always-build-jacobian=\"true\" needs the explicit Jacobian of "
                << "<imvj-restart-mode type=\"no-restart\"/>; remove always-build-jacobian or the restart mode");
  COUPLET_CHECK(s.restartMode != RestartMode::NoRestart || n <= maxDenseJacobianSize,
                tag << " without restart stores an n x n Jacobian, but n = " << n << " values (limit "
                << maxDenseJacobianSize << "); use <imvj-restart-mode type=\"RS-SVD\" chunk-size=\"8\" "
                << "truncation-threshold=\"0.0001\"/>, whose cost is linear in n");
}

} // namespace

void Acceleration::readHistory(com::ByteReader &in)
{
  COUPLET_CHECK(in.atEnd(), "the coupling state holds the history of a quasi-Newton acceleration, but this run's "
                "acceleration is a relaxation; restart with the configuration of the earlier run, or delete the "
                "coupling state file to restart without the history");
}

void Acceleration::accelerateInPlace(const Eigen::VectorXd &x, Eigen::VectorXd &values)
{
  values = accelerate(x, values);
}

std::unique_ptr<Acceleration> createAcceleration(const Settings &settings, std::vector<Block> blocks)
{
  const Eigen::Index n = checkBlocks(settings, blocks);
  switch (settings.type) {
  case Type::Constant:
    checkRelaxation(settings.relaxation, "relaxation", settings);
    return std::make_unique<ConstantRelaxation>(settings.relaxation);
  case Type::Aitken:
    checkRelaxation(settings.initialRelaxation, "initial-relaxation", settings);
    return std::make_unique<AitkenRelaxation>(settings.initialRelaxation);
  case Type::IQNILS:
    checkQuasiNewton(settings, n);
    return std::make_unique<IQNILSAcceleration>(settings, std::move(blocks));
  case Type::IQNIMVJ:
    checkQuasiNewton(settings, n);
    return std::make_unique<IQNIMVJAcceleration>(settings, std::move(blocks));
  }
  COUPLET_THROW("unknown acceleration type " << static_cast<int>(settings.type));
}

} // namespace couplet::acceleration

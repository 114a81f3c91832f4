// SPDX-License-Identifier: LGPL-3.0-or-later
#include "restart/RestartFile.hpp"

#include "common/AtomicFile.hpp"
#include "common/BinaryReader.hpp"
#include "common/BinaryWriter.hpp"
#include "common/IoError.hpp"
#include "util/SolidError.hpp"

#include <fstream>
#include <string>

namespace couplet::solid::restart {
namespace {

constexpr char magic[9] = "CPLSRS01";
constexpr char trailer[9] = "CPLSREND";

/// The state's vectors: name, length, values.
class Writer : public common::BinaryWriter {
public:
  using common::BinaryWriter::BinaryWriter;
  void array(const std::string &name, const Eigen::VectorXd &v)
  {
    text(name);
    value(static_cast<std::uint64_t>(v.size()));
    doubles(v.data(), static_cast<std::size_t>(v.size()));
  }
};

/// Reads the vectors back, their lengths checked against the model's dofs.
class Reader : public common::BinaryReader {
public:
  Reader(std::istream &in, const std::string &path)
      : common::BinaryReader(in, path + ": not a restart file of this couplet-solid: ",
                             "; restart from a <job>.restart that couplet-solid wrote (*RESTART, WRITE in a step)")
  {
  }
  void array(const std::string &name, std::int64_t dofs, Eigen::VectorXd &v)
  {
    const std::string found = text();
    if (found != name)
      fail("expected the array '" + name + "', found '" + found + "'");
    const auto n = value<std::uint64_t>();
    if (static_cast<std::int64_t>(n) != dofs)
      fail("the array '" + name + "' has " + std::to_string(n) + " entries where the model has " +
           std::to_string(dofs) + " dofs");
    v.resize(static_cast<Eigen::Index>(n));
    doubles(v.data(), n, name);
  }
};

} // namespace

void RestartFile::write(const std::filesystem::path &path, const RestartData &d, const ModelFingerprint &model)
{
  try {
    common::AtomicFile file(path.string());
    Writer w(file.stream());
    w.tag(magic);
    w.value(model.hash);
    for (std::int64_t n : {model.nodes, model.dofs, model.elements})
      w.value(n);
    w.value(static_cast<std::uint64_t>(d.step));
    for (bool flag : {d.dynamic, d.nonlinear, d.state.hasAcceleration})
      w.value(static_cast<std::uint8_t>(flag));
    for (double t : {d.alpha, d.state.stepTime, d.state.totalTime})
      w.value(t);
    w.value(static_cast<std::int64_t>(d.state.increment));
    w.value(d.increments.next);
    w.value(static_cast<std::int64_t>(d.increments.quick));
    w.value(static_cast<std::int64_t>(d.stepIterations));
    w.array("displacement", d.state.displacement);
    w.array("velocity", d.state.velocity);
    w.array("acceleration", d.state.acceleration);
    w.array("internalForce", d.state.internalForce);
    w.array("externalForce", d.state.externalForce);
    w.array("stepStartDisplacement", d.stepStartDisplacement);
    w.value(static_cast<std::uint32_t>(d.outputs.size()));
    for (const auto &[name, bytes] : d.outputs) {
      w.text(name);
      w.value(bytes);
    }
    w.tag(trailer);
    file.commit();
  } catch (const common::IoError &e) {
    throw SolidError(e.what());
  }
}

RestartData RestartFile::read(const std::filesystem::path &path, const ModelFingerprint &model)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SolidError("cannot read the restart file '" + path.string() +
                     "': check the path (couplet-solid writes <job>.restart next to the deck when a step has "
                     "*RESTART, WRITE)");
  try {
    return read(in, path, model);
  } catch (const common::IoError &e) {
    throw SolidError(e.what());
  }
}

RestartData RestartFile::read(std::istream &in, const std::filesystem::path &path, const ModelFingerprint &model)
{
  Reader r(in, path.string());
  r.expectMagic(magic);
  ModelFingerprint written;
  written.hash = r.value<std::uint64_t>();
  written.nodes = r.value<std::int64_t>();
  written.dofs = r.value<std::int64_t>();
  written.elements = r.value<std::int64_t>();
  if (written != model)
    throw SolidError(path.string() + ": the restart file belongs to another model (" + written.describe() +
                     (written.nodes == model.nodes && written.elements == model.elements
                          ? ", other node coordinates or element connectivity"
                          : "") +
                     "; the deck has " + model.describe() +
                     "): restart with the deck (and mesh) the run was started with");
  RestartData d;
  d.step = static_cast<std::size_t>(r.value<std::uint64_t>());
  d.dynamic = r.value<std::uint8_t>() != 0;
  d.nonlinear = r.value<std::uint8_t>() != 0;
  d.state.hasAcceleration = r.value<std::uint8_t>() != 0;
  d.alpha = r.value<double>();
  d.state.stepTime = r.value<double>();
  d.state.totalTime = r.value<double>();
  d.state.increment = static_cast<int>(r.value<std::int64_t>());
  d.increments.next = r.value<double>();
  d.increments.quick = static_cast<int>(r.value<std::int64_t>());
  d.stepIterations = static_cast<int>(r.value<std::int64_t>());
  r.array("displacement", model.dofs, d.state.displacement);
  r.array("velocity", model.dofs, d.state.velocity);
  r.array("acceleration", model.dofs, d.state.acceleration);
  r.array("internalForce", model.dofs, d.state.internalForce);
  r.array("externalForce", model.dofs, d.state.externalForce);
  r.array("stepStartDisplacement", model.dofs, d.stepStartDisplacement);
  const auto outputs = r.value<std::uint32_t>();
  if (outputs > 100000)
    r.fail(std::to_string(outputs) + " output files: the file is damaged");
  for (std::uint32_t i = 0; i < outputs; ++i) {
    std::string name = r.text();
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
      r.fail("the output file name '" + name + "' is not a file name next to the deck");
    const auto bytes = r.value<std::uint64_t>();
    d.outputs.emplace_back(std::move(name), bytes);
  }
  r.expectTrailer(trailer);
  return d;
}

} // namespace couplet::solid::restart

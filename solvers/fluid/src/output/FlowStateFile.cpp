// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/FlowStateFile.hpp"

#include "common/AtomicFile.hpp"
#include "common/BinaryReader.hpp"
#include "common/BinaryWriter.hpp"
#include "common/IoError.hpp"
#include "util/FluidError.hpp"

#include <cstdint>
#include <fstream>
#include <string>

namespace couplet::fluid::output {

namespace {

constexpr char magic[9] = "CPLFST01";
constexpr char trailer[9] = "CPLFSEND";

/// What an array of the state is indexed by, to check its length against the mesh.
enum class Kind { Cells, Faces, BoundaryFaces, Points, Any };

/// The state's arrays: name, length, components, values.
class Writer : public common::BinaryWriter {
public:
  using common::BinaryWriter::BinaryWriter;
  void array(const std::string &name, const std::vector<double> &v) { raw(name, v.data(), v.size(), 1); }
  void array(const std::string &name, const std::vector<Eigen::Vector3d> &v)
  {
    raw(name, v.empty() ? nullptr : v.front().data(), v.size(), 3);
  }

private:
  void raw(const std::string &name, const double *data, std::size_t n, std::uint32_t width)
  {
    text(name);
    value(static_cast<std::uint64_t>(n));
    value(width);
    doubles(data, n * width);
  }
};

/// Reads the arrays back, their lengths checked against the mesh.
class Reader : public common::BinaryReader {
public:
  Reader(std::istream &in, const std::string &path, const mesh::MeshFingerprint &mesh)
      : common::BinaryReader(in, path + ": not a restart file of this couplet-fluid: "), _mesh(mesh)
  {
  }
  void array(const std::string &name, Kind kind, std::vector<double> &v) { raw(name, kind, 1, v); }
  void array(const std::string &name, Kind kind, std::vector<Eigen::Vector3d> &v) { raw(name, kind, 3, v); }

private:
  template <class T> void raw(const std::string &name, Kind kind, std::uint32_t width, std::vector<T> &v)
  {
    const std::string found = text();
    if (found != name)
      fail("expected the array '" + name + "', found '" + found + "'");
    const auto n = value<std::uint64_t>();
    const auto w = value<std::uint32_t>();
    if (w != width)
      fail("the array '" + name + "' has " + std::to_string(w) + " components, not " + std::to_string(width));
    const std::int64_t expected = kind == Kind::Cells           ? _mesh.cells
                                  : kind == Kind::Faces         ? _mesh.faces
                                  : kind == Kind::BoundaryFaces ? _mesh.faces - _mesh.internalFaces
                                  : kind == Kind::Points        ? _mesh.points
                                                                : -1;
    if (n != 0 && expected >= 0 && static_cast<std::int64_t>(n) != expected)
      fail("the array '" + name + "' has " + std::to_string(n) + " entries where the mesh has " +
           std::to_string(expected));
    if (expected < 0 && static_cast<std::int64_t>(n) > _mesh.points)
      fail("the array '" + name + "' has " + std::to_string(n) + " entries, more than the mesh's points");
    v.resize(n);
    doubles(reinterpret_cast<double *>(v.data()), n * width, name);
  }
  const mesh::MeshFingerprint &_mesh;
};

} // namespace

void FlowStateFile::write(const std::filesystem::path &path, const flow::FlowState &s, const mesh::MeshFingerprint &mesh)
{
  try {
    common::AtomicFile file(path.string());
    Writer w(file.stream());
    w.tag(magic);
    w.value(mesh.hash);
    for (std::int64_t n : {mesh.cells, mesh.faces, mesh.internalFaces, mesh.points})
      w.value(n);
    for (double t : {s.time, s.dt, s.dt0, s.baseTime})
      w.value(t);
    w.value(static_cast<std::int64_t>(s.timeIndex));
    w.value(static_cast<std::int64_t>(s.baseIndex));
    w.value(static_cast<std::uint8_t>(s.moving));
    w.array("u", s.u);
    w.array("uBoundary", s.uBoundary);
    w.array("u0", s.u0);
    w.array("u00", s.u00);
    w.array("p", s.p);
    w.array("pBoundary", s.pBoundary);
    w.array("phi", s.phi);
    w.array("uf", s.uf);
    w.array("uf0", s.uf0);
    w.array("uf00", s.uf00);
    w.array("points", s.points);
    w.array("points0", s.points0);
    w.array("v0", s.v0);
    w.array("v00", s.v00);
    w.array("swept", s.swept);
    w.array("swept0", s.swept0);
    w.array("meshPhi", s.meshPhi);
    w.array("cellDisplacement", s.motion.cellDisplacement);
    w.array("pointDisplacement", s.motion.pointDisplacement);
    w.value(static_cast<std::uint32_t>(s.motion.coupled.size()));
    for (const auto &[name, displacement] : s.motion.coupled) {
      w.text(name);
      w.array("coupled", displacement);
    }
    w.tag(trailer);
    file.commit();
  } catch (const common::IoError &e) {
    throw FluidError(e.what());
  }
}

flow::FlowState FlowStateFile::read(const std::filesystem::path &path, const mesh::MeshFingerprint &mesh)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw FluidError("cannot read the restart file '" + path.string() +
                     "': check the path (couplet-fluid writes it as <output directory>/<case>.restart)");
  try {
    return read(in, path, mesh);
  } catch (const common::IoError &e) {
    throw FluidError(e.what());
  }
}

flow::FlowState FlowStateFile::read(std::istream &in, const std::filesystem::path &path, const mesh::MeshFingerprint &mesh)
{
  Reader r(in, path.string(), mesh);
  r.expectMagic(magic);
  mesh::MeshFingerprint written;
  written.hash = r.value<std::uint64_t>();
  written.cells = r.value<std::int64_t>();
  written.faces = r.value<std::int64_t>();
  written.internalFaces = r.value<std::int64_t>();
  written.points = r.value<std::int64_t>();
  if (written != mesh)
    throw FluidError(path.string() + ": the restart file belongs to another mesh (" + std::to_string(written.cells) +
                     " cells, " + std::to_string(written.faces) + " faces, " + std::to_string(written.points) +
                     " points" + (written.cells == mesh.cells ? ", other points or addressing" : "") +
                     "; the case's mesh has " + std::to_string(mesh.cells) + " cells, " + std::to_string(mesh.faces) +
                     " faces, " + std::to_string(mesh.points) +
                     " points): restart with the mesh file the run was started with");
  flow::FlowState s;
  s.time = r.value<double>();
  s.dt = r.value<double>();
  s.dt0 = r.value<double>();
  s.baseTime = r.value<double>();
  s.timeIndex = static_cast<int>(r.value<std::int64_t>());
  s.baseIndex = static_cast<int>(r.value<std::int64_t>());
  s.moving = r.value<std::uint8_t>() != 0;
  r.array("u", Kind::Cells, s.u);
  r.array("uBoundary", Kind::BoundaryFaces, s.uBoundary);
  r.array("u0", Kind::Cells, s.u0);
  r.array("u00", Kind::Cells, s.u00);
  r.array("p", Kind::Cells, s.p);
  r.array("pBoundary", Kind::BoundaryFaces, s.pBoundary);
  r.array("phi", Kind::Faces, s.phi);
  r.array("uf", Kind::Faces, s.uf);
  r.array("uf0", Kind::Faces, s.uf0);
  r.array("uf00", Kind::Faces, s.uf00);
  r.array("points", Kind::Points, s.points);
  r.array("points0", Kind::Points, s.points0);
  r.array("v0", Kind::Cells, s.v0);
  r.array("v00", Kind::Cells, s.v00);
  r.array("swept", Kind::Faces, s.swept);
  r.array("swept0", Kind::Faces, s.swept0);
  r.array("meshPhi", Kind::Faces, s.meshPhi);
  r.array("cellDisplacement", Kind::Cells, s.motion.cellDisplacement);
  r.array("pointDisplacement", Kind::Points, s.motion.pointDisplacement);
  const auto coupled = r.value<std::uint32_t>();
  if (coupled > 10000)
    r.fail(std::to_string(coupled) + " coupled patches: the file is damaged");
  for (std::uint32_t i = 0; i < coupled; ++i) {
    const std::string name = r.text();
    r.array("coupled", Kind::Any, s.motion.coupled[name]);
  }
  r.expectTrailer(trailer);
  return s;
}

} // namespace couplet::fluid::output

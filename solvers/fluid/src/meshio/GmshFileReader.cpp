// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/GmshFileReader.hpp"

#include "meshio/GmshFormat22.hpp"
#include "meshio/GmshFormat41.hpp"
#include "meshio/GmshInput.hpp"

#include "util/FluidError.hpp"

#include <sstream>

namespace couplet::fluid::meshio {

namespace {

const char *const rewrite = "write it as `gmsh -3 case.geo -format msh41 -o case.msh` "
                            "(or -format msh22; add -bin for binary)";

/// The next non-blank line (section names and their ends).
std::string nextLine(GmshInput &in, const char *expected)
{
  if (!in.skipSpace())
    in.fail(std::string("the file ends where ") + expected +
            " should follow: it is truncated; write it again (" + rewrite + ")");
  return in.line();
}

void expectEnd(GmshInput &in, const std::string &section)
{
  const std::string end = "$End" + section.substr(1);
  in.skipSpace();
  const std::string where = in.where();
  const std::string found = nextLine(in, end.c_str());
  if (found != end)
    throw FluidError(where + ": expected " + end + ", found '" + found.substr(0, 40) +
                     "' (in " + section + "): the section has more or fewer entries than "
                     "its count says; the file is damaged: " + rewrite);
}

struct Header {
  int major = 0;
  bool binary = false;
};

Header readHeader(GmshInput &in)
{
  in.setSection("$MeshFormat");
  if (!in.skipSpace() || in.line() != "$MeshFormat")
    in.fail("not a Gmsh mesh: the file must start with $MeshFormat; " + std::string(rewrite));
  const std::string where = in.where();
  std::istringstream fields(in.line());
  std::string version;
  int fileType = -1, dataSize = 0;
  fields >> version >> fileType >> dataSize;
  Header h;
  if (version == "2.2")
    h.major = 2;
  else if (version == "4.1")
    h.major = 4;
  else
    throw FluidError(where + ": MSH format version '" + version +
                     "' is not read (2.2 and 4.1 are); " + rewrite);
  if (fileType != 0 && fileType != 1)
    throw FluidError(where + ": file type " + std::to_string(fileType) +
                     " must be 0 (ASCII) or 1 (binary); " + rewrite);
  h.binary = fileType == 1;
  const bool sizeOk = h.major == 2 ? dataSize == 8 : (dataSize == 8 || dataSize == 4);
  if (!sizeOk)
    throw FluidError(where + ": data size " + std::to_string(dataSize) + " is not read (" +
                     (h.major == 2 ? "8-byte doubles" : "size_t of 4 or 8 bytes") + "); " +
                     rewrite);
  if (h.binary) {
    in.setBinary(true, dataSize);
    const int one = in.rawInt();
    if (one == 0x01000000)
      in.fail("the binary file was written on a big-endian machine (its marker int reads "
              "16777216, not 1); write it as ASCII (drop -bin) or on a little-endian machine");
    if (one != 1)
      in.fail("the binary marker int reads " + std::to_string(one) +
              " instead of 1: the file is damaged or written with 4-byte ints other than "
              "Gmsh's; " + rewrite);
    in.endLine();
  }
  expectEnd(in, "$MeshFormat");
  return h;
}

} // namespace

void GmshFileReader::readPhysicalNames(GmshInput &in, GmshFile &file)
{
  const std::int64_t n = in.textInteger(); // text even in binary files
  for (std::int64_t i = 0; i < n; ++i) {
    const int dim = static_cast<int>(in.textInteger());
    const int tag = static_cast<int>(in.textInteger());
    file.physicalNames[{dim, tag}] = in.quoted();
  }
}

GmshFile GmshFileReader::read(const std::string &path)
{
  GmshInput in(path);
  const Header header = readHeader(in);
  GmshFile file;
  file.path = path;
  file.binary = header.binary;
  GmshFormat41 format41;
  bool haveNodes = false, haveElements = false;
  while (in.skipSpace()) {
    const std::string where = in.where();
    const std::string section = in.line();
    if (section.empty() || section[0] != '$')
      throw FluidError(where + ": expected a section ($Nodes, $Elements, ...), found '" +
                       section.substr(0, 40) + "'; the file is damaged: " + rewrite);
    in.setSection(section);
    if (section == "$PhysicalNames") {
      readPhysicalNames(in, file);
    } else if (section == "$Entities" && header.major == 4) {
      format41.readEntities(in);
    } else if (section == "$PartitionedEntities") {
      in.fail("partitioned meshes are not read; mesh without partitions "
              "(drop Mesh.NbPartitions or -part)");
    } else if (section == "$Nodes") {
      header.major == 2 ? GmshFormat22::readNodes(in, file) : format41.readNodes(in, file);
      haveNodes = true;
    } else if (section == "$Elements") {
      if (!haveNodes)
        in.fail("$Elements comes before $Nodes; " + std::string(rewrite));
      header.major == 2 ? GmshFormat22::readElements(in, file)
                        : format41.readElements(in, file);
      haveElements = true;
    } else {
      // $Periodic, $NodeData, $Comments, ...: not needed for the fluid mesh
      const std::string end = "$End" + section.substr(1);
      while (nextLine(in, end.c_str()) != end) {
      }
      continue;
    }
    expectEnd(in, section);
  }
  if (!haveNodes || !haveElements) {
    in.setSection("the end of the file");
    in.fail(std::string("the file has no ") + (haveNodes ? "$Elements" : "$Nodes") +
            " section: it is truncated or not a mesh; " + rewrite);
  }
  return file;
}

} // namespace couplet::fluid::meshio

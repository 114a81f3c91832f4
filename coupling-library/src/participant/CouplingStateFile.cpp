// SPDX-License-Identifier: LGPL-3.0-or-later
#include "participant/CouplingStateFile.hpp"

#include "com/ByteReader.hpp"
#include "com/ByteWriter.hpp"
#include "util/Check.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string_view>

namespace couplet::participant {

namespace {
constexpr std::string_view magic = "couplet coupling state\n";
constexpr std::uint32_t version = 1;
} // namespace

void CouplingStateFile::write(const std::string &path) const
{
  com::ByteWriter out;
  out.writeString(magic).writeU32(version).writeString(participant).writeDouble(time);
  out.writeString(std::string_view(reinterpret_cast<const char *>(state.data()), state.size()));
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    COUPLET_CHECK(file, "cannot write the coupling state " << temporary << "; check that its directory exists "
                        "and is writable");
    file.write(reinterpret_cast<const char *>(out.bytes().data()), static_cast<std::streamsize>(out.bytes().size()));
    COUPLET_CHECK(file.flush(), "writing the coupling state " << temporary << " failed (disk full?)");
  }
  COUPLET_CHECK(std::rename(temporary.c_str(), path.c_str()) == 0,
                "cannot rename the coupling state " << temporary << " to " << path);
}

CouplingStateFile CouplingStateFile::read(const std::string &path)
{
  std::ifstream file(path, std::ios::binary);
  COUPLET_CHECK(file, "cannot read the coupling state " << path << "; give a file written by "
                      "Participant::writeCouplingState()");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  com::ByteReader in(bytes, "coupling state " + path);
  COUPLET_CHECK(bytes.size() > magic.size() + 8 && in.readString() == magic,
                path << " is not a Couplet coupling state; give a file written by Participant::writeCouplingState()");
  const std::uint32_t found = in.readU32();
  COUPLET_CHECK(found == version, path << " is a coupling state of format version " << found << ", this library "
                                       "reads version " << version << "; delete it to restart without the history");
  CouplingStateFile result;
  result.participant = in.readString();
  result.time = in.readDouble();
  const std::string state = in.readString();
  in.expectEnd();
  result.state.assign(state.begin(), state.end());
  return result;
}

} // namespace couplet::participant

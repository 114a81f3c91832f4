// SPDX-License-Identifier: LGPL-3.0-or-later
#include "common/BinaryReader.hpp"

#include "common/IoError.hpp"

#include <cstdint>
#include <cstring>

namespace couplet::common {

void BinaryReader::expectMagic(const char (&magic)[9])
{
  char head[8];
  _in.read(head, 8);
  if (!_in || std::memcmp(head, magic, 8) != 0)
    fail("it does not start with " + std::string(magic));
}

void BinaryReader::expectTrailer(const char (&trailer)[9])
{
  char tail[8];
  _in.read(tail, 8);
  if (!_in || std::memcmp(tail, trailer, 8) != 0)
    fail("it does not end with " + std::string(trailer) + " (cut short?)");
  if (_in.peek() != std::char_traits<char>::eof())
    fail("bytes after " + std::string(trailer));
}

std::string BinaryReader::text()
{
  const auto n = value<std::uint32_t>();
  if (n > 4096)
    fail("a name of " + std::to_string(n) + " bytes: the file is damaged");
  std::string s(n, '\0');
  _in.read(s.data(), n);
  if (!_in)
    fail("the file ends early (cut short while it was written or copied?)");
  return s;
}

void BinaryReader::doubles(double *data, std::size_t count, const std::string &name)
{
  _in.read(reinterpret_cast<char *>(data), static_cast<std::streamsize>(count * sizeof(double)));
  if (!_in)
    fail("the file ends early in the array '" + name + "' (cut short?)");
}

void BinaryReader::fail(const std::string &what) const { throw IoError(_prefix + what + _suffix); }

} // namespace couplet::common

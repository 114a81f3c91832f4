// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/GmshInput.hpp"

#include "util/FluidError.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace couplet::fluid::meshio {

GmshInput::GmshInput(const std::string &path) : _path(path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw FluidError("cannot open the Gmsh mesh '" + path + "': " + std::strerror(errno) +
                     "; check the path (write the mesh with `gmsh -3 case.geo -format msh41 "
                     "-o " + path + "`)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  _data = buffer.str();
}

void GmshInput::setBinary(bool binary, int sizeTBytes)
{
  _binary = binary;
  _sizeT = sizeTBytes;
}

std::string GmshInput::where() const
{
  if (_binary)
    return _path + ": byte " + std::to_string(_pos);
  return _path + ":" + std::to_string(_line);
}

void GmshInput::fail(const std::string &what) const
{
  throw FluidError(where() + ": " + what + " (in " + _section + ")");
}

void GmshInput::failEnd(const char *expected) const
{
  fail(std::string("the file ends where ") + expected +
       " should follow: it is truncated; write it again (gmsh -3 case.geo -o " + _path +
       ") and check the disk is not full");
}

bool GmshInput::skipSpace()
{
  while (_pos < _data.size()) {
    const char c = _data[_pos];
    if (c == '\n')
      ++_line;
    else if (c != ' ' && c != '\t' && c != '\r')
      return true;
    ++_pos;
  }
  return false;
}

std::string GmshInput::line()
{
  if (_pos >= _data.size())
    failEnd("a line");
  const std::size_t end = _data.find('\n', _pos);
  const std::size_t stop = end == std::string::npos ? _data.size() : end;
  std::string text = _data.substr(_pos, stop - _pos);
  if (!text.empty() && text.back() == '\r')
    text.pop_back();
  _pos = stop == _data.size() ? stop : stop + 1;
  ++_line;
  return text;
}

void GmshInput::endLine()
{
  const std::size_t end = _data.find('\n', _pos);
  if (end == std::string::npos)
    failEnd("binary data");
  _pos = end + 1;
  ++_line;
}

std::string GmshInput::token(const char *expected)
{
  if (!skipSpace())
    failEnd(expected);
  const std::size_t start = _pos;
  while (_pos < _data.size() && !std::isspace(static_cast<unsigned char>(_data[_pos])))
    ++_pos;
  return _data.substr(start, _pos - start);
}

std::int64_t GmshInput::textInteger()
{
  skipSpace();
  const std::string where0 = where();
  const std::string t = token("an integer");
  char *end = nullptr;
  const long long value = std::strtoll(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0')
    throw FluidError(where0 + ": expected an integer, found '" + t + "' (in " + _section +
                     "); the file is damaged or not a Gmsh mesh: write it again");
  return value;
}

void GmshInput::need(std::size_t bytes, const char *expected) const
{
  if (_pos + bytes > _data.size())
    failEnd(expected);
}

int GmshInput::rawInt()
{
  need(4, "a binary int");
  std::int32_t value = 0;
  std::memcpy(&value, _data.data() + _pos, 4);
  _pos += 4;
  return value;
}

int GmshInput::integer()
{
  if (_binary)
    return rawInt();
  return static_cast<int>(textInteger());
}

std::int64_t GmshInput::size()
{
  if (!_binary)
    return textInteger();
  need(static_cast<std::size_t>(_sizeT), "a binary size_t");
  std::int64_t value = 0;
  if (_sizeT == 8) {
    std::uint64_t v = 0;
    std::memcpy(&v, _data.data() + _pos, 8);
    value = static_cast<std::int64_t>(v);
  } else {
    std::uint32_t v = 0;
    std::memcpy(&v, _data.data() + _pos, 4);
    value = v;
  }
  _pos += static_cast<std::size_t>(_sizeT);
  return value;
}

double GmshInput::real()
{
  if (_binary) {
    need(8, "a binary double");
    double value = 0;
    std::memcpy(&value, _data.data() + _pos, 8);
    _pos += 8;
    return value;
  }
  skipSpace();
  const std::string where0 = where();
  const std::string t = token("a real number");
  char *end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0')
    throw FluidError(where0 + ": expected a real number, found '" + t + "' (in " + _section +
                     "); the file is damaged or not a Gmsh mesh: write it again");
  return value;
}

std::string GmshInput::quoted()
{
  if (!skipSpace() || _data[_pos] != '"')
    fail("expected a double-quoted name");
  const std::size_t end = _data.find('"', _pos + 1);
  if (end == std::string::npos)
    failEnd("the closing quote of a name");
  std::string text = _data.substr(_pos + 1, end - _pos - 1);
  _pos = end + 1;
  return text;
}

} // namespace couplet::fluid::meshio

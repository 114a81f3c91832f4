// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace couplet::fluid::meshio {

/// A .msh file held in memory and read front to back, as ASCII tokens or as binary values
/// (Gmsh's binary files mix both: section names and some counts are text). Every read that
/// runs past the end throws FluidError naming the file, the section being read and where
/// (line for ASCII, byte offset for binary), with the fix (the file is truncated: write it
/// again).
class GmshInput {
public:
  /// @throws FluidError when @p path cannot be read.
  explicit GmshInput(const std::string &path);

  const std::string &path() const { return _path; }
  /// Switches integer()/size()/real() between text tokens and binary values.
  /// @param sizeTBytes sizeof(size_t) of the writer (the data-size of a 4.1 header).
  void setBinary(bool binary, int sizeTBytes);
  bool binary() const { return _binary; }
  /// The section named in messages ("$Nodes").
  void setSection(std::string section) { _section = std::move(section); }

  /// The next line without its end of line (text). @throws at the end of the file.
  std::string line();
  /// Skips blank space; false at the end of the file.
  bool skipSpace();
  /// skipSpace() in text, nothing in binary (where spaces are data).
  void skipSpaceIfText()
  {
    if (!_binary)
      skipSpace();
  }
  /// Skips to after the next end of line (the one ending a text count before binary data).
  void endLine();
  /// A 4-byte int (binary) or an integer token (text).
  int integer();
  /// A size_t of the writer's size (binary) or an integer token (text), as 64-bit.
  std::int64_t size();
  /// A double (binary) or a real token (text).
  double real();
  /// A text integer token, even in a binary file (counts of 2.2 binary sections).
  std::int64_t textInteger();
  /// A double-quoted string (text).
  std::string quoted();
  /// A 4-byte int read raw (the endianness marker).
  int rawInt();

  /// The line (text) or byte offset (binary) where the next read starts; call
  /// skipSpace() first in text so that the line is the one of the next token.
  std::int64_t position() const { return _binary ? static_cast<std::int64_t>(_pos) : _line; }
  /// "case.msh:12" (text) or "case.msh: byte 1024" (binary): where the next read starts.
  std::string where() const;
  /// FluidError text "<where>: <what> (in <section>)".
  [[noreturn]] void fail(const std::string &what) const;

private:
  [[noreturn]] void failEnd(const char *expected) const;
  std::string token(const char *expected);
  void need(std::size_t bytes, const char *expected) const;

  std::string _path;
  std::string _data;
  std::size_t _pos = 0;
  int _line = 1;
  bool _binary = false;
  int _sizeT = 8;
  std::string _section = "the header";
};

} // namespace couplet::fluid::meshio

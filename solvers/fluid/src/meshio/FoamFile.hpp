// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "meshio/FoamTokenizer.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace couplet::fluid::meshio {

/// An OpenFOAM ASCII file opened for reading: its `FoamFile { ... }` header is parsed
/// and checked, and tokens() is left at the first token after it.
///
/// Refused with a FluidError that says how to convert: a missing file (or one that only
/// exists compressed, `points.gz`), gzip-compressed content, `format binary`.
class FoamFile {
public:
  /// @param path the file; @param displayName how messages name it
  ///        ("cavity/constant/polyMesh/faces")
  FoamFile(const std::filesystem::path &path, std::string displayName);

  /// A header entry (format, class, object, ...), "" when absent.
  std::string header(const std::string &key) const;
  /// The line of the header's class entry (for messages about the class).
  int headerLine() const { return _headerLine; }
  FoamTokenizer &tokens() { return _tokens; }
  const std::string &name() const { return _tokens.file(); }

  /// Throws "file:line: expected end of file after <what>" unless only comments remain.
  void expectEnd(const std::string &what);

private:
  static std::string load(const std::filesystem::path &path, const std::string &displayName);
  void readHeader();

  FoamTokenizer _tokens;
  std::map<std::string, std::string> _header;
  int _headerLine = 0;
};

} // namespace couplet::fluid::meshio

// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/FoamFile.hpp"

#include "util/FluidError.hpp"

#include <fstream>
#include <sstream>

namespace couplet::fluid::meshio {

FoamFile::FoamFile(const std::filesystem::path &path, std::string displayName)
    : _tokens(load(path, displayName), displayName)
{
  readHeader();
}

std::string FoamFile::load(const std::filesystem::path &path, const std::string &displayName)
{
  namespace fs = std::filesystem;
  fs::path gz = path;
  gz += ".gz";
  if (!fs::exists(path)) {
    if (fs::exists(gz))
      throw FluidError(displayName + ": only the compressed " + gz.filename().string() +
                       " exists; uncompress it (gunzip " + gz.string() +
                       ") or write the mesh with `writeCompression off;` in system/controlDict");
    throw FluidError(displayName + ": no such file; an OpenFOAM mesh folder constant/polyMesh holds "
                                   "points, faces, owner, neighbour and boundary (run blockMesh or a "
                                   "mesh converter first)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw FluidError(displayName + ": cannot be opened for reading; check its permissions");
  std::ostringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  if (content.size() >= 2 && static_cast<unsigned char>(content[0]) == 0x1f &&
      static_cast<unsigned char>(content[1]) == 0x8b)
    throw FluidError(displayName + ": the file is gzip-compressed; uncompress it (mv " + path.string() +
                     " " + path.string() + ".gz && gunzip " + path.string() +
                     ".gz) or write the mesh with `writeCompression off;` in system/controlDict");
  return content;
}

void FoamFile::readHeader()
{
  const FoamToken first = _tokens.next();
  if (first.kind != FoamToken::Kind::Word || first.text != "FoamFile")
    _tokens.fail(first, "expected the header `FoamFile { version 2.0; format ascii; class ...; object ...; }`, found " +
                            FoamTokenizer::describe(first));
  _tokens.expect('{', "after FoamFile");
  while (!_tokens.peekIs('}')) {
    const FoamToken key = _tokens.next();
    if (key.kind != FoamToken::Kind::Word)
      _tokens.fail(key, "expected a header entry (version, format, class, object, ...) or '}', found " +
                            FoamTokenizer::describe(key));
    std::string value;
    while (!_tokens.peekIs(';')) {
      const FoamToken t = _tokens.next();
      if (t.kind == FoamToken::Kind::End || t.kind == FoamToken::Kind::Punctuation)
        _tokens.fail(t, "expected ';' to end the header entry '" + key.text + "', found " +
                            FoamTokenizer::describe(t));
      value += (value.empty() ? "" : " ") + t.text;
    }
    _tokens.next();
    _header[key.text] = value;
    if (key.text == "class")
      _headerLine = key.line;
    if (key.text == "format" && value != "ascii") {
      if (value == "binary")
        _tokens.fail(key, "format binary is not supported: convert the mesh with foamFormatConvert "
                          "(after setting `writeFormat ascii;` in system/controlDict) or write it ascii");
      _tokens.fail(key, "format '" + value + "' is not supported; only `format ascii;` is");
    }
  }
  _tokens.next();
}

std::string FoamFile::header(const std::string &key) const
{
  const auto it = _header.find(key);
  return it == _header.end() ? "" : it->second;
}

void FoamFile::expectEnd(const std::string &what)
{
  const FoamToken t = _tokens.peek();
  if (t.kind != FoamToken::Kind::End)
    _tokens.fail(t, "expected end of file after " + what + ", found " + FoamTokenizer::describe(t) +
                        " (is the list's size right?)");
}

} // namespace couplet::fluid::meshio

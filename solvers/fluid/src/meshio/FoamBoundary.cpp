// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/FoamBoundary.hpp"

#include <map>
#include <string>

namespace couplet::fluid::meshio {
namespace {

const char *const supportedTypes = "patch, wall, empty, symmetryPlane, symmetry";

bool patchType(const std::string &type, mesh::PatchType &result)
{
  static const std::map<std::string, mesh::PatchType> types{{"patch", mesh::PatchType::Patch},
                                                            {"wall", mesh::PatchType::Wall},
                                                            {"empty", mesh::PatchType::Empty},
                                                            {"symmetryPlane", mesh::PatchType::Symmetry},
                                                            {"symmetry", mesh::PatchType::Symmetry}};
  const auto it = types.find(type);
  if (it == types.end())
    return false;
  result = it->second;
  return true;
}

/// Skips a `{ ... }` sub-dictionary whose '{' was just read.
void skipDictionary(FoamTokenizer &tokens, const FoamToken &open)
{
  for (int depth = 1; depth > 0;) {
    const FoamToken t = tokens.next();
    if (t.kind == FoamToken::Kind::End)
      tokens.fail(open, "the '{' opened here is never closed; add '}'");
    if (t.kind == FoamToken::Kind::Punctuation && t.text == "{")
      ++depth;
    if (t.kind == FoamToken::Kind::Punctuation && t.text == "}")
      --depth;
  }
}

/// One `name { ... }` entry of the list.
mesh::Patch readPatch(FoamTokenizer &tokens)
{
  const FoamToken name = tokens.next();
  if (name.kind != FoamToken::Kind::Word)
    tokens.fail(name, "expected a patch name, found " + FoamTokenizer::describe(name));
  const std::string where = "patch '" + name.text + "'";
  tokens.expect('{', "after the name of " + where);
  mesh::Patch patch;
  patch.name = name.text;
  bool hasType = false, hasSize = false, hasStart = false;
  while (!tokens.peekIs('}')) {
    const FoamToken key = tokens.next();
    if (key.kind != FoamToken::Kind::Word)
      tokens.fail(key, "expected an entry of " + where + " (type, nFaces, startFace, ...) or '}', found " +
                           FoamTokenizer::describe(key));
    if (key.text == "type") {
      const FoamToken type = tokens.next();
      if (!patchType(type.text, patch.type))
        tokens.fail(type, where + " has type " + FoamTokenizer::describe(type) +
                              ", which is not supported; supported types: " + supportedTypes +
                              " (cyclic, processor and wedge patches are not: reconstructPar a "
                              "decomposed case, or mesh without periodic/axisymmetric patches)");
      hasType = true;
      tokens.expect(';', "after the type of " + where);
    } else if (key.text == "nFaces" || key.text == "startFace") {
      const FoamToken value = tokens.peek();
      const int n = tokens.label(key.text + " of " + where);
      if (n < 0)
        tokens.fail(value, key.text + " of " + where + " is negative (" + std::to_string(n) + ")");
      (key.text == "nFaces" ? patch.size : patch.start) = n;
      (key.text == "nFaces" ? hasSize : hasStart) = true;
      tokens.expect(';', "after " + key.text + " of " + where);
    } else if (tokens.peekIs('{')) {
      skipDictionary(tokens, tokens.next());
    } else {
      // inGroups, physicalType and the like: a value up to ';'.
      while (!tokens.peekIs(';')) {
        const FoamToken t = tokens.next();
        if (t.kind == FoamToken::Kind::End || (t.kind == FoamToken::Kind::Punctuation && (t.text == "{" || t.text == "}")))
          tokens.fail(t, "expected ';' to end the entry '" + key.text + "' of " + where + ", found " +
                             FoamTokenizer::describe(t));
      }
      tokens.next();
    }
  }
  tokens.next(); // '}'
  const char *missing = !hasType ? "type" : !hasSize ? "nFaces" : !hasStart ? "startFace" : nullptr;
  if (missing)
    tokens.fail(name, where + " has no '" + missing + "' entry; give e.g. `" + name.text +
                          " { type wall; nFaces 10; startFace 120; }`");
  return patch;
}

} // namespace

std::vector<mesh::Patch> FoamBoundary::read(FoamFile &file, int faceCount, int internalFaceCount)
{
  FoamTokenizer &tokens = file.tokens();
  int n = -1;
  if (tokens.peek().kind == FoamToken::Kind::Number)
    n = tokens.label("the number of patches");
  tokens.expect('(', "opening the list of patches");
  std::vector<mesh::Patch> patches;
  int expectedStart = internalFaceCount;
  while (!tokens.peekIs(')')) {
    if (tokens.atEnd())
      tokens.fail(tokens.peek(), "expected ')' closing the list of patches, found end of file");
    const FoamToken name = tokens.peek();
    patches.push_back(readPatch(tokens));
    const mesh::Patch &patch = patches.back();
    if (patch.start != expectedStart)
      tokens.fail(name, "patch '" + patch.name + "' has startFace " + std::to_string(patch.start) + ", expected " +
                            std::to_string(expectedStart) +
                            (patches.size() == 1 ? " (the number of internal faces: boundary faces come after them)"
                                                 : " (the previous patch's startFace + nFaces)"));
    expectedStart += patch.size;
  }
  const FoamToken close = tokens.next();
  if (n >= 0 && static_cast<int>(patches.size()) != n)
    tokens.fail(close, "the boundary list says " + std::to_string(n) + " patches but lists " +
                           std::to_string(patches.size()));
  if (expectedStart != faceCount)
    tokens.fail(close, "the patches end at face " + std::to_string(expectedStart) + " but there are " +
                           std::to_string(faceCount) + " faces; the last patch's startFace + nFaces must be the "
                           "number of faces");
  file.expectEnd("the list of patches");
  return patches;
}

} // namespace couplet::fluid::meshio

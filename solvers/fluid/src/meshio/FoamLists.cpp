// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/FoamLists.hpp"

namespace couplet::fluid::meshio {
namespace {

/// The size in front of a list, or -1 when the list has none; skips a type word.
int listSize(FoamTokenizer &tokens, const std::string &what)
{
  if (tokens.peek().kind == FoamToken::Kind::Word && tokens.peek().text.rfind("List<", 0) == 0)
    tokens.next();
  if (tokens.peek().kind != FoamToken::Kind::Number)
    return -1;
  const FoamToken sizeToken = tokens.peek();
  const int n = tokens.label("the number of " + what + " entries");
  if (n < 0)
    tokens.fail(sizeToken, "the number of " + what + " entries is negative (" + std::to_string(n) + ")");
  return n;
}

/// Reads `( item item ... )` with @p item, n items when n >= 0, else up to ')'.
template <class Item> void listBody(FoamTokenizer &tokens, int n, const std::string &what, Item item)
{
  tokens.expect('(', "opening the list of " + what + " entries");
  if (n >= 0) {
    for (int i = 0; i < n; ++i)
      item(i, n);
    if (!tokens.peekIs(')'))
      tokens.fail(tokens.peek(), "expected ')' closing the list of " + std::to_string(n) + " " + what +
                                     " entries, found " + FoamTokenizer::describe(tokens.peek()) +
                                     " (the list has more entries than its size says)");
    tokens.next();
    return;
  }
  for (int i = 0; !tokens.peekIs(')'); ++i) {
    if (tokens.atEnd())
      tokens.fail(tokens.peek(), "expected ')' closing the list of " + what + " entries, found end of file");
    item(i, -1);
  }
  tokens.next();
}

std::string entryName(const std::string &what, int i, int n)
{
  return what + " entry " + std::to_string(i) + (n >= 0 ? " of " + std::to_string(n) : "");
}

} // namespace

std::vector<int> FoamLists::labels(FoamTokenizer &tokens, const std::string &what)
{
  const int n = listSize(tokens, what);
  std::vector<int> values;
  if (n >= 0 && tokens.peekIs('{')) {
    tokens.next();
    const int value = tokens.label("the uniform " + what + " value in N{value}");
    tokens.expect('}', "closing the uniform list N{value}");
    return std::vector<int>(n, value);
  }
  values.reserve(n > 0 ? n : 0);
  listBody(tokens, n, what, [&](int i, int size) { values.push_back(tokens.label(entryName(what, i, size))); });
  return values;
}

std::vector<Eigen::Vector3d> FoamLists::vectors(FoamTokenizer &tokens, const std::string &what)
{
  const int n = listSize(tokens, what);
  std::vector<Eigen::Vector3d> values;
  values.reserve(n > 0 ? n : 0);
  listBody(tokens, n, what, [&](int i, int size) {
    const std::string name = entryName(what, i, size);
    tokens.expect('(', "opening " + name + " (x y z)");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k)
      v[k] = tokens.scalar("coordinate " + std::to_string(k) + " of " + name);
    tokens.expect(')', "closing " + name + " (x y z): a vector has 3 components");
    values.push_back(v);
  });
  return values;
}

void FoamLists::faces(FoamTokenizer &tokens, std::vector<int> &offsets, std::vector<int> &points)
{
  const int n = listSize(tokens, "face");
  offsets.assign(1, 0);
  points.clear();
  if (n > 0)
    offsets.reserve(n + 1);
  listBody(tokens, n, "face", [&](int i, int size) {
    const std::string name = entryName("face", i, size);
    const FoamToken start = tokens.peek();
    int count = -1;
    if (start.kind == FoamToken::Kind::Number)
      count = tokens.label("the number of points of " + name);
    tokens.expect('(', "opening the points of " + name + ", e.g. 4(0 1 2 3)");
    int read = 0;
    while (!tokens.peekIs(')')) {
      points.push_back(tokens.label("a point index of " + name + " or ')'"));
      ++read;
    }
    tokens.next();
    if (count >= 0 && read != count)
      tokens.fail(start, name + " says it has " + std::to_string(count) + " points but lists " +
                             std::to_string(read));
    offsets.push_back(static_cast<int>(points.size()));
  });
}

} // namespace couplet::fluid::meshio

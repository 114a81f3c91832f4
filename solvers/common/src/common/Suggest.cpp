// SPDX-License-Identifier: LGPL-3.0-or-later
#include "common/Suggest.hpp"

#include <algorithm>
#include <cctype>

namespace couplet::common {

std::size_t editDistance(const std::string &a, const std::string &b)
{
  // Optimal string alignment distance: three rows of the dynamic programme suffice.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    before.swap(previous);
    previous.swap(current);
  }
  return previous[m];
}

namespace {

std::string lower(std::string s)
{
  for (char &c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

} // namespace

std::string closestMatch(const std::string &word, const std::vector<std::string> &candidates)
{
  const std::string w = lower(word);
  const std::size_t limit = std::max<std::size_t>(1, w.size() / 3);
  std::string best;
  std::size_t bestDistance = limit + 1;
  for (const std::string &c : candidates) {
    const std::size_t d = editDistance(w, lower(c));
    if (d < bestDistance && d < std::max<std::size_t>(w.size(), 1) && c != word) {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

std::string didYouMean(const std::string &word, const std::vector<std::string> &candidates)
{
  const std::string close = closestMatch(word, candidates);
  return close.empty() ? "" : "; did you mean '" + close + "'?";
}

std::string suggest(const std::string &word, const std::vector<std::string> &candidates,
                    const std::string &sentence)
{
  const std::string close = didYouMean(word, candidates);
  if (close.empty())
    return "; " + sentence;
  std::string capital = sentence;
  if (!capital.empty())
    capital[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(capital[0])));
  return close + " " + capital;
}

std::string joinNames(const std::vector<std::string> &items)
{
  if (items.empty())
    return "(none)";
  std::string text;
  for (const std::string &item : items)
    text += (text.empty() ? "" : ", ") + item;
  return text;
}

} // namespace couplet::common

// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace couplet::common {

/// Edit distance between two strings (Levenshtein plus transposition of neighbours).
std::size_t editDistance(const std::string &a, const std::string &b);

/// The candidate closest to @p word when it is close enough to be a misspelling (distance
/// at most max(1, |word| / 3) and below |word|, comparing case-insensitively), otherwise "".
std::string closestMatch(const std::string &word, const std::vector<std::string> &candidates);

/// "; did you mean 'x'?" for the closest candidate, or "" when none is close.
std::string didYouMean(const std::string &word, const std::vector<std::string> &candidates);

/// didYouMean() followed by @p sentence: "; did you mean 'x'? The keys are: a, b" or, when
/// nothing is close, "; the keys are: a, b" (@p sentence written in lower case).
std::string suggest(const std::string &word, const std::vector<std::string> &candidates,
                    const std::string &sentence);

/// "a, b, c" (each item as given) for messages; "(none)" for an empty list.
std::string joinNames(const std::vector<std::string> &items);

} // namespace couplet::common

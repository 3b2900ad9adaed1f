#pragma once
// "Did you mean ...?" hints for unknown keywords and macros.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gcsph::core {

// Damerau-Levenshtein distance (optimal string alignment: insertions, deletions,
// substitutions and transpositions of adjacent characters each cost 1).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` when it is close enough to be a likely typo
// (distance at most max(1, length/3), at most 3); empty otherwise. Ties: the first.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace gcsph::core

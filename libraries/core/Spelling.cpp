#include "core/Spelling.hpp"

#include <algorithm>

namespace gcsph::core {

std::size_t editDistance(std::string_view a, std::string_view b)
{
  const std::size_t n = a.size(), m = b.size();
  // Three rows suffice for the transposition term.
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates)
{
  std::string best;
  std::size_t bestDistance = 0;
  for (const auto& c : candidates) {
    const std::size_t limit = std::min<std::size_t>(3, std::max<std::size_t>(1, c.size() / 3));
    // Cheap reject before the quadratic distance.
    const std::size_t lengthGap = c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (lengthGap > limit) continue;
    const std::size_t d = editDistance(word, c);
    if (d <= limit && (best.empty() || d < bestDistance)) {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

}  // namespace gcsph::core

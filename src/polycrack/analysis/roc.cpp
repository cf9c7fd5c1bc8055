#include "polycrack/analysis/roc.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

#include "polycrack/core/assert.hpp"

namespace polycrack {

double rocAuc(std::span<const double> scores, std::span<const std::uint8_t> positive) {
  POLYCRACK_ASSERT(scores.size() == positive.size(), "one label per score");
  const std::size_t n = scores.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
  double positiveRankSum = 0.0;
  double positives = 0.0;
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin + 1;
    while (end < n && scores[order[end]] == scores[order[begin]]) ++end;
    const double meanRank = 0.5 * static_cast<double>(begin + 1 + end);  // ranks begin+1 .. end
    for (std::size_t k = begin; k < end; ++k) {
      if (positive[order[k]] != 0) {
        positiveRankSum += meanRank;
        positives += 1.0;
      }
    }
    begin = end;
  }
  const double negatives = static_cast<double>(n) - positives;
  if (positives == 0.0 || negatives == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return (positiveRankSum - positives * (positives + 1.0) / 2.0) / (positives * negatives);
}

}  // namespace polycrack

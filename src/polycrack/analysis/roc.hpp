#pragma once
// Area under the ROC curve of a score as a predictor of a binary label (the foresight study of
// `polycrack ensemble --foresight-load`, docs/ensembles.md).
//
// AUC = P(score of a random positive > score of a random negative) + 1/2 P(equal scores),
// the Mann-Whitney U statistic over (positives x negatives):
//   sort all scores; give each group of equal scores the mean of its ranks 1..n;
//   AUC = (sum of the positives' ranks - P (P + 1) / 2) / (P N).
// 1 = the score separates perfectly (every positive above every negative), 0.5 = no better than
// chance, 0 = perfectly inverted. NaN without a positive or without a negative. O(n log n).
#include <cstdint>
#include <span>

namespace polycrack {

// scores[k] and positive[k] (0 or 1) of the same item; non-finite scores must be left out by the caller.
double rocAuc(std::span<const double> scores, std::span<const std::uint8_t> positive);

}  // namespace polycrack

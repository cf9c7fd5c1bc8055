// analysis/roc: the area under the ROC curve against hand-made cases with known AUC.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "polycrack/analysis/roc.hpp"

namespace polycrack {
namespace {

TEST(RocAuc, TextbookCase) {
  // Pairs (positive, negative): (0.35, 0.1) yes, (0.35, 0.4) no, (0.8, 0.1) yes, (0.8, 0.4) yes: 3/4.
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<std::uint8_t> positive{0, 0, 1, 1};
  EXPECT_DOUBLE_EQ(rocAuc(scores, positive), 0.75);
}

TEST(RocAuc, PerfectInvertedAndTies) {
  const std::vector<double> scores{1.0, 2.0, 3.0, 4.0, 5.0};
  EXPECT_EQ(rocAuc(scores, std::vector<std::uint8_t>{0, 0, 0, 1, 1}), 1.0);
  EXPECT_EQ(rocAuc(scores, std::vector<std::uint8_t>{1, 1, 0, 0, 0}), 0.0);
  // Equal scores count one half: one positive and two negatives all at 7: 1/2.
  EXPECT_EQ(rocAuc(std::vector<double>{7.0, 7.0, 7.0}, std::vector<std::uint8_t>{0, 1, 0}), 0.5);
  // Positive 2 above negative 1, tied with negative 2, below negative 3: (1 + 0.5 + 0) / 3.
  EXPECT_DOUBLE_EQ(rocAuc(std::vector<double>{1.0, 2.0, 2.0, 3.0}, std::vector<std::uint8_t>{0, 1, 0, 0}), 0.5);
}

TEST(RocAuc, BruteForceOverAllPairs) {
  std::vector<double> scores;
  std::vector<std::uint8_t> positive;
  for (int k = 0; k < 40; ++k) {
    scores.push_back(static_cast<double>((k * 37) % 11));  // many ties
    positive.push_back(static_cast<std::uint8_t>((k * 13) % 3 == 0));
  }
  double wins = 0.0, pairs = 0.0;
  for (std::size_t a = 0; a < scores.size(); ++a) {
    for (std::size_t b = 0; b < scores.size(); ++b) {
      if (!positive[a] || positive[b]) continue;
      pairs += 1.0;
      wins += scores[a] > scores[b] ? 1.0 : scores[a] == scores[b] ? 0.5 : 0.0;
    }
  }
  EXPECT_NEAR(rocAuc(scores, positive), wins / pairs, 1e-15);
}

TEST(RocAuc, UndefinedWithoutBothClasses) {
  EXPECT_TRUE(std::isnan(rocAuc(std::vector<double>{1.0, 2.0}, std::vector<std::uint8_t>{1, 1})));
  EXPECT_TRUE(std::isnan(rocAuc(std::vector<double>{1.0, 2.0}, std::vector<std::uint8_t>{0, 0})));
  EXPECT_TRUE(std::isnan(rocAuc(std::vector<double>{}, std::vector<std::uint8_t>{})));
}

}  // namespace
}  // namespace polycrack

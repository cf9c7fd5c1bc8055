// analysis/ensemble_statistics: sample statistics against closed forms, and the crack-probability
// map of given break midpoints counted by hand.
#include "polycrack/analysis/ensemble_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace polycrack {
namespace {

TEST(EnsembleStatistics, MeanStdCvMinMaxOfKnownSample) {
  const std::vector<double> values{2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0};  // mean 5, sum of squares 32
  const SampleStatistics s = sampleStatistics(values);
  EXPECT_EQ(s.count, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.standardDeviation, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(s.coefficientOfVariation, std::sqrt(32.0 / 7.0) / 5.0);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(EnsembleStatistics, OneValueHasZeroSpreadAndNoValueIsNan) {
  const std::vector<double> one{-3.5};
  const SampleStatistics s = sampleStatistics(one);
  EXPECT_EQ(s.mean, -3.5);
  EXPECT_EQ(s.standardDeviation, 0.0);
  EXPECT_EQ(s.coefficientOfVariation, 0.0);
  const SampleStatistics none = sampleStatistics({});
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.standardDeviation));
}

// Three runs on a 2 x 2 grid of 1 m cells over [0, 2]^2: run a breaks twice in cell (0, 0)
// (counted once) and once in (1, 1); run b in (1, 1) and outside the box below right (the nearest
// cell, (1, 0)); run c once at a point that is not a number (cell (0, 0): an unstable run's
// breaks.csv may hold one). Fractions: (0, 0) 2/3, (1, 0) 1/3, (0, 1) 0, (1, 1) 2/3.
TEST(EnsembleCrackMap, EachRunCountsOncePerCellOfItsBreakMidpoints) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::vector<Vec2>> midpoints{
      {{0.1, 0.1}, {0.2, 0.3}, {1.5, 1.5}}, {{1.9, 1.1}, {2.5, -0.5}}, {{nan, nan}}};
  const CrackProbabilityMap map = crackProbability(midpoints, 0.0, 0.0, 2.0, 2.0, 1.0);
  ASSERT_EQ(map.nx, 2u);
  ASSERT_EQ(map.ny, 2u);
  EXPECT_EQ(map.runs, 3u);
  EXPECT_EQ(map.fraction, (std::vector<double>{2.0 / 3.0, 1.0 / 3.0, 0.0, 2.0 / 3.0}));
  const CrackProbabilityMap none = crackProbability(std::vector<std::vector<Vec2>>{}, 0.0, 0.0, 2.0, 1.0, 1.0);
  EXPECT_EQ(none.nx, 2u);
  EXPECT_EQ(none.ny, 1u);
  ASSERT_EQ(none.fraction.size(), 2u);
  EXPECT_TRUE(std::isnan(none.fraction[0]));
}

}  // namespace
}  // namespace polycrack

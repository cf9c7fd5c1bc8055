// The measured load (docs/model.md section 7, "The measured load"): the load of a series row is
// the mean over the steps of its output interval of the mean of the two platens' loads, and the
// peak is the largest row. Oracle: the same run recorded at every step (output.every = 1, whose
// rows are the per-step loads; recording does not feed back into the run).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polycrack/sim/compression_test.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/small_run.hpp"

namespace polycrack {
namespace {

SimulationParameters smallCompression(std::int64_t every) {
  SimulationParameters p = testing::smallCompressionParameters();
  p.run.maxSteps = 600;
  p.output.every = every;
  return p;
}

std::vector<SeriesRow> runRows(std::int64_t every, std::vector<Vec2>* finalPositions) {
  const SimulationParameters p = smallCompression(every);
  CompressionTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  *finalPositions = test.system().position;
  return test.series();
}

TEST(MeasuredLoad, RowLoadIsTheIntervalMeanOfBothPlatens) {
  constexpr std::int64_t kEvery = 50;
  std::vector<Vec2> perStepEnd, perRowEnd;
  const std::vector<SeriesRow> perStep = runRows(1, &perStepEnd);
  const std::vector<SeriesRow> rows = runRows(kEvery, &perRowEnd);
  ASSERT_EQ(perStep.size(), 600u);
  ASSERT_EQ(rows.size(), 600u / kEvery);
  // Recording at another cadence leaves the trajectory bit for bit unchanged.
  ASSERT_EQ(perStepEnd.size(), perRowEnd.size());
  for (std::size_t i = 0; i < perStepEnd.size(); ++i) {
    ASSERT_EQ(perStepEnd[i].x, perRowEnd[i].x);
    ASSERT_EQ(perStepEnd[i].y, perRowEnd[i].y);
  }
  double largest = -INFINITY;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double upper = 0.0, lower = 0.0;
    for (std::size_t k = r * kEvery; k < (r + 1) * kEvery; ++k) {
      upper += perStep[k].loadUpper;
      lower += perStep[k].loadLower;
      // One step: the row's load is that step's mean of the two platens.
      EXPECT_EQ(perStep[k].load, 0.5 * (perStep[k].loadUpper + perStep[k].loadLower));
    }
    upper /= kEvery;
    lower /= kEvery;
    const double scale = std::abs(upper) + std::abs(lower) + 1e-300;
    EXPECT_NEAR(rows[r].loadUpper, upper, 1e-12 * scale) << "row " << r;
    EXPECT_NEAR(rows[r].loadLower, lower, 1e-12 * scale) << "row " << r;
    EXPECT_NEAR(rows[r].load, 0.5 * (upper + lower), 1e-12 * scale) << "row " << r;
    EXPECT_EQ(rows[r].step, static_cast<std::int64_t>((r + 1) * kEvery));
    largest = std::max(largest, rows[r].load);
  }
  EXPECT_GT(rows.back().load, 0.0) << "the specimen is loaded (compression positive)";
  // The peak is the largest row.
  const SimulationParameters p = smallCompression(kEvery);
  CompressionTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  EXPECT_EQ(test.peak().load, largest);
}

}  // namespace
}  // namespace polycrack

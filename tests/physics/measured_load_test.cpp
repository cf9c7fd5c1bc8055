// The measured load (docs/model.md section 7, "The measured load"): the load of a series row is
// the mean over the steps of its output interval of the mean of the two platens' loads, and the
// peak is the largest row. Oracle: the same run recorded at every step (output.every = 1, whose
// rows are the per-step loads; recording does not feed back into the run).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polycrack/experiments/lab_test.hpp"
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

Series runRows(std::int64_t every, std::vector<Vec2>* finalPositions) {
  const SimulationParameters p = smallCompression(every);
  LabTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  *finalPositions = test.system().position;
  return test.series();
}

TEST(MeasuredLoad, RowLoadIsTheIntervalMeanOfBothPlatens) {
  constexpr std::int64_t kEvery = 50;
  std::vector<Vec2> perStepEnd, perRowEnd;
  const Series perStepSeries = runRows(1, &perStepEnd);
  const Series rowSeries = runRows(kEvery, &perRowEnd);
  ASSERT_EQ(perStepSeries.rowCount(), 600u);
  ASSERT_EQ(rowSeries.rowCount(), 600u / kEvery);
  struct Loads {
    std::vector<double> load, loadUpper, loadLower, step;
  };
  const auto loadsOf = [](const Series& s) {
    return Loads{s.column(channel::kLoad), s.column(channel::kLoadUpper), s.column(channel::kLoadLower),
                 s.column(channel::kStep)};
  };
  const Loads perStep = loadsOf(perStepSeries), rows = loadsOf(rowSeries);
  // Recording at another cadence leaves the trajectory bit for bit unchanged.
  ASSERT_EQ(perStepEnd.size(), perRowEnd.size());
  for (std::size_t i = 0; i < perStepEnd.size(); ++i) {
    ASSERT_EQ(perStepEnd[i].x, perRowEnd[i].x);
    ASSERT_EQ(perStepEnd[i].y, perRowEnd[i].y);
  }
  double largest = -INFINITY;
  for (std::size_t r = 0; r < rows.load.size(); ++r) {
    double upper = 0.0, lower = 0.0;
    for (std::size_t k = r * kEvery; k < (r + 1) * kEvery; ++k) {
      upper += perStep.loadUpper[k];
      lower += perStep.loadLower[k];
      // One step: the row's load is that step's mean of the two platens.
      EXPECT_EQ(perStep.load[k], 0.5 * (perStep.loadUpper[k] + perStep.loadLower[k]));
    }
    upper /= kEvery;
    lower /= kEvery;
    const double scale = std::abs(upper) + std::abs(lower) + 1e-300;
    EXPECT_NEAR(rows.loadUpper[r], upper, 1e-12 * scale) << "row " << r;
    EXPECT_NEAR(rows.loadLower[r], lower, 1e-12 * scale) << "row " << r;
    EXPECT_NEAR(rows.load[r], 0.5 * (upper + lower), 1e-12 * scale) << "row " << r;
    EXPECT_EQ(rows.step[r], static_cast<double>((r + 1) * kEvery));
    largest = std::max(largest, rows.load[r]);
  }
  EXPECT_GT(rows.load.back(), 0.0) << "the specimen is loaded (compression positive)";
  // The peak is the largest row.
  const SimulationParameters p = smallCompression(kEvery);
  LabTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  EXPECT_EQ(test.atPeak(channel::kLoad), largest);
}

}  // namespace
}  // namespace polycrack

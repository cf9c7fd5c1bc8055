// One peak, measured the way a testing machine measures it (docs/model.md section 7): the peak of
// examples/quick.toml changes by at most 0.5 % when output.every is halved or doubled. (Sampling
// the instantaneous platen reaction made it depend on where the rows fell on the platens' rigid
// oscillation.) Runs to a little past the peak (end_load_fraction 0.9).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "polycrack/config/config.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

double peakLoad(std::int64_t every) {
  const SimulationParameters p = loadConfig(POLYCRACK_SOURCE_DIR "/examples/quick.toml",
                                            {"output.every=" + std::to_string(every), "run.end_load_fraction=0.9"});
  LabTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  EXPECT_EQ(test.endReason(), EndReason::Collapse);
  EXPECT_GT(test.peakRow() + 1, 50u) << "the peak is resolved by many rows";
  return test.atPeak(channel::kLoad);
}

TEST(PeakSampling, QuickExamplePeakIndependentOfTheOutputInterval) {
  const std::int64_t every = loadConfig(POLYCRACK_SOURCE_DIR "/examples/quick.toml", {}).output.every;
  const double peak = peakLoad(every);
  ASSERT_GT(peak, 0.0);
  EXPECT_NEAR(peakLoad(every / 2), peak, 0.005 * peak) << "output.every halved";
  EXPECT_NEAR(peakLoad(2 * every), peak, 0.005 * peak) << "output.every doubled";
}

}  // namespace
}  // namespace polycrack

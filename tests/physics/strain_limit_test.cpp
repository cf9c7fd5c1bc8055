// The strain limit of a run that has not peaked (run.max_strain, LabTest::maxStrain and
// LabTest::peaked, experiments/lab_test.hpp). "Peaked": some row's load fell below
// LabTest::kPostPeakFraction (0.7) of the largest load of the rows before it, with a bond broken.
// Both branches, on the default material:
// - a confined biaxial square (equal biaxial compression, 4 cm, 4 mm particles) that has not
//   peaked by the limit ends there (EndReason::NoPeakByMaxStrain) in the first row whose travel
//   reaches max_strain x height, and its summary says that no peak was reached: peak_reached
//   false, the stress at the end under its own name, no strength_Pa;
// - a compression run (the small quick specimen) that peaks ends as without a limit (collapse,
//   every row bit for bit) when the limit is the travel of the first row below 0.7 of the peak,
//   and ends at the limit one row earlier when the limit is the row before's travel: the rule
//   sits exactly on the definition.
// The default: 0.01 for a confined biaxial test, none for the unconfined one or any other test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "polycrack/experiments/biaxial.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/reports/run_directory.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/small_run.hpp"

namespace polycrack {
namespace {

void runToEnd(LabTest& test) {
  while (test.advance()) {
  }
}

bool sameRows(const Series& a, const Series& b, std::size_t rows) {
  if (a.rowCount() < rows || b.rowCount() < rows || a.channelCount() != b.channelCount()) return false;
  for (std::size_t r = 0; r < rows; ++r) {
    const auto x = a.row(r), y = b.row(r);
    if (std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) != 0) return false;
  }
  return true;
}

SimulationParameters equalBiaxial() {
  SimulationParameters p = testing::smallBiaxialParameters();
  p.loading.stressRatio = 1.0;
  p.run.maxDisplacement = 0.001;
  return p;
}

TEST(StrainLimit, DefaultIsOnePerCentForAConfinedBiaxialTestAndNoneOtherwise) {
  SimulationParameters p = equalBiaxial();
  const Specimen specimen = generateSpecimen(p.specimen);
  EXPECT_EQ(LabTest(p, specimen).maxStrain(), BiaxialExperiment::kConfinedMaxStrain);
  EXPECT_EQ(BiaxialExperiment::kConfinedMaxStrain, 0.01);
  p.loading.stressRatio = 0.0;
  EXPECT_EQ(LabTest(p, specimen).maxStrain(), 0.0);
  p.loading.lateralPressure = 1e6;
  EXPECT_EQ(LabTest(p, specimen).maxStrain(), 0.01);
  p.run.maxStrain = 0.02;
  EXPECT_EQ(LabTest(p, specimen).maxStrain(), 0.02);
  const SimulationParameters compression = testing::smallCompressionParameters();
  EXPECT_EQ(LabTest(compression, generateSpecimen(compression.specimen)).maxStrain(), 0.0);
}

TEST(StrainLimit, ConfinedRunWithoutPeakEndsAtTheLimitAndSaysSo) {
  SimulationParameters p = equalBiaxial();
  p.run.maxStrain = 0.004;
  LabTest test(p, generateSpecimen(p.specimen));
  runToEnd(test);
  ASSERT_EQ(test.endReason(), EndReason::NoPeakByMaxStrain) << endReasonName(test.endReason());
  EXPECT_STREQ(endReasonName(test.endReason()), "no_peak_by_max_strain");
  EXPECT_FALSE(test.peaked());
  const Series& s = test.series();
  const double limit = p.run.maxStrain * test.specimenHeight();
  EXPECT_EQ(test.specimenHeight(), 0.04);
  // The first row at or past the limit: the row before is short of it.
  ASSERT_GE(s.rowCount(), 2u);
  EXPECT_GE(s.last(channel::kDisplacement), limit);
  EXPECT_LT(s.at(s.rowCount() - 2, channel::kDisplacement), limit);
  // No row's load fell below 0.7 of the largest before it after a bond had broken.
  const std::size_t breaks = s.channel(channel::kBrokenBars);
  double largest = s.at(0, channel::kLoad);
  for (std::size_t r = 1; r < s.rowCount(); ++r) {
    if (s.at(r, breaks) > 0.0) {
      EXPECT_GE(s.at(r, channel::kLoad), LabTest::kPostPeakFraction * largest) << "row " << r;
    }
    largest = std::max(largest, s.at(r, channel::kLoad));
  }
  const nlohmann::json summary = makeSummary(test, RunFigures{}, nlohmann::json::object(), 0);
  EXPECT_EQ(summary["peak_reached"], false);
  EXPECT_EQ(summary["stress_at_end_Pa"].get<double>(), s.last(channel::kStress));
  EXPECT_EQ(summary["lateral_stress_at_end_Pa"].get<double>(), s.last(channel::kStressLat));
  EXPECT_EQ(summary["load_at_end_N"].get<double>(), s.last(channel::kLoad));
  for (const char* key :
       {"strength_Pa", "peak_stress_Pa", "peak_load_N", "lateral_stress_at_peak_Pa", "strain_at_peak"}) {
    EXPECT_FALSE(summary.contains(key)) << key;
  }
  std::printf("equal biaxial, 4 cm: stress at the limit (%.4g m) %.2f MPa, lateral %.2f MPa, %zu breaks\n",
              limit, 1e-6 * s.last(channel::kStress), 1e-6 * s.last(channel::kStressLat),
              test.system().breaks.size());
}

TEST(StrainLimit, RunThatPeaksEndsAsWithoutALimit) {
  SimulationParameters p = testing::smallCompressionParameters();
  p.loading.velocity = 1.0;
  LabTest reference(p, generateSpecimen(p.specimen));
  runToEnd(reference);
  ASSERT_EQ(reference.endReason(), EndReason::Collapse);
  ASSERT_TRUE(reference.peaked());
  const Series& s = reference.series();
  // The first row after the peak below 0.7 of it: where the run counts as peaked.
  std::size_t first = reference.peakRow() + 1;
  while (s.at(first, channel::kLoad) >= LabTest::kPostPeakFraction * reference.atPeak(channel::kLoad))
    ++first;
  ASSERT_LT(first + 1, s.rowCount()) << "the collapse comes later than the peaked row";
  const double height = reference.specimenHeight();

  SimulationParameters atPeaked = p;
  atPeaked.run.maxStrain = s.at(first, channel::kDisplacement) / height;
  LabTest limited(atPeaked, generateSpecimen(atPeaked.specimen));
  runToEnd(limited);
  EXPECT_EQ(limited.endReason(), EndReason::Collapse);
  ASSERT_EQ(limited.series().rowCount(), s.rowCount());
  EXPECT_TRUE(sameRows(limited.series(), s, s.rowCount()));
  const nlohmann::json summary = makeSummary(limited, RunFigures{}, nlohmann::json::object(), 0);
  EXPECT_EQ(summary["peak_reached"], true);
  EXPECT_EQ(summary["strength_Pa"].get<double>(), reference.atPeak(channel::kStress));

  SimulationParameters before = p;
  before.run.maxStrain = s.at(first - 1, channel::kDisplacement) / height;
  LabTest early(before, generateSpecimen(before.specimen));
  runToEnd(early);
  EXPECT_EQ(early.endReason(), EndReason::NoPeakByMaxStrain);
  ASSERT_EQ(early.series().rowCount(), first);
  EXPECT_TRUE(sameRows(early.series(), s, first));
}

}  // namespace
}  // namespace polycrack

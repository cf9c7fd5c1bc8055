// The biaxial test's lateral servos (experiments/biaxial, model/body.hpp): under proportional
// loading the lateral compressive stress stays at loading.stress_ratio times the axial one
// within 2 % once reached (from a tenth of the peak to the peak, every series row); with a
// constant loading.lateral_pressure the axial platen waits until the confinement is reached,
// and the lateral stress then stays within 2 % of it up to the peak. A 4 cm square of 4 mm
// particles (100) of the default material at 0.2 m/s (the peak after some thirty wave transits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "polycrack/experiments/biaxial.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/small_run.hpp"

namespace polycrack {
namespace {

SimulationParameters biaxialParameters() { return testing::smallBiaxialParameters(); }

TEST(BiaxialServo, LateralStressFollowsTheAxialOneInProportion) {
  SimulationParameters p = biaxialParameters();
  p.loading.stressRatio = 0.5;
  LabTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  ASSERT_TRUE(test.hasPeak());
  const Series& s = test.series();
  const std::vector<double> axial = s.column(channel::kStress), lateral = s.column(channel::kStressLat);
  const double peak = test.atPeak(channel::kStress);
  double worst = 0.0;
  int rows = 0;
  for (std::size_t r = 0; r <= test.peakRow(); ++r) {
    if (axial[r] < 0.1 * peak) continue;
    worst = std::max(worst, std::abs(lateral[r] / axial[r] / 0.5 - 1.0));
    ++rows;
  }
  std::printf("biaxial 0.5: peak %.2f MPa, lateral %.2f MPa; %d rows from 10 %% to the peak, largest deviation "
              "of the ratio %.2f %%\n",
              1e-6 * peak, 1e-6 * test.atPeak(channel::kStressLat), rows, 100.0 * worst);
  EXPECT_GE(rows, 10);
  EXPECT_LT(worst, 0.02);
  // The lateral platens moved out and pressed (compressive lateral stress).
  EXPECT_GT(test.atPeak(channel::kStressLat), 0.0);
}

TEST(BiaxialServo, ConstantConfinementIsReachedBeforeTheAxialLoading) {
  SimulationParameters p = biaxialParameters();
  p.loading.lateralPressure = 5e6;  // 5 MPa
  LabTest test(p, generateSpecimen(p.specimen));
  const std::size_t upper = test.bodyIndex(BiaxialExperiment::kUpperPlaten);
  // The axial platen stands still until the lateral stress of a row is within 0.5 % of 5 MPa.
  std::size_t startRow = 0;
  while (test.advance()) {
    const Series& s = test.series();
    if (startRow == 0 && test.system().bodies[upper].control.velocity.y != 0.0) {
      startRow = s.rowCount();
      EXPECT_NEAR(s.last(channel::kStressLat), 5e6, 0.005 * 5e6);
      EXPECT_EQ(s.last(channel::kDisplacement), 0.0) << "the axial platen waited";
    }
  }
  ASSERT_GT(startRow, 0u) << "the confinement was reached";
  const Series& s = test.series();
  double worst = 0.0;
  for (std::size_t r = startRow; r <= test.peakRow(); ++r) {
    worst = std::max(worst, std::abs(s.at(r, channel::kStressLat) / 5e6 - 1.0));
  }
  std::printf("confinement 5 MPa reached after %zu rows; peak %.2f MPa; largest deviation %.2f %%\n", startRow,
              1e-6 * test.atPeak(channel::kStress), 100.0 * worst);
  EXPECT_GT(test.peakRow(), startRow);
  EXPECT_LT(worst, 0.02);
}

}  // namespace
}  // namespace polycrack

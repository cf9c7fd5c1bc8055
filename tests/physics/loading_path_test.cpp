// Loading paths (loading.displacement_path, experiments/loading_path.hpp): the moving body
// travels to each target in turn at loading.velocity and then loads on as without a path.
// - pathVelocity against its closed form: from 0, a target d is reached after ceil(d / (v dt))
//   steps, every speed within v, the arrival exact to rounding, a target equal to the travel
//   passed over;
// - every test kind follows a path: with a row per step, the row where the segment changes from k
//   to k + 1 has the travel d_k (to 1e-12 of it), and every row of segment k lies between d_{k-1}
//   and d_k; the biaxial test's lateral servos keep their law (lateral over axial stress at
//   loading.stress_ratio within 2 % on the loading branch);
// - an elastic specimen unloaded before any break (the small quick specimen to a quarter of its
//   peak travel and back to 0): the load at zero travel is zero within 2 % of the load at the turn,
//   the residual displacement within 2 % of the turn's travel, and the unloading stiffness equals
//   the loading one within 5 % (linear elasticity: one straight line both ways);
// - a damaged specimen (unloaded on the falling branch past the peak) reloads with a stiffness below
//   90 % of the virgin one;
// - a checkpoint in the middle of a path resumes bit for bit (series, breaks, segment).
#include "polycrack/experiments/loading_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "polycrack/analysis/linear_fit.hpp"
#include "polycrack/config/config_keys.hpp"
#include "polycrack/core/binary_stream.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/small_run.hpp"

namespace polycrack {
namespace {

void runToEnd(LabTest& test) {
  while (test.advance()) {
  }
}

TEST(LoadingPath, VelocityReachesEachTargetInTheClosedFormNumberOfSteps) {
  const double v = 0.1, dt = 1.0e-8, reach = v * dt;  // 1e-9 m per step
  const std::vector<double> path{2.55e-8, 1.03e-8, 4.0e-8};
  double u = 0.0;
  std::size_t segment = 0;
  std::vector<int> arrival;  // the step after which target k is reached
  for (int n = 1; n <= 200 && segment < path.size(); ++n) {
    const PathVelocity next = pathVelocity(path, segment, u, v, dt);
    EXPECT_LE(std::abs(next.speed), v * (1.0 + 1e-15)) << "step " << n;
    u += next.speed * dt;
    if (next.segment != segment) {
      ASSERT_EQ(next.segment, segment + 1);
      EXPECT_NEAR(u, path[segment], 1e-23) << "target " << segment;
      arrival.push_back(n);
    }
    segment = next.segment;
  }
  ASSERT_EQ(arrival.size(), path.size());
  // ceil(distance / (v dt)) steps to each target from the one before.
  int expected = 0;
  double from = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    expected += static_cast<int>(std::ceil(std::abs(path[k] - from) / reach));
    from = path[k];
    EXPECT_EQ(arrival[k], expected) << "target " << k;
  }
  EXPECT_EQ(arrival, (std::vector<int>{26, 42, 72}));
  // After the last target: the test's own loading.
  const PathVelocity after = pathVelocity(path, path.size(), u, v, dt);
  EXPECT_EQ(after.speed, v);
  EXPECT_EQ(after.segment, path.size());
  // A target equal to the travel is passed over: the step goes on to the next one.
  const std::vector<double> repeated{1.0e-8, 1.0e-8, 0.0};
  const PathVelocity skip = pathVelocity(repeated, 1, 1.0e-8, v, dt);
  EXPECT_EQ(skip.segment, 2u);
  EXPECT_EQ(skip.speed, -v);
  EXPECT_EQ(pathDirection(path, 0), 1.0);
  EXPECT_EQ(pathDirection(path, 1), -1.0);
  EXPECT_EQ(pathDirection(path, 2), 1.0);
  EXPECT_EQ(pathDirection(path, 3), 1.0);
}

// The rows of a run with a row per step, checked against the path.
void expectPathFollowed(const LabTest& test, const std::vector<double>& path) {
  const Series& s = test.series();
  ASSERT_TRUE(s.hasChannel(channel::kPathSegment));
  std::size_t changes = 0;
  for (std::size_t r = 0; r < s.rowCount(); ++r) {
    const auto segment = static_cast<std::size_t>(s.at(r, channel::kPathSegment));
    const double travel = s.at(r, channel::kDisplacement);
    if (segment < path.size()) {
      const double from = segment == 0 ? 0.0 : path[segment - 1], to = path[segment];
      EXPECT_GE(travel, std::min(from, to) - 1e-12 * to) << "row " << r;
      EXPECT_LE(travel, std::max(from, to) + 1e-12 * to) << "row " << r;
      EXPECT_EQ(s.at(r, channel::kPathDirection), to >= from ? 1.0 : -1.0) << "row " << r;
    }
    if (r > 0 && segment != static_cast<std::size_t>(s.at(r - 1, channel::kPathSegment))) {
      ASSERT_EQ(segment, static_cast<std::size_t>(s.at(r - 1, channel::kPathSegment)) + 1);
      EXPECT_NEAR(travel, path[segment - 1], 1e-12 * path[segment - 1]) << "row " << r;
      ++changes;
    }
  }
  EXPECT_EQ(changes, path.size());
}

struct KindCase {
  TestKind kind;
  double size;  // [m] width and height, or the diameter
};

class PathForEveryTest : public ::testing::TestWithParam<KindCase> {};

TEST_P(PathForEveryTest, TravelMeetsEveryTarget) {
  const KindCase c = GetParam();
  SimulationParameters p;
  p.test.kind = c.kind;
  p.specimen.particleSize = 0.005;
  p.specimen.seed = 3;
  p.specimen.width = c.kind == TestKind::Bending ? 3.0 * c.size : c.size;
  p.specimen.height = c.size;
  p.specimen.diameter = c.size;
  if (c.kind == TestKind::Bending) p.specimen.notchDepth = 0.2 * c.size;
  if (c.kind == TestKind::Biaxial) p.loading.stressRatio = 0.5;
  // The biaxial servos follow at the speed their tau is set for (experiments/biaxial.cpp).
  p.loading.velocity = c.kind == TestKind::Biaxial ? 0.2 : 1.0;
  p.output.every = 1;
  p.run.maxDisplacement = c.kind == TestKind::Biaxial ? 5.0e-5 : 2.0e-5;
  p.loading.displacementPath = {1.0e-5, 0.4e-5, 1.2e-5};
  LabTest test(p, generateSpecimen(p.specimen));
  runToEnd(test);
  EXPECT_EQ(test.endReason(), EndReason::MaxDisplacement) << endReasonName(test.endReason());
  expectPathFollowed(test, p.loading.displacementPath);
  if (c.kind == TestKind::Biaxial) {
    // The servos keep their law: on the loading after the path, once the reversals have settled
    // (from 3e-5 m of travel on, 1.8e-5 m beyond the largest target), the lateral stress is 0.5 x
    // the axial one within 2 % (as without a path, tests/physics/biaxial_servo_test).
    const Series& s = test.series();
    int rows = 0;
    double worst = 0.0;
    for (std::size_t r = 0; r < s.rowCount(); ++r) {
      if (s.at(r, channel::kPathSegment) < 3.0 || s.at(r, channel::kDisplacement) < 3.0e-5) continue;
      worst = std::max(worst, std::abs(s.at(r, channel::kStressLat) / s.at(r, channel::kStress) / 0.5 - 1.0));
      ++rows;
    }
    std::printf("biaxial after the path: %d rows, largest deviation of the ratio %.2f %%\n", rows,
                100.0 * worst);
    EXPECT_GT(rows, 10);
    EXPECT_LT(worst, 0.02);
  }
}

INSTANTIATE_TEST_SUITE_P(kinds, PathForEveryTest,
                         ::testing::Values(KindCase{TestKind::Compression, 0.04},
                                           KindCase{TestKind::Tension, 0.04},
                                           KindCase{TestKind::Bending, 0.03},
                                           KindCase{TestKind::Brazilian, 0.04},
                                           KindCase{TestKind::Biaxial, 0.04}),
                         [](const ::testing::TestParamInfo<KindCase>& info) {
                           return std::string(testKindName(info.param.kind));
                         });

// Load over travel of the rows of one segment whose load lies within [low, high] x `reference`.
double segmentStiffness(const Series& s, double segment, double low, double high, double reference) {
  std::vector<double> x, y;
  for (std::size_t r = 0; r < s.rowCount(); ++r) {
    const double f = s.at(r, channel::kLoad);
    if (s.at(r, channel::kPathSegment) != segment || f < low * reference || f > high * reference) continue;
    x.push_back(s.at(r, channel::kDisplacement));
    y.push_back(f);
  }
  const LinearFit fit = fitLine(x, y);
  return fit.valid() && x.size() >= 5 ? fit.slope : std::nan("");
}

TEST(LoadingPath, ElasticUnloadingReturnsToZeroLoadAtZeroTravel) {
  SimulationParameters p = testing::smallCompressionParameters();
  p.loading.velocity = 0.1;
  p.output.every = 20;
  const double turn = 2.5e-5;  // a quarter of the travel at the peak (about 1e-4 m on 4 cm)
  p.loading.displacementPath = {turn, 0.0};
  p.run.maxDisplacement = 3.0e-5;
  LabTest test(p, generateSpecimen(p.specimen));
  runToEnd(test);
  ASSERT_EQ(test.system().breaks.size(), 0u) << "the specimen must stay elastic";
  const Series& s = test.series();
  std::size_t back = 0;  // the first row after the unloading (segment 2): the travel is 0 there
  while (back < s.rowCount() && s.at(back, channel::kPathSegment) < 2.0) ++back;
  ASSERT_LT(back, s.rowCount());
  const std::vector<PathCycle> cycles = pathCycles(s, p.loading.displacementPath, test.emission().events());
  ASSERT_EQ(cycles.size(), 1u);
  EXPECT_TRUE(std::isnan(cycles[0].felicityRatio)) << "no break, no event, no onset";
  const double peakLoad = cycles[0].peakLoad;
  ASSERT_GT(peakLoad, 0.0);
  // The row at the end of the unloading: at most one output interval of travel past zero.
  const double rowTravel = p.loading.velocity * test.system().timeStep * static_cast<double>(p.output.every);
  EXPECT_LE(s.at(back, channel::kDisplacement), rowTravel * (1.0 + 1e-9));
  EXPECT_LT(std::abs(s.at(back - 1, channel::kLoad)), 0.02 * peakLoad);
  EXPECT_LT(std::abs(cycles[0].residualDisplacement), 0.02 * turn);
  const double loading = segmentStiffness(s, 0.0, 0.2, 0.9, peakLoad);
  const double unloading = segmentStiffness(s, 1.0, 0.2, 0.9, peakLoad);
  std::printf(
      "elastic cycle to %.3g m: peak %.4g N, loading %.5g N/m, unloading %.5g N/m, residual %.3g m, "
      "load at zero travel %.3g N\n",
      turn, peakLoad, loading, unloading, cycles[0].residualDisplacement, s.at(back - 1, channel::kLoad));
  EXPECT_NEAR(unloading / loading, 1.0, 0.05);
}

TEST(LoadingPath, DamagedSpecimenReloadsSofterThanTheVirginOne) {
  SimulationParameters p = testing::smallCompressionParameters();
  p.loading.velocity = 0.2;
  p.output.every = 20;
  // Past the peak (2.27e-4 m, 201 kN) onto the falling branch (the first drop, to 114 kN and 39
  // broken bonds), back to zero travel, and on to the end.
  p.loading.displacementPath = {2.45e-4, 0.0};
  LabTest test(p, generateSpecimen(p.specimen));
  runToEnd(test);
  const Series& s = test.series();
  const std::vector<PathCycle> cycles = pathCycles(s, p.loading.displacementPath, test.emission().events());
  ASSERT_EQ(cycles.size(), 1u);
  const double virgin = virginStiffness(s, p.loading.displacementPath);
  std::printf(
      "damaged cycle: peak of the run %.4g N, turn %.4g N, %zu breaks at the end; virgin %.5g N/m, "
      "unloading %.5g N/m (%.3f), reloading %.5g N/m (%.3f), residual %.3g m; %s\n",
      test.atPeak(channel::kLoad), cycles[0].peakLoad, test.system().breaks.size(), virgin,
      cycles[0].unloadingStiffness, cycles[0].unloadingStiffness / virgin, cycles[0].reloadingStiffness,
      cycles[0].reloadingStiffness / virgin, cycles[0].residualDisplacement, endReasonName(test.endReason()));
  ASSERT_GT(test.system().breaks.size(), 0u);
  ASSERT_TRUE(std::isfinite(virgin) && std::isfinite(cycles[0].reloadingStiffness));
  EXPECT_LT(cycles[0].reloadingStiffness, 0.9 * virgin);
  EXPECT_LT(cycles[0].unloadingStiffness, 0.9 * virgin);
  // The damaged specimen emits on reloading below its previous maximum, the peak (the Felicity
  // ratio below 1): it collapses on the reloading at a load under the peak's.
  std::printf("Felicity ratio %.4g (onset %.4g N, previous maximum %.4g N)\n", cycles[0].felicityRatio,
              cycles[0].emissionOnsetLoad, cycles[0].previousMaxLoad);
  EXPECT_EQ(cycles[0].previousMaxLoad, test.atPeak(channel::kLoad));
  EXPECT_GT(cycles[0].felicityRatio, 0.0);
  EXPECT_LT(cycles[0].felicityRatio, 1.0);
  // The run went on after the path to its collapse, beyond the path's largest target.
  EXPECT_EQ(test.endReason(), EndReason::Collapse);
  EXPECT_GT(test.series().last(channel::kDisplacement), 2.45e-4);
}

TEST(LoadingPath, ResumeInTheMiddleOfThePathIsBitIdentical) {
  SimulationParameters p = testing::smallCompressionParameters();
  p.loading.velocity = 1.0;
  p.output.every = 10;
  p.run.maxDisplacement = 2.0e-4;
  p.loading.displacementPath = {6.0e-5, 2.0e-5, 1.5e-4, 1.0e-4};
  const Specimen specimen = generateSpecimen(p.specimen);
  LabTest whole(p, specimen);
  runToEnd(whole);

  LabTest first(p, specimen);
  while (first.pathSegment() < 2 && first.advance()) {
  }
  ASSERT_EQ(first.pathSegment(), 2u);
  std::string bytes;
  BinaryWriter out(&bytes);
  first.saveState(out);
  LabTest resumed(p, specimen);
  BinaryReader in(bytes, "test state");
  resumed.loadState(in);
  EXPECT_EQ(resumed.pathSegment(), 2u);
  runToEnd(resumed);
  ASSERT_EQ(resumed.series().rowCount(), whole.series().rowCount());
  for (std::size_t r = 0; r < whole.series().rowCount(); ++r) {
    const auto a = whole.series().row(r), b = resumed.series().row(r);
    ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << "row " << r;
  }
  EXPECT_EQ(resumed.system().breaks.size(), whole.system().breaks.size());
  EXPECT_EQ(resumed.pathSegment(), whole.pathSegment());
  EXPECT_EQ(resumed.endReason(), whole.endReason());
}

}  // namespace
}  // namespace polycrack

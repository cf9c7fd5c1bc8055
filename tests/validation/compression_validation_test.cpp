// Validation (issue 9, docs/validation.md): fast versions of the report's checks on small, coarse
// specimens with the documented default material (beams, docs/model.md "Calibration"), loaded
// like the paper's cube (0.1 m/s, lower platen fixed) to collapse, in-process:
//   - the lateral/longitudinal strain ratio is flat up to 70 % of the peak and rises after it
//     (paper Fig. 4);
//   - few bars break before 80 % of the peak, most after it (paper Fig. 5);
//   - the peak stress scatters little between seeds (paper section 3: "a few percent");
//   - the peak stress does not depend on the particle size (Beckmann et al. 2012);
//   - platens with static friction (their tangential springs) hold the end faces back: a lower
//     elastic strain ratio at high friction, hardly any change at low friction.
// The full-size numbers (10 cm cube, 2.0 / 1.4 / 1.0 mm) come from scripts/validate.
//
// The specimen: 8 cm x 8 cm, 10 cm thick, 5 mm particles (256 particles, H/a = 16). The cost of a
// run grows as (H/a)^3 (particles x steps to the peak), so this is about a third of the quick
// example's 10 cm at 5 mm. Every bound below was set from measured values with a margin stated
// beside it; docs/validation.md lists the measurements. CPU time on one core (RelWithDebInfo):
// about 8 s, 30 s, 35 s and 25 s for the four tests (100 s in all); the group carries the ctest label
// `slow`.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

struct Outcome {
  double peakStress = 0.0;        // [Pa]
  double strainAtPeak = 0.0;      // band gauge, positive in compression [-]
  double ratioReference = 0.0;    // mean strain ratio between 20 % and 40 % of the peak
  double ratioDeviation70 = 0.0;  // largest |ratio / reference - 1| between 20 % and 70 %
  double ratioPostPeakMax = 0.0;  // largest ratio after the peak while the load >= 30 % of it
  double breaksBefore80 = 0.0;    // fraction of the final breaks on the rising branch below 80 %
  std::size_t breaks = 0;
  std::size_t particles = 0;
  EndReason end = EndReason::Running;
  double seconds = 0.0;
};

// The specimen and the run control only; the material is the default.
SimulationParameters validationParameters(double size, double particleSize, std::uint64_t seed) {
  SimulationParameters p;
  p.specimen.width = size;
  p.specimen.height = size;
  p.specimen.particleSize = particleSize;
  p.specimen.seed = seed;
  p.output.every = 100;  // about 300 rows to the collapse: the ratio curve is well resolved
  p.run.threads = 1;
  return p;
}

Outcome runToCollapse(const SimulationParameters& p) {
  const auto start = std::chrono::steady_clock::now();
  LabTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  Outcome o;
  o.end = test.endReason();
  o.particles = test.system().particleCount();
  const Series& series = test.series();
  const std::vector<double> load = series.column(channel::kLoad), ratio = series.column(channel::kStrainRatio);
  const std::size_t peakRow = test.peakRow();
  const double peak = load[peakRow];
  o.peakStress = test.atPeak(channel::kStress);
  o.strainAtPeak = -test.atPeak(channel::kStrainLong);
  double sum = 0.0;
  int n = 0;
  for (std::size_t r = 0; r <= peakRow; ++r) {
    const double f = load[r] / peak;
    if (f >= 0.2 && f <= 0.4 && std::isfinite(ratio[r])) {
      sum += ratio[r];
      ++n;
    }
  }
  o.ratioReference = n > 0 ? sum / n : NAN;
  for (std::size_t r = 0; r <= peakRow; ++r) {
    const double f = load[r] / peak;
    if (f >= 0.2 && f <= 0.7 && std::isfinite(ratio[r])) {
      o.ratioDeviation70 =
          std::max(o.ratioDeviation70, std::abs(ratio[r] / o.ratioReference - 1.0));
    }
  }
  for (std::size_t r = peakRow + 1; r < load.size(); ++r) {
    if (load[r] >= 0.3 * peak && std::isfinite(ratio[r])) {
      o.ratioPostPeakMax = std::max(o.ratioPostPeakMax, ratio[r]);
    }
  }
  const std::vector<BondBreak>& breaks = test.system().breaks;
  o.breaks = breaks.size();
  std::size_t early = 0;
  for (const BondBreak& b : breaks) {
    if (static_cast<double>(b.step) <= test.atPeak(channel::kStep) && b.load < 0.8 * peak) ++early;
  }
  o.breaksBefore80 = o.breaks > 0 ? static_cast<double>(early) / static_cast<double>(o.breaks) : 1.0;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "size %.3g m, a = %.3g m, seed %llu: %zu particles, peak %.2f MPa at %.3f per mille, ratio %.3f "
      "(flat within %.1f %% to 70 %%), post-peak max %.2f, breaks %zu (%.1f %% below 80 %% of the peak), "
      "end %s, %.1f s\n",
      p.specimen.width, p.specimen.particleSize, static_cast<unsigned long long>(p.specimen.seed),
      o.particles, o.peakStress / 1e6, 1000.0 * o.strainAtPeak, o.ratioReference, 100.0 * o.ratioDeviation70,
      o.ratioPostPeakMax, o.breaks, 100.0 * o.breaksBefore80, endReasonName(o.end), o.seconds);
  return o;
}

constexpr double kSize = 0.08;       // [m]
constexpr double kParticle = 0.005;  // [m]

// One run: the shapes of the ratio curve (Fig. 4) and of the damage curve (Fig. 5), and the
// calibrated material's strength and strain at the peak (docs/model.md "Calibration").
TEST(Validation, RatioFlatBeforeAndRisingAfterThePeakAndDamageLate) {
  const Outcome o = runToCollapse(validationParameters(kSize, kParticle, 1));
  EXPECT_EQ(o.end, EndReason::Collapse);
  // Strength of normal concrete and a strain at peak of a few per mille (20-60 MPa, 1.5-3 per
  // mille; measured 40.0 MPa at 2.29 per mille).
  EXPECT_GT(o.peakStress, 20e6);
  EXPECT_LT(o.peakStress, 60e6);
  EXPECT_GT(o.strainAtPeak, 1.5e-3);
  EXPECT_LT(o.strainAtPeak, 3.0e-3);
  // The elastic ratio in the laboratory band widened to 0.15-0.25 (measured 0.186).
  EXPECT_GT(o.ratioReference, 0.15);
  EXPECT_LT(o.ratioReference, 0.25);
  // Flat within 5 % up to 70 % of the peak (measured 0.2 %; the issue asks for 15 %).
  EXPECT_LT(o.ratioDeviation70, 0.05);
  // Past 0.5 after the peak (measured 10.3).
  EXPECT_GT(o.ratioPostPeakMax, 0.5);
  // Damage late: under 10 % of the final broken bars break before 80 % of the peak (measured
  // 0 of 163).
  EXPECT_GT(o.breaks, 0u);
  EXPECT_LT(o.breaksBefore80, 0.10);
}

// Four lattices that differ only in the seed: the peak stresses scatter little.
TEST(Validation, PeakScatterBetweenSeedsIsSmall) {
  std::vector<double> peaks;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Outcome o = runToCollapse(validationParameters(kSize, kParticle, seed));
    EXPECT_EQ(o.end, EndReason::Collapse) << "seed " << seed;
    peaks.push_back(o.peakStress);
  }
  double mean = 0.0;
  for (double v : peaks) mean += v / static_cast<double>(peaks.size());
  double variance = 0.0;
  for (double v : peaks) variance += (v - mean) * (v - mean) / static_cast<double>(peaks.size() - 1);
  const double cv = std::sqrt(variance) / mean;
  const double range =
      (*std::max_element(peaks.begin(), peaks.end()) - *std::min_element(peaks.begin(), peaks.end())) / mean;
  std::printf("peak stress over 4 seeds: mean %.2f MPa, coefficient of variation %.1f %%, range %.1f %%\n",
              mean / 1e6, 100.0 * cv, 100.0 * range);
  // Measured: 40.0, 34.9, 46.3, 35.5 MPa, coefficient of variation 13.5 %, range 29.1 % (the
  // Euler-Bernoulli default gave 8.0 % and 18.1 %; the quick example's 400 particles, seeds 1-4,
  // give 7.5 % with the Timoshenko default and gave 8.0 % before). With 4 seeds the estimate of
  // the coefficient of variation is itself uncertain by about 40 % and the range of four samples
  // reaches 3.6 standard deviations one time in twenty, hence the bounds 16 % (twice the 8 % of
  // 400 particles) and 40 %: they catch a doubled scatter, not a fluctuation. (At 1.4 mm, 20
  // times the particles, the scatter is expected near 8 % / sqrt(20) = 2 %: docs/validation.md.)
  EXPECT_LT(cv, 0.16);
  EXPECT_LT(range, 0.40);
}

// Two particle sizes on the same specimen, two seeds each: the mean peaks agree.
TEST(Validation, PeakIndependentOfParticleSize) {
  double mean[2] = {0.0, 0.0};
  const double sizes[2] = {kParticle, 0.004};
  for (int k = 0; k < 2; ++k) {
    for (std::uint64_t seed : {1u, 2u}) {
      const Outcome o = runToCollapse(validationParameters(kSize, sizes[k], seed));
      EXPECT_EQ(o.end, EndReason::Collapse) << "a = " << sizes[k] << ", seed " << seed;
      mean[k] += 0.5 * o.peakStress;
    }
  }
  const double difference = std::abs(mean[1] / mean[0] - 1.0);
  std::printf("mean peak stress: %.2f MPa (a = 5 mm), %.2f MPa (a = 4 mm), difference %.1f %%\n",
              mean[0] / 1e6, mean[1] / 1e6, 100.0 * difference);
  // Measured: 37.5 MPa (5 mm) and 37.6 MPa (4 mm), 0.4 % apart. The seed scatter (above) leaves a
  // mean of two seeds uncertain by about 6 %, so the bound is 10 %: a strength that grew as
  // a^-1/2 (a size effect of the lattice) would differ by 11 %.
  EXPECT_LT(difference, 0.10);
}

// The platens' tangential springs (docs/model.md section 4) against the paper's viscous law,
// which has no static friction and leaves the end faces free whatever mu is.
TEST(Validation, PlatenSpringsHoldTheEndFacesBack) {
  const SimulationParameters viscous = validationParameters(kSize, kParticle, 1);
  SimulationParameters low = viscous, high = viscous;
  low.loading.platenShearStiffness = high.loading.platenShearStiffness = 7.5e9;
  low.loading.platenFriction = 0.02;
  high.loading.platenFriction = 0.6;
  const Outcome free = runToCollapse(viscous), slippery = runToCollapse(low), rough = runToCollapse(high);
  for (const Outcome* o : {&free, &slippery, &rough}) EXPECT_EQ(o->end, EndReason::Collapse);
  std::printf("elastic strain ratio: viscous law %.3f, springs with mu 0.02 %.3f, with mu 0.6 %.3f\n",
              free.ratioReference, slippery.ratioReference, rough.ratioReference);
  // Held end faces expand less: at mu = 0.6 the ratio is at least 10 % below the viscous law's
  // (measured here 0.151 against 0.186, -19 %; full size, 2.0 mm: docs/validation.md).
  EXPECT_LT(rough.ratioReference, 0.9 * free.ratioReference);
  // At mu = 0.02 the springs slide early: within 10 % of the viscous law (measured 0.175, -5.9 %;
  // 2.0 mm: docs/validation.md).
  EXPECT_NEAR(slippery.ratioReference, free.ratioReference, 0.1 * free.ratioReference);
}

}  // namespace
}  // namespace polycrack

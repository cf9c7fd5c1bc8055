// analysis/emission: the clustering of breaks into events against hand-made sequences with known
// events, the moment tensor's scalar moment, magnitude and source type against closed forms, and
// Aki's b-value on synthetic Gutenberg-Richter samples of known b (docs/emission.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/core/rng.hpp"

namespace polycrack {
namespace {

BondBreak breakAt(double time, Vec2 at, double energy = 1.0) {
  BondBreak b;
  b.time = time;
  b.midpoint = at;
  b.energy = energy;
  b.force = {1.0, 0.0};  // a unit tension along x on a unit chord: the dipole diag(1, 0)
  b.chord = {1.0, 0.0};
  return b;
}

// r_c = 1 m, T_c = 1 s; times and places exact in binary.
TEST(EventCatalogue, ClustersBreaksWithinTheWindowAndChainsAlongACrack) {
  EventCatalogue catalogue({1.0, 1.0});
  const std::vector<BondBreak> breaks{
      breakAt(0.0, {0.0, 0.0}),    // event 0
      breakAt(0.5, {0.75, 0.0}),   // 0.75 m, 0.5 s from break 0: event 0
      breakAt(1.25, {1.5, 0.0}),   // 0.75 m, 0.75 s from break 1 (1.5 m from break 0): event 0, chained
      breakAt(1.5, {5.0, 0.0}),    // 3.5 m from every break: event 1
      breakAt(2.5, {1.5, 0.0}),    // on break 2's place but 1.25 s later: event 2
      breakAt(2.5, {5.5, 0.0}),    // 0.5 m and exactly T_c = 1 s after break 3: event 1
      breakAt(2.5, {5.5, 1.0}),    // exactly r_c from break 5: event 1
      breakAt(2.5, {8.0, 0.0}),    // event 3
  };
  catalogue.update(breaks);
  const std::vector<std::uint32_t> expected{0, 0, 0, 1, 2, 1, 1, 3};
  EXPECT_EQ(catalogue.eventOfBreak(), expected);
  const std::vector<EmissionEvent>& events = catalogue.events();
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].breaks, 3u);
  EXPECT_EQ(events[1].breaks, 3u);
  EXPECT_EQ(events[2].breaks, 1u);
  EXPECT_EQ(events[3].breaks, 1u);
  EXPECT_EQ(events[0].time, 0.0);
  EXPECT_EQ(events[0].lastTime, 1.25);
  EXPECT_EQ(events[1].time, 1.5);
  // Closed once T_c has passed since the last break.
  EXPECT_FALSE(catalogue.closed(events[0], 2.0));
  EXPECT_TRUE(catalogue.closed(events[0], 2.25));
  // Energy-weighted location of equal energies: the mean of the midpoints.
  EXPECT_DOUBLE_EQ(events[0].location().x, 0.75);
  EXPECT_DOUBLE_EQ(events[1].location().y, 1.0 / 3.0);
}

TEST(EventCatalogue, JoinsTheNearestEarlierBreakAndTheEarlierOfEquallyNearOnes) {
  EventCatalogue catalogue({1.0, 1.0});
  // Two events 1.5 m apart; a break 0.5 m from the first's and 1.0 m from the second's joins the
  // first; a break midway (0.75 m from both) joins the earlier break's event.
  const std::vector<BondBreak> breaks{breakAt(0.0, {0.0, 0.0}), breakAt(0.0, {1.5, 0.0}),
                                      breakAt(0.25, {0.5, 0.0}), breakAt(0.25, {0.75, 1.0})};
  catalogue.update(breaks);
  // Break 3 at (0.75, 1): from break 0 1.25 m, from break 1 1.25 m, from break 2 1.03 m: none.
  // Then a break at (0.75, 0): 0.25 m from break 2 (event 0), 0.75 m from break 1 (event 1).
  std::vector<BondBreak> more = breaks;
  more.push_back(breakAt(0.5, {0.75, 0.0}));
  more.push_back(breakAt(0.5, {3.0, 0.0}));
  more.push_back(breakAt(0.5, {2.25, 0.0}));  // 0.75 m from break 1 (event 1) and from break 5 (event 3)
  catalogue.update(more);
  const std::vector<std::uint32_t> expected{0, 1, 0, 2, 0, 3, 1};
  EXPECT_EQ(catalogue.eventOfBreak(), expected);
}

TEST(EventCatalogue, EnergyWeightedLocationAndSums) {
  EventCatalogue catalogue({1.0, 1.0});
  catalogue.update(std::vector<BondBreak>{breakAt(0.0, {0.0, 0.0}, 3.0), breakAt(0.0, {0.5, 0.5}, 1.0)});
  const EmissionEvent& e = catalogue.events().at(0);
  EXPECT_DOUBLE_EQ(e.energy, 4.0);
  EXPECT_DOUBLE_EQ(e.location().x, 0.125);  // (3 * 0 + 1 * 0.5) / 4
  EXPECT_DOUBLE_EQ(e.location().y, 0.125);
  EXPECT_DOUBLE_EQ(e.moment.xx, 2.0);  // two unit dipoles along x
  EXPECT_DOUBLE_EQ(e.moment.yy, 0.0);
  EXPECT_DOUBLE_EQ(e.scalarMoment(), std::sqrt(2.0));
}

// Fed row by row (every split of the sequence) or at once: the same events, bit for bit.
TEST(EventCatalogue, IncrementalUpdatesGiveTheEventsOfOnePass) {
  Rng rng(7);
  std::vector<BondBreak> breaks;
  double t = 0.0;
  for (int k = 0; k < 3000; ++k) {
    t += rng.uniform01() < 0.5 ? 0.0 : 0.3 * rng.uniform01();
    breaks.push_back(breakAt(t, {rng.uniform(0.0, 10.0), rng.uniform(0.0, 10.0)}, rng.uniform(0.5, 2.0)));
  }
  EventCatalogue whole({1.0, 1.0});
  whole.update(breaks);
  EventCatalogue rows({1.0, 1.0});
  for (std::size_t end = 0; end <= breaks.size(); end += 1 + end % 37) {
    rows.update(std::span<const BondBreak>(breaks.data(), end));
  }
  rows.update(breaks);
  ASSERT_EQ(rows.events().size(), whole.events().size());
  EXPECT_EQ(rows.eventOfBreak(), whole.eventOfBreak());
  for (std::size_t e = 0; e < whole.events().size(); ++e) {
    EXPECT_EQ(rows.events()[e].energyMoment, whole.events()[e].energyMoment);
    EXPECT_EQ(rows.events()[e].moment.xx, whole.events()[e].moment.xx);
  }
  std::size_t counted = 0;
  for (const EmissionEvent& e : whole.events()) counted += e.breaks;
  EXPECT_EQ(counted, breaks.size());
  EXPECT_GT(whole.events().size(), 100u);
  EXPECT_LT(whole.events().size(), breaks.size());
}

TEST(MomentTensor, ScalarMomentMagnitudeAndSourceType) {
  // M_w = 2/3 log10 M_0 - 6: 1e9 N m is M_w 0, 1 N m is -6, 1e-3 N m is -8.
  EXPECT_NEAR(momentMagnitude(1.0e9), 0.0, 1e-14);
  EXPECT_NEAR(momentMagnitude(1.0), -6.0, 1e-14);
  EXPECT_NEAR(momentMagnitude(1.0e-3), -8.0, 1e-14);
  EXPECT_TRUE(std::isnan(momentMagnitude(0.0)));
  // Double couple diag(+m, -m) turned by 45 degrees: [[0, m], [m, 0]], M_0 = m.
  EXPECT_DOUBLE_EQ(scalarMoment({0.0, 0.0, 2.5}), 2.5);
  EXPECT_DOUBLE_EQ(scalarMoment({2.5, -2.5, 0.0}), 2.5);
  // A force at phi to its chord: X = tan^2(phi / 2).
  for (double phiDeg : {0.0, 30.0, 60.0, 70.0, 80.0, 90.0}) {
    const double phi = phiDeg * std::numbers::pi / 180.0;
    const MomentTensor2 m = breakMomentTensor({std::cos(phi), std::sin(phi)}, {1.0, 0.0});
    EXPECT_NEAR(shearRatio(m), std::pow(std::tan(0.5 * phi), 2.0), 1e-12) << phiDeg;
  }
  EXPECT_EQ(sourceType(breakMomentTensor({1.0, 0.0}, {1.0, 0.0})), SourceType::Tensile);
  EXPECT_EQ(sourceType(breakMomentTensor({std::cos(1.22), std::sin(1.22)}, {1.0, 0.0})), SourceType::Mixed);  // X 0.49
  EXPECT_EQ(sourceType(breakMomentTensor({0.0, 1.0}, {1.0, 0.0})), SourceType::Shear);
  EXPECT_EQ(sourceType(breakMomentTensor({-1.0, 0.0}, {1.0, 0.0})),
            SourceType::Shear);  // a closing dipole, X = 2
  EXPECT_STREQ(sourceTypeName(SourceType::Mixed), "mixed");
}

TEST(MomentTensor, PureDipolesDoubleCouplesAndClosingSources) {
  // A pure tensile dipole m e e^T (any direction e): R = 1/2, X = 0, tensile; a pure double couple
  // diag(+m, -m) turned by any angle: R = 0, X = 1, shear; a closing dipole -m e e^T: R = -1/2,
  // X = 2, counted as shear.
  for (double thetaDeg : {0.0, 17.0, 45.0, 90.0, 133.0}) {
    const double t = thetaDeg * std::numbers::pi / 180.0, c = std::cos(t), s = std::sin(t), m = 3.7;
    const MomentTensor2 dipole{m * c * c, m * s * s, m * c * s};
    EXPECT_NEAR(shearRatio(dipole), 0.0, 1e-12) << thetaDeg;
    EXPECT_EQ(sourceType(dipole), SourceType::Tensile) << thetaDeg;
    const MomentTensor2 couple{m * (c * c - s * s), m * (s * s - c * c), 2.0 * m * c * s};
    EXPECT_NEAR(shearRatio(couple), 1.0, 1e-12) << thetaDeg;
    EXPECT_EQ(sourceType(couple), SourceType::Shear) << thetaDeg;
    const MomentTensor2 closing{-dipole.xx, -dipole.yy, -dipole.xy};
    EXPECT_NEAR(shearRatio(closing), 2.0, 1e-12) << thetaDeg;
    EXPECT_EQ(sourceType(closing), SourceType::Shear) << thetaDeg;
  }
  // A break whose force on the first particle makes phi > 90 deg with its chord (the bond pushed
  // its particles apart when it broke): X = (1 - 3 cos phi) / (1 - cos phi), in (1, 2].
  for (double phiDeg : {100.0, 120.0, 150.0, 180.0}) {
    const double phi = phiDeg * std::numbers::pi / 180.0;
    const MomentTensor2 m = breakMomentTensor({std::cos(phi), std::sin(phi)}, {1.0, 0.0});
    EXPECT_NEAR(shearRatio(m), (1.0 - 3.0 * std::cos(phi)) / (1.0 - std::cos(phi)), 1e-12) << phiDeg;
    EXPECT_EQ(sourceType(m), SourceType::Shear) << phiDeg;
  }
  // The limits: X = 0.4 at phi = 2 atan(sqrt(0.4)) = 64.62 deg, 0.6 at 75.52 deg.
  const auto at = [](double phiDeg) {
    const double phi = phiDeg * std::numbers::pi / 180.0;
    return sourceType(breakMomentTensor({std::cos(phi), std::sin(phi)}, {1.0, 0.0}));
  };
  EXPECT_EQ(at(64.6), SourceType::Tensile);
  EXPECT_EQ(at(64.65), SourceType::Mixed);
  EXPECT_EQ(at(75.5), SourceType::Mixed);
  EXPECT_EQ(at(75.55), SourceType::Shear);
}

// Gutenberg-Richter above M_min: M - M_min exponential of rate beta = b ln 10; binned to dM with
// M_min on a bin's lower edge, M_c is that bin's centre. Aki's estimate has the standard error
// b / sqrt(N) and, binned, the bias (beta dM / 2)^2 / 3 (0.4 % at b = 1, dM = 0.1); one sample
// must lie within 3 standard errors (a correct estimator fails that for 0.3 % of the seeds), the
// mean of many within 3 standard errors of the mean.
std::vector<double> gutenbergRichter(double b, double lowest, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> magnitudes(n);
  for (double& m : magnitudes) m = lowest - std::log(1.0 - rng.uniform01()) / (b * std::numbers::ln10);
  return magnitudes;
}

TEST(AkiBValue, RecoversTheBOfAGutenbergRichterSample) {
  std::uint64_t seed = 11;
  for (const double b : {1.0, 1.5, 0.8}) {
    const std::size_t n = 5000;
    const std::vector<double> sample = gutenbergRichter(b, -6.05, n, seed++);
    const BValueEstimate estimate = akiBValue(sample);
    EXPECT_NEAR(estimate.completeness, -6.0, 1e-12) << b;
    EXPECT_EQ(estimate.count, n);
    EXPECT_NEAR(estimate.b, b, 3.0 * b / std::sqrt(static_cast<double>(n))) << b;
    std::printf("b = %.2f: estimate %.4f, %.2f standard errors off\n", b, estimate.b,
                (estimate.b - b) / (b / std::sqrt(static_cast<double>(n))));
  }
  // Over many small samples the mean estimate lies within 3 standard errors of its mean.
  double sum = 0.0;
  const int samples = 400;
  for (int k = 0; k < samples; ++k) sum += akiBValue(gutenbergRichter(1.2, -0.05, 200, 100 + k)).b;
  EXPECT_NEAR(sum / samples, 1.2, 3.0 * 1.2 / std::sqrt(200.0 * samples));
  std::printf("b = 1.2: mean of %d estimates of N = 200: %.4f\n", samples, sum / samples);
}

TEST(AkiBValue, CompletenessByMaximumCurvatureSkipsAnIncompleteTail) {
  // Complete above -0.05; below it only a thin tail (2 % kept): M_c is the bin at 0, and the
  // estimate is that of the complete part.
  std::vector<double> sample = gutenbergRichter(1.0, -0.05, 4000, 3);
  const std::vector<double> below = gutenbergRichter(1.0, -1.05, 4000, 4);
  for (std::size_t k = 0; k < below.size(); k += 50) {
    if (below[k] < -0.05) sample.push_back(below[k]);
  }
  const BValueEstimate estimate = akiBValue(sample);
  EXPECT_NEAR(estimate.completeness, 0.0, 1e-12);
  EXPECT_EQ(estimate.count, 4000u);
  EXPECT_NEAR(estimate.b, 1.0, 3.0 / std::sqrt(4000.0));
  EXPECT_TRUE(std::isnan(akiBValue(std::vector<double>{1.0}).b));
  EXPECT_TRUE(std::isnan(akiBValue(std::vector<double>{}).b));
}

TEST(EventCatalogue, BValueOfTheLastClosedEventsNaNWhileTooFew) {
  EventCatalogue catalogue({1.0, 1.0});
  std::vector<BondBreak> breaks;
  for (int k = 0; k < 30; ++k) breaks.push_back(breakAt(2.0 * k, {0.0, 0.0}));
  catalogue.update(breaks);
  EXPECT_EQ(catalogue.events().size(), 30u);
  EXPECT_TRUE(std::isnan(catalogue.bValue(58.5, 30)));  // the last event (t = 58) is still open
  EXPECT_FALSE(std::isnan(catalogue.bValue(58.5, 29)));
}

}  // namespace
}  // namespace polycrack

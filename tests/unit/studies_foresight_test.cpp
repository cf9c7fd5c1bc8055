// The foresight study's scores (studies/foresight.hpp): the largest principal strain of the RVE
// strain tensor, against the closed forms of a diagonal tensor, pure shear and a rotated diagonal
// tensor R diag(e1, e2) R^T (whose largest eigenvalue is max(e1, e2) for any angle); the AE density
// of a constructed event set against its counts by hand, and its AUC for separable labels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/analysis/roc.hpp"
#include "polycrack/studies/foresight.hpp"

namespace polycrack {
namespace {

TEST(ForesightPrincipalStrain, DiagonalPureShearAndRotatedTensors) {
  EXPECT_DOUBLE_EQ(largestPrincipalStrain(1e-3, -2e-3, 0.0), 1e-3);
  EXPECT_DOUBLE_EQ(largestPrincipalStrain(-3e-3, -1e-3, 0.0), -1e-3);  // both compressive: the lesser
  EXPECT_NEAR(largestPrincipalStrain(0.0, 0.0, 7e-4), 7e-4, 1e-18);    // pure shear: eps_1 = eps_xy
  const double e1 = 2.5e-4, e2 = -1.9e-3;
  for (int k = 0; k < 24; ++k) {
    const double theta = k * std::numbers::pi / 24.0;
    const double c = std::cos(theta), s = std::sin(theta);
    const double xx = e1 * c * c + e2 * s * s, yy = e1 * s * s + e2 * c * c, xy = (e1 - e2) * c * s;
    EXPECT_NEAR(largestPrincipalStrain(xx, yy, xy), e1, 1e-18) << "theta = " << theta;
  }
}

// An event at `x` of unit energy (its location is x).
EmissionEvent eventAt(Vec2 x) {
  EmissionEvent e;
  e.breaks = 1;
  e.energy = 1.0;
  e.energyMoment = x;
  e.positionSum = x;
  return e;
}

TEST(ForesightEmissionDensity, CountsEventsWithinTheRadiusOverItsArea) {
  // Three events on the x axis at 0, 3 and 10 mm, one at (0, 5 mm); r = 5 mm, the circle's limit
  // inclusive.
  const double r = 5e-3;
  const std::vector<EmissionEvent> events = {eventAt({0.0, 0.0}), eventAt({3e-3, 0.0}), eventAt({10e-3, 0.0}),
                                             eventAt({0.0, 5e-3})};
  const std::vector<Vec2> points = {{0.0, 0.0}, {5e-3, 0.0}, {20e-3, 0.0}, {10e-3, 4e-3}, {0.0, 10e-3}};
  // By hand: (0, 0) sees 0, 3 mm and (0, 5 mm) at exactly r: 3; (5 mm, 0) sees 0 (at r), 3, 10 (at
  // r): 3; (20 mm, 0) none; (10, 4) mm sees 10 mm at 4 mm: 1; (0, 10 mm) sees (0, 5 mm) at r: 1.
  const double counts[] = {3, 3, 0, 1, 1};
  std::vector<double> density(points.size());
  eventDensity(events, points, r, density);
  const double area = std::numbers::pi * r * r;
  for (std::size_t p = 0; p < points.size(); ++p) {
    EXPECT_NEAR(density[p] * area, counts[p], 1e-12) << "point " << p;
  }
  // The location is energy-weighted: an event of two breaks, 1 J at 0 and 3 J at 8 mm, lies at
  // 6 mm, inside a circle of 5 mm about (10 mm, 0) though its first break is not.
  EmissionEvent pair = eventAt({0.0, 0.0});
  pair.breaks = 2;
  pair.energy = 4.0;
  pair.energyMoment = Vec2{0.0, 0.0} + 3.0 * Vec2{8e-3, 0.0};
  const std::vector<EmissionEvent> one = {pair};
  const std::vector<Vec2> at = {{10e-3, 0.0}, {-4e-3, 0.0}};
  std::vector<double> two(at.size());
  eventDensity(one, at, r, two);
  EXPECT_NEAR(two[0] * area, 1.0, 1e-12);
  EXPECT_EQ(two[1], 0.0);
}

TEST(ForesightEmissionDensity, SeparatesParticlesNextToTheEventsWithAucOne) {
  // A row of particles 2 mm apart; events cluster around x = 0: every particle within 4 mm of
  // them (the positives) has a larger density than every particle farther away, so AUC = 1, and
  // the inverted labels give 0. Labels independent of the density give 0.5 when all scores tie.
  std::vector<EmissionEvent> events;
  for (double x : {-1e-3, 0.0, 1e-3, 0.5e-3}) events.push_back(eventAt({x, 0.0}));
  std::vector<Vec2> points;
  std::vector<std::uint8_t> near, far;
  for (int k = -10; k <= 10; ++k) {
    points.push_back({2e-3 * k, 0.0});
    near.push_back(std::abs(k) <= 1 ? 1 : 0);
    far.push_back(std::abs(k) <= 1 ? 0 : 1);
  }
  std::vector<double> density(points.size());
  eventDensity(events, points, 4e-3, density);
  EXPECT_EQ(rocAuc(density, near), 1.0);
  EXPECT_EQ(rocAuc(density, far), 0.0);
  std::vector<double> none(points.size());
  eventDensity({}, points, 4e-3, none);
  EXPECT_EQ(rocAuc(none, near), 0.5);
}

}  // namespace
}  // namespace polycrack

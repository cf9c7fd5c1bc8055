// Cracks from faces (analysis/cracks) on synthetic faces of known geometry:
//  - one straight line of n faces is one crack of the line's length and extent, tortuosity 1,
//    at the line's angle to the load (1e-12 relative, 1e-9 degrees);
//  - two disjoint lines are two cracks, numbered by birth;
//  - a zig-zag of faces at +-30 degrees about the load is axial by the doubled-angle mean (0
//    degrees, coherence cos 60 = 1/2, tortuosity 1 / cos 30) and its trend is 0;
//  - faces at 1 and 179 degrees average to 0, not to 90;
//  - a pattern rotated by beta keeps its lengths and extents (1e-12 relative) and its inclinations
//    and trends shift by beta (1e-9 degrees);
//  - the replay of the breaks: which crack led, when, and since when.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis_crack_test_faces.hpp"
#include "polycrack/analysis/cracks.hpp"

namespace polycrack {
namespace {

using test::addPolyline;
using test::straightPoints;

constexpr double kSize = 1e-3;  // a [m]
constexpr double kDeg = M_PI / 180.0;

CrackOptions options(double peakLoad = 0.0) {
  CrackOptions o;
  o.particleSize = kSize;
  o.peakLoad = peakLoad;
  return o;
}

Vec2 direction(double degreesFromY) { return {-std::sin(degreesFromY * kDeg), std::cos(degreesFromY * kDeg)}; }

TEST(cracks, StraightLineIsOneCrack) {
  // 12 faces of 1 mm at 30 degrees counter-clockwise from the load (y).
  const Vec2 a{0.01, 0.02}, b = a + 0.012 * direction(30.0);
  std::vector<CrackFace> faces;
  addPolyline(&faces, straightPoints(a, b, 12), 0, 1, 2e-5);
  const CrackPattern p = findCracks(faces, options());
  ASSERT_EQ(p.cracks.size(), 1u);
  const Crack& c = p.cracks[0];
  EXPECT_EQ(c.faces.size(), 12u);
  EXPECT_NEAR(c.length, 0.012, 1e-12 * 0.012);
  EXPECT_NEAR(c.extent, 0.012, 1e-12 * 0.012);
  EXPECT_NEAR(c.tortuosity, 1.0, 1e-12);
  EXPECT_NEAR(c.orientationDeg, 30.0, 1e-9);
  EXPECT_NEAR(c.inclinationDeg, 30.0, 1e-9);
  EXPECT_NEAR(c.orientationCoherence, 1.0, 1e-12);
  EXPECT_NEAR(c.trendDeg, 30.0, 1e-9);
  EXPECT_NEAR(c.elongation, 1.0, 1e-9);
  EXPECT_NEAR(c.spanAlongLoad, 0.012 * std::cos(30.0 * kDeg), 1e-12 * 0.012);
  EXPECT_NEAR(c.spanAcrossLoad, 0.012 * std::sin(30.0 * kDeg), 1e-12 * 0.012);
  EXPECT_NEAR(c.meanOpening, 2e-5, 1e-12 * 2e-5);
  EXPECT_NEAR(c.maxOpening, 2e-5, 1e-12 * 2e-5);
  EXPECT_DOUBLE_EQ(c.birthTime, 1e-6);
  EXPECT_NEAR(meanFaceOrientationDeg(faces, {0.0, 1.0}), 30.0, 1e-9);
  // Clockwise from the load: the same orientation, the opposite inclination.
  std::vector<CrackFace> mirrored;
  addPolyline(&mirrored, straightPoints(a, a + 0.012 * direction(-30.0), 12), 0, 1);
  const Crack m = findCracks(mirrored, options()).cracks[0];
  EXPECT_NEAR(m.orientationDeg, 30.0, 1e-9);
  EXPECT_NEAR(m.inclinationDeg, -30.0, 1e-9);
  EXPECT_NEAR(m.trendDeg, -30.0, 1e-9);
}

TEST(cracks, FacesJoinOnlyWithinTheTolerance) {
  // Two collinear faces with a gap of 0.5e-3 a are one crack; with a gap of 2e-3 a, two.
  for (const auto& [gap, count] : {std::pair{0.5e-3, 1u}, std::pair{2e-3, 2u}}) {
    std::vector<CrackFace> faces{test::syntheticFace({0.0, 0.0}, {kSize, 0.0}, 0, 1),
                                 test::syntheticFace({kSize + gap * kSize, 0.0}, {2 * kSize, 0.0}, 1, 2)};
    EXPECT_EQ(findCracks(faces, options()).cracks.size(), count) << "gap " << gap;
  }
}

TEST(cracks, TwoDisjointLinesAreTwoCracksNumberedByBirth) {
  std::vector<CrackFace> faces;
  addPolyline(&faces, straightPoints({0.0, 0.0}, {0.0, 0.01}, 10), 0, 50);    // born at step 50
  addPolyline(&faces, straightPoints({0.02, 0.0}, {0.03, 0.0}, 5), 10, 20);   // born at step 20
  const CrackPattern p = findCracks(faces, options());
  ASSERT_EQ(p.cracks.size(), 2u);
  EXPECT_EQ(p.cracks[0].faces.size(), 5u);  // the horizontal one, born first
  EXPECT_NEAR(p.cracks[0].orientationDeg, 90.0, 1e-9);
  EXPECT_NEAR(p.cracks[0].length, 0.01, 1e-12 * 0.01);
  EXPECT_EQ(p.cracks[1].faces.size(), 10u);
  EXPECT_NEAR(p.cracks[1].orientationDeg, 0.0, 1e-9);
  EXPECT_NEAR(p.cracks[1].length, 0.01, 1e-12 * 0.01);
  for (std::uint32_t f = 0; f < 10; ++f) EXPECT_EQ(p.crackOfFace[f], 1u);
  for (std::uint32_t f = 10; f < 15; ++f) EXPECT_EQ(p.crackOfFace[f], 0u);
}

TEST(cracks, ZigZagIsAxialByTheDoubledAngleMean) {
  std::vector<Vec2> points{{0.0, 0.0}};
  for (int k = 0; k < 20; ++k) points.push_back(points.back() + kSize * direction(k % 2 == 0 ? 30.0 : -30.0));
  std::vector<CrackFace> faces;
  addPolyline(&faces, points, 0, 1);
  const Crack c = findCracks(faces, options()).cracks[0];
  EXPECT_NEAR(c.orientationDeg, 0.0, 1e-9);
  EXPECT_NEAR(c.orientationCoherence, 0.5, 1e-12);
  EXPECT_NEAR(c.length, 20 * kSize, 1e-12 * kSize);
  EXPECT_NEAR(c.extent, 20 * kSize * std::cos(30.0 * kDeg), 1e-12 * kSize);
  EXPECT_NEAR(c.tortuosity, 1.0 / std::cos(30.0 * kDeg), 1e-12);
  EXPECT_NEAR(c.trendDeg, 0.0, 1e-9);
  EXPECT_GT(c.elongation, 0.99);
}

TEST(cracks, OneAndHundredSeventyNineDegreesAverageToZero) {
  const std::vector<CrackFace> faces{test::syntheticFace({0.0, 0.0}, kSize * direction(1.0), 0, 1),
                                     test::syntheticFace({0.0, 0.0}, kSize * direction(179.0), 1, 2)};
  EXPECT_NEAR(meanFaceOrientationDeg(faces, {0.0, 1.0}), 0.0, 1e-9);
  const Crack c = findCracks(faces, options()).cracks[0];  // they share the origin
  EXPECT_NEAR(c.orientationDeg, 0.0, 1e-9);
}

// A pattern of three cracks: a bent line, a zig-zag, a straight line.
std::vector<CrackFace> pattern(double beta, Vec2 centre) {
  const Rotation r = Rotation::fromAngle(beta);
  auto turn = [&](std::vector<Vec2> points) {
    for (Vec2& p : points) p = centre + r.apply(p - centre);
    return points;
  };
  std::vector<CrackFace> faces;
  addPolyline(&faces, turn({{0.01, 0.01}, {0.012, 0.014}, {0.013, 0.019}, {0.0125, 0.025}}), 0, 1);
  addPolyline(&faces, turn({{0.03, 0.0}, {0.031, 0.002}, {0.0305, 0.004}, {0.032, 0.006}, {0.031, 0.009}}), 10, 5);
  addPolyline(&faces, turn(straightPoints({0.05, 0.05}, {0.07, 0.06}, 8)), 20, 3);
  return faces;
}

TEST(cracks, RotatedPatternKeepsLengthsAndShiftsAngles) {
  const double beta = 17.0 * kDeg;
  const CrackPattern p0 = findCracks(pattern(0.0, {}), options());
  const CrackPattern p1 = findCracks(pattern(beta, {0.04, 0.03}), options());
  ASSERT_EQ(p0.cracks.size(), 3u);
  ASSERT_EQ(p1.cracks.size(), 3u);
  // The difference of two angles modulo 180 degrees, in (-90, 90].
  auto axialDifference = [](double a, double b) { return std::remainder(a - b, 180.0); };
  for (std::size_t k = 0; k < 3; ++k) {
    const Crack &a = p0.cracks[k], &b = p1.cracks[k];
    EXPECT_EQ(a.faces, b.faces);
    EXPECT_NEAR(b.length, a.length, 1e-12 * a.length);
    EXPECT_NEAR(b.extent, a.extent, 1e-12 * a.extent);
    EXPECT_NEAR(b.tortuosity, a.tortuosity, 1e-12);
    EXPECT_NEAR(b.orientationCoherence, a.orientationCoherence, 1e-12);
    EXPECT_NEAR(b.elongation, a.elongation, 1e-9);
    EXPECT_NEAR(axialDifference(b.inclinationDeg, a.inclinationDeg), 17.0, 1e-9) << "crack " << k;
    EXPECT_NEAR(axialDifference(b.trendDeg, a.trendDeg), 17.0, 1e-9) << "crack " << k;
  }
}

TEST(cracks, ReplayFindsWhenEachCrackLed) {
  // A: 3 faces of a at steps 1-3. B: born at step 10, 5 faces of 0.8 a at steps 10-14: it passes
  // A's length (3 a) with its fourth face (3.2 a), at step 13, and stays the largest.
  std::vector<CrackFace> faces;
  addPolyline(&faces, straightPoints({0.0, 0.0}, {0.0, 3 * kSize}, 3), 0, 1);
  addPolyline(&faces, straightPoints({0.01, 0.0}, {0.01, 4 * kSize}, 5), 3, 10);
  for (CrackFace& f : faces) f.birthLoad = 10.0 * static_cast<double>(f.birthStep);
  const CrackPattern p = findCracks(faces, options(200.0));
  ASSERT_EQ(p.cracks.size(), 2u);
  const Crack &a = p.cracks[0], &b = p.cracks[1];
  EXPECT_DOUBLE_EQ(a.birthTime, 1e-6);
  EXPECT_DOUBLE_EQ(a.birthLoadFraction, 10.0 / 200.0);
  EXPECT_DOUBLE_EQ(a.largestFirstTime, 1e-6);
  EXPECT_DOUBLE_EQ(a.largestSinceTime, 1e-6);
  EXPECT_DOUBLE_EQ(b.birthTime, 10e-6);
  EXPECT_DOUBLE_EQ(b.largestFirstTime, 13e-6);
  EXPECT_DOUBLE_EQ(b.largestFirstLoadFraction, 130.0 / 200.0);
  EXPECT_DOUBLE_EQ(b.largestSinceTime, 13e-6);
  EXPECT_EQ(p.largest, 1u);
}

TEST(cracks, MergedCracksCountAsOneInTheReplay) {
  // Two pieces of faces of a, born apart (steps 1-2 at the left, 5-6 at the right), and a third
  // crack of 3 faces of 0.9 a at steps 3-5 elsewhere; a bridging face at step 7 joins the pieces
  // into one of 5 faces.
  std::vector<CrackFace> faces;
  addPolyline(&faces, straightPoints({0.0, 0.0}, {2 * kSize, 0.0}, 2), 0, 1);
  addPolyline(&faces, straightPoints({3 * kSize, 0.0}, {5 * kSize, 0.0}, 2), 2, 5);
  faces.push_back(test::syntheticFace({2 * kSize, 0.0}, {3 * kSize, 0.0}, 4, 7));
  addPolyline(&faces, straightPoints({0.0, 0.02}, {2.7 * kSize, 0.02}, 3), 5, 3);
  const CrackPattern p = findCracks(faces, options());
  ASSERT_EQ(p.cracks.size(), 2u);
  const Crack &merged = p.cracks[0], &other = p.cracks[1];
  EXPECT_EQ(merged.faces.size(), 5u);
  EXPECT_EQ(other.faces.size(), 3u);
  // Led from step 1 (2 a against nothing, then 1.8 a at step 4), lost at step 5 (the other's
  // 2.7 a against 2 a and 1 a), led again from step 7 (5 a).
  EXPECT_DOUBLE_EQ(merged.largestFirstTime, 1e-6);
  EXPECT_DOUBLE_EQ(other.largestFirstTime, 5e-6);
  EXPECT_DOUBLE_EQ(merged.largestSinceTime, 7e-6);
  EXPECT_EQ(p.largest, 0u);
}

}  // namespace
}  // namespace polycrack

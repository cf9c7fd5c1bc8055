// The distance and overlap of two crack patterns (analysis/crack_pattern_distance):
//  - identical patterns are at distance 0 and overlap 1 (exactly);
//  - a copy shifted by a vector s shorter than half the spacing of the face midpoints is at |s|
//    (1e-9 relative), in any direction;
//  - the distance is symmetric; a far pattern's is its offset;
//  - the Jaccard overlap of cracked cells: disjoint 0, a line covering cells 0..9 against one
//    covering 5..14 of a row: 5 / 15.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis_crack_test_faces.hpp"
#include "polycrack/analysis/crack_pattern_distance.hpp"

namespace polycrack {
namespace {

constexpr double kSize = 1e-3;  // face length about a [m]

std::vector<CrackFace> zigZagPattern(Vec2 shift) {
  std::vector<CrackFace> faces;
  std::vector<Vec2> a, b;
  for (int k = 0; k <= 30; ++k) a.push_back(shift + Vec2{0.02 + (k % 2 == 0 ? 0.0 : 0.4 * kSize), 0.01 + k * kSize});
  for (int k = 0; k <= 20; ++k) b.push_back(shift + Vec2{0.03 + k * kSize, 0.05 + 0.3 * k * kSize});
  test::addPolyline(&faces, a, 0, 1);
  test::addPolyline(&faces, b, 100, 1);
  return faces;
}

TEST(crackPatternDistance, IdenticalPatternsAreAtZero) {
  const std::vector<CrackFace> p = zigZagPattern({});
  EXPECT_EQ(meanFaceDistance(p, p), 0.0);
  EXPECT_EQ(crackedCellOverlap(p, p, {0.0, 0.0}, 2 * kSize), 1.0);
}

TEST(crackPatternDistance, ShiftedPatternIsAtTheShift) {
  // Midpoints are about a apart; shifts up to 0.4 a in several directions.
  const std::vector<CrackFace> p = zigZagPattern({});
  for (const Vec2 s : {Vec2{0.4 * kSize, 0.0}, Vec2{0.0, -0.3 * kSize}, Vec2{0.2 * kSize, 0.25 * kSize}}) {
    const std::vector<CrackFace> q = zigZagPattern(s);
    EXPECT_NEAR(meanFaceDistance(p, q), length(s), 1e-9 * length(s));
    EXPECT_EQ(meanFaceDistance(p, q), meanFaceDistance(q, p));
  }
  // A far copy (0.5 m away, far beyond the pattern's size 0.04 m) is at about its offset.
  const std::vector<CrackFace> far = zigZagPattern({0.5, 0.0});
  EXPECT_NEAR(meanFaceDistance(p, far), 0.5, 0.05);
}

TEST(crackPatternDistance, EmptyPatternHasNoDistance) {
  const std::vector<CrackFace> p = zigZagPattern({}), none;
  EXPECT_TRUE(std::isnan(meanFaceDistance(p, none)));
  EXPECT_EQ(crackedCellOverlap(none, none, {}, kSize), 1.0);
  EXPECT_EQ(crackedCellOverlap(p, none, {}, kSize), 0.0);
}

TEST(crackPatternDistance, OverlapIsTheJaccardIndexOfCrackedCells) {
  // Cells of 0.01 m from the origin; lines along y = 0.005 (the middle of row 0).
  const double h = 0.01;
  std::vector<CrackFace> a, b, c;
  test::addPolyline(&a, test::straightPoints({0.0005, 0.005}, {0.0995, 0.005}, 20), 0, 1);   // cells 0..9
  test::addPolyline(&b, test::straightPoints({0.0505, 0.005}, {0.1495, 0.005}, 20), 0, 1);   // cells 5..14
  test::addPolyline(&c, test::straightPoints({0.0005, 0.025}, {0.0995, 0.025}, 20), 0, 1);   // row 2
  EXPECT_DOUBLE_EQ(crackedCellOverlap(a, b, {0.0, 0.0}, h), 5.0 / 15.0);
  EXPECT_EQ(crackedCellOverlap(a, c, {0.0, 0.0}, h), 0.0);
  EXPECT_EQ(crackedCellOverlap(a, b, {0.0, 0.0}, h), crackedCellOverlap(b, a, {0.0, 0.0}, h));
}

}  // namespace
}  // namespace polycrack

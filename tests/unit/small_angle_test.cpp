// atan2Small (core/small_angle.hpp) against std::atan2 (glibc's, within an ulp of the true value):
// within two ulps on the series' range, bit for bit outside it.
#include "polycrack/core/small_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"

namespace polycrack {
namespace {

double ulpsApart(double a, double b) {
  const double ulp = std::nextafter(std::abs(b), INFINITY) - std::abs(b);
  return std::abs(a - b) / ulp;
}

// Angles of every size a bond's chord turns by in a test (1e-12 to 7.8e-3 rad, both signs), at
// chord lengths from 1e-4 to 1 m: at most two ulps from std::atan2.
TEST(SmallAngle, SeriesWithinTwoUlpsOfTheLibrary) {
  Rng rng(99);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double angle = (rng.uniform01() < 0.5 ? -1.0 : 1.0) * std::exp(std::log(1e-12) + rng.uniform01() * std::log(7.8e-3 / 1e-12));
    const double length = std::exp(std::log(1e-4) + rng.uniform01() * std::log(1e4));
    const double x = length * std::cos(angle), y = length * std::sin(angle);
    ASSERT_LE(std::abs(y), 0.0078125 * x);
    const double u = ulpsApart(atan2Small(y, x), std::atan2(y, x));
    ASSERT_LE(u, 2.0) << "angle " << angle;
    worst = std::max(worst, u);
  }
  ::testing::Test::RecordProperty("worst_ulps", std::to_string(worst));
  EXPECT_EQ(atan2Small(0.0, 1.0), 0.0);
  EXPECT_EQ(atan2Small(-0.0, 1.0), std::atan2(-0.0, 1.0));
}

// Beyond |y| = x / 128, and for x <= 0, the library's value itself.
TEST(SmallAngle, LibraryOutsideTheSeriesRange) {
  Rng rng(7);
  for (int k = 0; k < 100000; ++k) {
    const double angle = -M_PI + 2.0 * M_PI * rng.uniform01();
    if (std::abs(std::tan(angle)) <= 0.0079 && std::cos(angle) > 0.0) continue;
    const double x = std::cos(angle), y = std::sin(angle);
    ASSERT_EQ(atan2Small(y, x), std::atan2(y, x)) << "angle " << angle;
  }
  EXPECT_EQ(atan2Small(0.0, -1.0), std::atan2(0.0, -1.0));
  EXPECT_EQ(atan2Small(1.0, 0.0), std::atan2(1.0, 0.0));
}

}  // namespace
}  // namespace polycrack

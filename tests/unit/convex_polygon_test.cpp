// Area, centroid and polar moment of simple polygons against closed forms; invariance under
// rotation and translation.
#include "polycrack/geometry/convex_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polycrack {
namespace {

ConvexPolygon regularPolygon(int n, double circumradius, Vec2 centre, double phase) {
  ConvexPolygon p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * M_PI * i / n;
    p.push(centre + Vec2{circumradius * std::cos(a), circumradius * std::sin(a)});
  }
  return p;
}

TEST(ConvexPolygon, SquareAreaCentroidPolarMoment) {
  // Square of side s: A = s^2, J = s^4 / 6.
  const double s = 2.5;
  ConvexPolygon p;
  p.push({1.0, 2.0});
  p.push({1.0 + s, 2.0});
  p.push({1.0 + s, 2.0 + s});
  p.push({1.0, 2.0 + s});
  EXPECT_NEAR(signedArea(p), s * s, 1e-14 * s * s);
  const Vec2 c = centroid(p);
  EXPECT_NEAR(c.x, 1.0 + s / 2, 1e-14);
  EXPECT_NEAR(c.y, 2.0 + s / 2, 1e-14);
  EXPECT_NEAR(polarMomentAboutCentroid(p), std::pow(s, 4) / 6.0, 1e-13 * std::pow(s, 4));
}

TEST(ConvexPolygon, RightTriangle) {
  // Right triangle with legs b (x) and h (y): A = b h / 2, c = (b/3, h/3),
  // J = I_x + I_y = b h^3 / 36 + h b^3 / 36.
  const double b = 3.0, h = 2.0;
  ConvexPolygon p;
  p.push({0.0, 0.0});
  p.push({b, 0.0});
  p.push({0.0, h});
  EXPECT_NEAR(signedArea(p), b * h / 2, 1e-14);
  EXPECT_NEAR(centroid(p).x, b / 3, 1e-14);
  EXPECT_NEAR(centroid(p).y, h / 3, 1e-14);
  EXPECT_NEAR(polarMomentAboutCentroid(p), (b * h * h * h + h * b * b * b) / 36.0, 1e-13);
}

TEST(ConvexPolygon, RegularHexagon) {
  // Regular hexagon of side s: A = 3 sqrt(3) / 2 s^2, J = 5 sqrt(3) / 8 s^4.
  const double s = 0.7;
  const ConvexPolygon p = regularPolygon(6, s, {0.3, -0.2}, 0.1);
  EXPECT_NEAR(signedArea(p), 1.5 * std::sqrt(3.0) * s * s, 1e-14);
  EXPECT_NEAR(polarMomentAboutCentroid(p), 5.0 * std::sqrt(3.0) / 8.0 * std::pow(s, 4), 1e-14);
  EXPECT_TRUE(isConvexCounterClockwise(p.data(), p.count));
}

TEST(ConvexPolygon, InvariantUnderRigidMotion) {
  const ConvexPolygon p = regularPolygon(7, 1.3, {0.0, 0.0}, 0.0);
  const Rotation r = Rotation::fromAngle(0.83);
  ConvexPolygon q;
  for (int i = 0; i < p.count; ++i) q.push(Vec2{5.0, -3.0} + r.apply(p[i]));
  EXPECT_NEAR(signedArea(q), signedArea(p), 1e-13);
  EXPECT_NEAR(polarMomentAboutCentroid(q), polarMomentAboutCentroid(p), 1e-13);
  const Vec2 c = centroid(q);
  EXPECT_NEAR(c.x, 5.0, 1e-13);
  EXPECT_NEAR(c.y, -3.0, 1e-13);
}

TEST(ConvexPolygon, ClockwiseIsNotCounterClockwise) {
  ConvexPolygon p;
  p.push({0, 0});
  p.push({0, 1});
  p.push({1, 1});
  p.push({1, 0});
  EXPECT_FALSE(isConvexCounterClockwise(p.data(), p.count));
  EXPECT_LT(signedArea(p), 0.0);
}

}  // namespace
}  // namespace polycrack

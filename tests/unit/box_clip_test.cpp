// A convex polygon clipped to an axis-aligned rectangle (geometry/box_clip) against closed forms:
// the areas of clipped squares, triangles and a 16-gon cut at four vertices (20 vertices, the
// capacity), polygons inside, around and outside the rectangle; and against the overlap clip of
// the contact law (geometry/convex_intersection, another code path) on random polygons. Relative
// tolerance 1e-12 on areas.
#include "polycrack/geometry/box_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kTolerance = 1e-12;  // relative, on areas

void expectArea(const BoxClippedPolygon& clipped, double area, const char* what) {
  ASSERT_GE(clipped.count, 3) << what;
  EXPECT_TRUE(isConvexCounterClockwise(clipped.data(), clipped.count)) << what;
  EXPECT_NEAR(signedArea(clipped), area, kTolerance * area) << what;
}

TEST(BoxClip, SquareCutByTwoSides) {
  // The unit square in [0.25, 2] x [-1, 0.5]: a 0.75 x 0.5 rectangle.
  const ConvexPolygon square = axisAlignedBox({0.0, 0.0}, {1.0, 1.0});
  const BoxClippedPolygon clipped = clipToBox(square, {0.25, -1.0}, {2.0, 0.5});
  expectArea(clipped, 0.75 * 0.5, "square");
  EXPECT_EQ(clipped.count, 4);
  for (int v = 0; v < clipped.count; ++v) {
    EXPECT_TRUE(clipped[v].x >= 0.25 && clipped[v].x <= 1.0 && clipped[v].y >= 0.0 && clipped[v].y <= 0.5);
  }
}

TEST(BoxClip, TriangleCutAcrossItsHypotenuse) {
  // The triangle x, y >= 0, x + y <= 2 in [0, 1.5]^2: the box less the corner x + y > 2, a right
  // triangle with legs 1: 2.25 - 0.5.
  ConvexPolygon triangle;
  triangle.push({0.0, 0.0});
  triangle.push({2.0, 0.0});
  triangle.push({0.0, 2.0});
  const BoxClippedPolygon clipped = clipToBox(triangle, {0.0, 0.0}, {1.5, 1.5});
  expectArea(clipped, 1.75, "triangle");
  EXPECT_EQ(clipped.count, 5);
}

TEST(BoxClip, SixteenGonCutAtFourVerticesReachesTheCapacity) {
  // A regular 16-gon of circumradius 1 with vertices on the axes, in [-(1 - h), 1 - h]^2: each
  // side cuts off the triangle at one vertex, of height h and half-width h cot(pi / 16) (the
  // edges leave the vertex at pi / 2 + pi / 16 to the axis), so A = 8 sin(pi / 8) - 4 h^2 cot(pi / 16).
  const double h = 0.01;
  const ConvexPolygon gon = testing::regularPolygon(16, 1.0, {0.0, 0.0});
  const BoxClippedPolygon clipped = clipToBox(gon, {-(1.0 - h), -(1.0 - h)}, {1.0 - h, 1.0 - h});
  EXPECT_EQ(clipped.count, 20);
  expectArea(clipped, 8.0 * std::sin(M_PI / 8.0) - 4.0 * h * h / std::tan(M_PI / 16.0), "16-gon");
}

TEST(BoxClip, InsideAroundAndOutside) {
  const ConvexPolygon hexagon = testing::regularPolygon(6, 0.5, {0.2, 0.1}, 0.3);
  // Inside: unchanged, vertex for vertex.
  const BoxClippedPolygon inside = clipToBox(hexagon, {-1.0, -1.0}, {1.0, 1.0});
  ASSERT_EQ(inside.count, hexagon.count);
  for (int v = 0; v < hexagon.count; ++v) EXPECT_EQ(inside[v], hexagon[v]);
  // Around: a diamond of circumradius 10 holds [-1, 1] x [-0.5, 2]: the rectangle.
  const ConvexPolygon diamond = testing::regularPolygon(4, 10.0, {0.0, 0.0});
  expectArea(clipToBox(diamond, {-1.0, -0.5}, {1.0, 2.0}), 2.0 * 2.5, "diamond around the box");
  // Outside, and touching along an edge: nothing.
  EXPECT_EQ(clipToBox(hexagon, {5.0, 5.0}, {6.0, 6.0}).count, 0);
  const ConvexPolygon square = axisAlignedBox({0.0, 0.0}, {1.0, 1.0});
  EXPECT_EQ(clipToBox(square, {1.0, 0.0}, {2.0, 1.0}).count, 0);
  EXPECT_EQ(clipToBox(square, {1.0, 1.0}, {2.0, 2.0}).count, 0);
}

TEST(BoxClip, AgreesWithTheOverlapClipOnRandomPolygons) {
  Rng rng(17);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 3 + trial % (kMaxPolygonVertices - 2);
    const ConvexPolygon p = testing::randomConvexPolygon(rng, n, 1.0, {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)});
    const Vec2 lo{rng.uniform(-1.5, 0.5), rng.uniform(-1.5, 0.5)};
    const Vec2 hi = lo + Vec2{rng.uniform(0.1, 2.0), rng.uniform(0.1, 2.0)};
    const double expected = overlapArea(p, axisAlignedBox(lo, hi));
    const BoxClippedPolygon clipped = clipToBox(p, lo, hi);
    const double area = clipped.count > 0 ? signedArea(clipped) : 0.0;
    EXPECT_NEAR(area, expected, kTolerance * signedArea(p)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace polycrack

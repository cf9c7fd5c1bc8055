// The common edge of two convex polygons (geometry/common_edge) against closed forms:
//  - two unit squares side by side, one shifted up by 0.3: the edge x = 1 from y = 0.3 to 1, start
//    before end in the first polygon's counter-clockwise order (exact: the coordinates are
//    representable and the projections exact);
//  - a neighbour whose touching side is split by a vertex into two collinear edges: the two pieces
//    make one segment (the union of the pieces, to 1e-15);
//  - the swapped pair gives the same segment reversed (to 1e-15); apart or touching at a corner: none;
//  - the generator's sharedEdgeLength is the segment's length.
#include <gtest/gtest.h>

#include "polycrack/geometry/common_edge.hpp"
#include "polycrack/specimen/bond_topology.hpp"

namespace polycrack {
namespace {

ConvexPolygon polygon(std::initializer_list<Vec2> vertices) {
  ConvexPolygon p;
  for (Vec2 v : vertices) p.push(v);
  return p;
}

TEST(geometryCommonEdge, SquaresSideBySide) {
  const ConvexPolygon left = axisAlignedBox({0.0, 0.0}, {1.0, 1.0});
  const ConvexPolygon right = axisAlignedBox({1.0, 0.3}, {2.0, 1.3});
  Vec2 start, end;
  ASSERT_TRUE(commonEdge(left, right, 1e-12, &start, &end));
  EXPECT_EQ(start, (Vec2{1.0, 0.3}));
  EXPECT_EQ(end, (Vec2{1.0, 1.0}));
  // The normal -perp(end - start) points from the first polygon into the second.
  EXPECT_GT(dot(-perp(end - start), Vec2{1.0, 0.0}), 0.0);
  Vec2 backStart, backEnd;
  ASSERT_TRUE(commonEdge(right, left, 1e-12, &backStart, &backEnd));
  EXPECT_NEAR(length(backStart - end), 0.0, 1e-15);  // from (1, 1.3) down: 1.3 - 1 rounds
  EXPECT_NEAR(length(backEnd - start), 0.0, 1e-15);
  EXPECT_EQ(sharedEdgeLength(left, right, 1e-12), length(end - start));
}

TEST(geometryCommonEdge, SplitSideIsOneSegment) {
  // The right neighbour's left side runs (1, 0.9) -> (1, 0.5) -> (1, 0.1) through a vertex.
  const ConvexPolygon left = axisAlignedBox({0.0, 0.0}, {1.0, 1.0});
  const ConvexPolygon right = polygon({{1.0, 0.1}, {2.0, 0.1}, {2.0, 0.9}, {1.0, 0.9}, {1.0, 0.5}});
  Vec2 start, end;
  ASSERT_TRUE(commonEdge(left, right, 1e-12, &start, &end));
  EXPECT_NEAR(length(start - Vec2{1.0, 0.1}), 0.0, 1e-15);
  EXPECT_NEAR(length(end - Vec2{1.0, 0.9}), 0.0, 1e-15);
  EXPECT_NEAR(sharedEdgeLength(left, right, 1e-12), 0.8, 1e-15);
}

TEST(geometryCommonEdge, NoneWhenApartOrAtACorner) {
  const ConvexPolygon a = axisAlignedBox({0.0, 0.0}, {1.0, 1.0});
  Vec2 start{7.0, 7.0}, end{7.0, 7.0};
  EXPECT_FALSE(commonEdge(a, axisAlignedBox({1.5, 0.0}, {2.0, 1.0}), 1e-12, &start, &end));
  EXPECT_FALSE(commonEdge(a, axisAlignedBox({1.0, 1.0}, {2.0, 2.0}), 1e-12, &start, &end));
  EXPECT_EQ(start, (Vec2{7.0, 7.0}));  // untouched
}

}  // namespace
}  // namespace polycrack

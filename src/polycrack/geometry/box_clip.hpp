#pragma once
// A convex polygon clipped to an axis-aligned rectangle: the part of a rig body that a picture
// shows inside its view window (reports/picture), so that a long platen is drawn as a bar
// beside the specimen and a small support whole.
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// Each of the rectangle's four sides cuts a convex polygon along one chord, which adds at most
// one vertex: a clipped polygon has at most n + 4.
using BoxClippedPolygon = PolygonBuffer<kMaxPolygonVertices + 4>;

// The part of the convex CCW polygon inside [lo.x, hi.x] x [lo.y, hi.y] (lo <= hi) [m], CCW;
// count 0 when that part has no area (disjoint, or touching along an edge or at a point).
// Sutherland and Hodgman (1974), "Reentrant polygon clipping", Comm. ACM 17(1) 32-42: the
// polygon is clipped by the half-planes x >= lo.x, x <= hi.x, y >= lo.y, y <= hi.y in turn;
// against one half-plane, for each edge (p, q) in order:
//   q inside:  [p outside: emit the crossing], emit q
//   q outside: [p inside:  emit the crossing]
// The crossing with x = c is (c, p.y + (c - p.x) / (q.x - p.x) (q.y - p.y)), its x exactly c.
BoxClippedPolygon clipToBox(PolygonView polygon, Vec2 lo, Vec2 hi);

}  // namespace polycrack

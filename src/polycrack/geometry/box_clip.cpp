#include "polycrack/geometry/box_clip.hpp"

namespace polycrack {
namespace {

// One half-plane of the rectangle: coordinate `axis` (0 x, 1 y) >= bound (keepAbove) or <= bound.
struct HalfPlane {
  int axis = 0;
  double bound = 0.0;
  bool keepAbove = true;

  double coordinate(Vec2 v) const { return axis == 0 ? v.x : v.y; }
  bool contains(Vec2 v) const { return keepAbove ? coordinate(v) >= bound : coordinate(v) <= bound; }
  // The point of the edge (p, q) on the line coordinate = bound; p and q lie on either side.
  Vec2 crossing(Vec2 p, Vec2 q) const {
    const double t = (bound - coordinate(p)) / (coordinate(q) - coordinate(p));
    return axis == 0 ? Vec2{bound, p.y + t * (q.y - p.y)} : Vec2{p.x + t * (q.x - p.x), bound};
  }
};

void clipByHalfPlane(const BoxClippedPolygon& in, const HalfPlane& plane, BoxClippedPolygon* out) {
  out->clear();
  for (int i = 0; i < in.count; ++i) {
    const Vec2 p = in[i == 0 ? in.count - 1 : i - 1], q = in[i];
    const bool pInside = plane.contains(p), qInside = plane.contains(q);
    if (pInside != qInside) out->push(plane.crossing(p, q));
    if (qInside) out->push(q);
  }
}

}  // namespace

BoxClippedPolygon clipToBox(PolygonView polygon, Vec2 lo, Vec2 hi) {
  POLYCRACK_ASSERT(polygon.count <= kMaxPolygonVertices, "clipToBox: polygon beyond the vertex capacity");
  POLYCRACK_ASSERT(lo.x <= hi.x && lo.y <= hi.y, "clipToBox: the rectangle's lo must not exceed its hi");
  BoxClippedPolygon a, b;
  for (int v = 0; v < polygon.count; ++v) a.push(polygon[v]);
  const HalfPlane planes[4] = {{0, lo.x, true}, {0, hi.x, false}, {1, lo.y, true}, {1, hi.y, false}};
  for (const HalfPlane& plane : planes) {
    clipByHalfPlane(a, plane, &b);
    a = b;
  }
  if (a.count < 3 || !(signedArea(a) > 0.0)) a.clear();
  return a;
}

}  // namespace polycrack

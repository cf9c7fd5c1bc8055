#pragma once
// The common edge of two convex polygons that touch along a side (two cells of a tessellation):
// its length (sharedEdgeLength: a bond's width, specimen/bond_topology) and its two end points (commonEdge:
// where a broken bond's crack face lies, analysis/crack_faces).
#include <algorithm>
#include <cmath>

#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// Calls overlap(e0, u, lo, hi) for every piece of the common boundary of two convex CCW polygons
// with disjoint interiors: for every edge e = (e0, e1) of p and f of q that run antiparallel on
// one line (both ends of f within `lineTolerance` [m] of the line of e), the overlap of f's
// projection onto e with e,
//   u = (e1 - e0) / |e1 - e0|,  t = dot(f - e0, u),  [lo, hi] = [0, |e|] cut with [t_min, t_max],
// when it has positive length; the piece is e0 + [lo, hi] u. In p's edge order, then q's.
template <typename Overlap>
void forEachCommonEdgePiece(PolygonView p, PolygonView q, double lineTolerance, Overlap&& overlap) {
  for (int a = 0; a < p.count; ++a) {
    const Vec2 e0 = p[a];
    const Vec2 e = p[a + 1 == p.count ? 0 : a + 1] - e0;
    const double eLength = length(e);
    if (eLength == 0.0) continue;
    const Vec2 u = (1.0 / eLength) * e;
    for (int b = 0; b < q.count; ++b) {
      const Vec2 f0 = q[b];
      const Vec2 f1 = q[b + 1 == q.count ? 0 : b + 1];
      if (dot(f1 - f0, u) >= 0.0) continue;  // not antiparallel
      if (std::abs(cross(u, f0 - e0)) > lineTolerance || std::abs(cross(u, f1 - e0)) > lineTolerance) continue;
      const double t0 = dot(f0 - e0, u);
      const double t1 = dot(f1 - e0, u);
      const double lo = std::max(0.0, std::min(t0, t1));
      const double hi = std::min(eLength, std::max(t0, t1));
      if (hi <= lo) continue;
      overlap(e0, u, lo, hi);
    }
  }
}

// Length [m] of the common boundary of two convex CCW polygons with disjoint interiors: for
// every edge e of p and f of q that run antiparallel on one line (both ends of f within
// `lineTolerance` [m] of the line of e), the overlap of f's projection onto e with e itself,
//   u = (e1 - e0) / |e1 - e0|,  t = dot(f - e0, u),  overlap = [0, |e|] cut with [t_min, t_max].
// `midpoint`, when given, receives the length-weighted mean of the overlaps' midpoints (the
// midpoint of the common edge; untouched when the length is 0).
double sharedEdgeLength(const ConvexPolygon& p, const ConvexPolygon& q, double lineTolerance,
                        Vec2* midpoint = nullptr);

// The segment that two convex CCW polygons p and q with disjoint interiors share: the pieces of
// forEachCommonEdgePiece (as in sharedEdgeLength above).
// The common boundary of two convex polygons is one segment, so the pieces lie on one line; the
// result is the extreme piece ends along that line, `start` before `end` in p's counter-clockwise order: p lies to the left of start ->
// end and q to the right, so the unit normal from p to q is -perp(end - start) / |end - start|.
// Returns false (outputs untouched) when the polygons share no edge of positive length.
bool commonEdge(PolygonView p, PolygonView q, double lineTolerance, Vec2* start, Vec2* end);

}  // namespace polycrack

#include "polycrack/geometry/convex_intersection.hpp"

#include <algorithm>
#include <cmath>

namespace polycrack {
namespace {

// Most vertices an overlap polygon can have: each half-plane adds at most one vertex to a convex
// polygon, so n + m <= 32 holds in exact arithmetic; round-off could add more only when both
// polygons are near capacity.
constexpr int kMaxOverlapVertices = 2 * kMaxPolygonVertices;

// Overlap polygon under construction: vertices and, per vertex, whether the edge that leaves
// it lies on q's outline (true) or on p's outline (false).
// Plain coordinates, no default member initialisers: Vec2's would zero the whole buffer on every
// call (a measured third of the clipping time). Two entries of slack: the clip pass writes its
// candidate vertices before it knows whether it keeps them.
struct LabelledPolygon {
  double x[kMaxOverlapVertices + 2];
  double y[kMaxOverlapVertices + 2];
  bool onQ[kMaxOverlapVertices + 2];
  int count;
  Vec2 vertex(int k) const { return {x[k], y[k]}; }
  void set(int k, Vec2 v, bool q) {
    POLYCRACK_ASSERT(k < kMaxOverlapVertices, "overlap polygon capacity exceeded");
    x[k] = v.x; y[k] = v.y; onQ[k] = q;
  }
};

// Right-hand normal of an edge vector e of a CCW polygon: the outward normal times |e|.
inline Vec2 rightPerp(Vec2 e) { return {e.y, -e.x}; }

// Sutherland-Hodgman clip of p by every edge line of q. A vertex with side value s >= 0 is
// inside (points exactly on a line count as inside, so shared and collinear edges are kept, with
// the label of the polygon they came from). The half-planes are taken starting from the edge of
// q that faces p (largest outward normal . (mean of p - mean of q)): for neighbours in a packing
// that first cut already leaves a small sliver, so the remaining edges test few vertices. The
// intersection does not depend on the order mathematically; the order is fixed by the inputs, so
// results stay deterministic. `buffers` are two scratch polygons; returns the one holding the
// result (count 0 = empty).
const LabelledPolygon* clipLabelled(PolygonView p, PolygonView q, LabelledPolygon buffers[2]) {
  LabelledPolygon* cur = &buffers[0];
  LabelledPolygon* next = &buffers[1];
  cur->count = p.count;
  Vec2 meanP{}, meanQ{};
  for (int i = 0; i < p.count; ++i) {
    cur->set(i, p[i], false);
    meanP += p[i];
  }
  for (int j = 0; j < q.count; ++j) meanQ += q[j];
  const Vec2 towardsP = (1.0 / p.count) * meanP - (1.0 / q.count) * meanQ;
  int first = 0;
  double best = -INFINITY;
  for (int j = 0; j < q.count; ++j) {
    const Vec2 e = q[j + 1 == q.count ? 0 : j + 1] - q[j];
    const double facing = dot(rightPerp(e), towardsP);
    // Selects, not branches (which edge wins is data, and a mispredicted branch costs more than
    // the whole comparison): first = j where facing > best, by a mask.
    const int better = facing > best;
    best = std::max(best, facing);
    first ^= (first ^ j) & -better;
  }
  double side[kMaxOverlapVertices];
  for (int jj = 0; jj < q.count && cur->count > 0; ++jj) {
    const int j = first + jj < q.count ? first + jj : first + jj - q.count;
    const Vec2 a = q[j];
    const Vec2 e = q[j + 1 == q.count ? 0 : j + 1] - a;
    // Side of each vertex: cross(e, v - a) > 0 on the interior (left) side of the CCW edge.
    bool anyOutside = false;
    for (int k = 0; k < cur->count; ++k) {
      side[k] = e.x * (cur->y[k] - a.y) - e.y * (cur->x[k] - a.x);
      anyOutside |= side[k] < 0.0;
    }
    if (!anyOutside) continue;  // this line clips nothing
    // Per edge k -> k1 of the current polygon: keep vertex k when inside, then add the crossing
    // point with line j when the edge crosses it: the exit point (inside -> outside; the edge
    // after it runs along q's line j) or the entry point (outside -> inside; on the original
    // edge, with its label). Both candidates are written unconditionally and kept by advancing
    // the count (branch-free: the inside/outside pattern is data and mispredicted branches were
    // most of the clip's time); a candidate not kept is overwritten by the next write. The point
    // is vk + t (v_k1 - vk) with t = sc / (sc - sn); for a kept crossing sc and sn have opposite
    // signs (or one is 0), so t is in [0, 1]; for the others t may be inf or NaN and is unused.
    const int n = cur->count;
    int out = 0;
    for (int k = 0; k < n; ++k) {
      POLYCRACK_ASSERT(out <= kMaxOverlapVertices, "overlap polygon capacity exceeded");
      const int k1 = k + 1 == n ? 0 : k + 1;
      const double sc = side[k];
      const double sn = side[k1];
      const bool inside = sc >= 0.0;
      const bool crosses = inside != (sn >= 0.0);
      const double xk = cur->x[k], yk = cur->y[k];
      next->x[out] = xk;
      next->y[out] = yk;
      next->onQ[out] = cur->onQ[k];
      out += inside;
      const double t = sc / (sc - sn);
      next->x[out] = xk + t * (cur->x[k1] - xk);
      next->y[out] = yk + t * (cur->y[k1] - yk);
      next->onQ[out] = inside | cur->onQ[k];  // bitwise: no branch
      out += crosses;
    }
    POLYCRACK_ASSERT(out <= kMaxOverlapVertices, "overlap polygon capacity exceeded");
    next->count = out;
    LabelledPolygon* swap = cur;
    cur = next;
    next = swap;
  }
  return cur;
}

// Shoelace about vertex 0.
double shoelace(const LabelledPolygon& o) {
  double twice = 0.0;
  for (int i = 1; i + 1 < o.count; ++i) {
    twice += (o.x[i] - o.x[0]) * (o.y[i + 1] - o.y[0]) - (o.y[i] - o.y[0]) * (o.x[i + 1] - o.x[0]);
  }
  return 0.5 * twice;
}

// Centroid of the overlap (for the degenerate containment case).
Vec2 overlapCentroid(const LabelledPolygon& o) {
  Vec2 v[kMaxOverlapVertices];
  for (int k = 0; k < o.count; ++k) v[k] = o.vertex(k);
  return centroid(v, o.count);
}

}  // namespace

double overlapArea(PolygonView p, PolygonView q) {
  LabelledPolygon buffers[2];
  const LabelledPolygon& o = *clipLabelled(p, q, buffers);
  if (o.count < 3) return 0.0;
  const double area = shoelace(o);
  return area > 0.0 ? area : 0.0;
}

bool intersectConvex(PolygonView p, PolygonView q, ContactGeometry* out,
                     OverlapPolygon* overlapOut) {
  LabelledPolygon buffers[2];
  const LabelledPolygon& o = *clipLabelled(p, q, buffers);
  if (o.count < 3) return false;
  const double area = shoelace(o);
  if (!(area > 0.0)) return false;  // touching: a segment or a point, no overlap area

  // S_q: summed outward normals (times length) of the overlap edges on q's outline; number of
  // runs of consecutive q-edges (cyclically), and the ends of the run.
  Vec2 sQ{};
  int runs = 0;
  int runStart = -1;
  int runEnd = -1;  // vertex where the (last found) run of q-edges ends
  for (int k = 0; k < o.count; ++k) {
    const int k1 = k + 1 == o.count ? 0 : k + 1;
    if (o.onQ[k]) {
      sQ += rightPerp(o.vertex(k1) - o.vertex(k));
      const int kPrev = k == 0 ? o.count - 1 : k - 1;
      if (!o.onQ[kPrev]) {
        ++runs;
        runStart = k;
      }
      if (!o.onQ[k1]) runEnd = k1;
    }
  }

  ContactGeometry g;
  g.area = area;
  const double sLength = length(sQ);
  // Scale of the overlap, for a relative test of a vanishing chain normal.
  const double scale = std::sqrt(area);
  if (runs == 1 && sLength > 1e-12 * scale) {
    // Generic case: the q-chain runs from one crossing point to the other.
    g.lineStart = o.vertex(runStart);
    g.lineEnd = o.vertex(runEnd);
    g.normal = (-1.0 / sLength) * sQ;
  } else if (sLength > 1e-12 * scale) {
    // Several runs (collinear edges split the chain, or round-off on a shared edge): the normal
    // from S_q is still the exact summed normal; the contact line spans the extreme run ends
    // along the tangent.
    g.normal = (-1.0 / sLength) * sQ;
    const Vec2 t = perp(g.normal);
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < o.count; ++k) {
      const int kPrev = k == 0 ? o.count - 1 : k - 1;
      if (o.onQ[k] == o.onQ[kPrev]) continue;  // not a crossing between the two outlines
      const double s = dot(t, o.vertex(k));
      if (s < lo) { lo = s; g.lineStart = o.vertex(k); }
      if (s > hi) { hi = s; g.lineEnd = o.vertex(k); }
    }
  } else {
    // One polygon contains the other (no crossing, S_q = 0): no contact line exists. The normal
    // falls back to the direction between the centroids (or +x when they coincide) and the force
    // acts at the centroid of the overlap, so the answer stays finite.
    const Vec2 d = centroid(q.data(), q.count) - centroid(p.data(), p.count);
    const double dl = length(d);
    g.normal = dl > 0.0 ? (1.0 / dl) * d : Vec2{1.0, 0.0};
    g.lineStart = g.lineEnd = overlapCentroid(o);
  }
  g.point = 0.5 * (g.lineStart + g.lineEnd);
  g.lineLength = length(g.lineEnd - g.lineStart);
  *out = g;
  if (overlapOut != nullptr) {
    overlapOut->count = o.count;
    for (int k = 0; k < o.count; ++k) (*overlapOut)[k] = o.vertex(k);
  }
  return true;
}

}  // namespace polycrack

#include "polycrack/geometry/convex_intersection.hpp"

#include <cmath>

namespace polycrack {
namespace {

// Overlap polygon under construction: vertices and, per vertex, whether the edge that leaves
// it lies on q's outline (true) or on p's outline (false).
struct LabelledPolygon {
  Vec2 v[2 * kMaxPolygonVertices];
  bool onQ[2 * kMaxPolygonVertices];
  int count = 0;
};

// Right-hand normal of an edge vector e of a CCW polygon: the outward normal times |e|.
inline Vec2 rightPerp(Vec2 e) { return {e.y, -e.x}; }

// Sutherland-Hodgman clip of p by every edge line of q. A vertex with side value s >= 0 is
// inside (points exactly on a line count as inside, so shared and collinear edges are kept, with
// the label of the polygon they came from). Returns the number of vertices (0 = empty).
int clipLabelled(const ConvexPolygon& p, const ConvexPolygon& q, LabelledPolygon* result) {
  LabelledPolygon buffers[2];
  LabelledPolygon* cur = &buffers[0];
  LabelledPolygon* next = &buffers[1];
  cur->count = p.count;
  for (int i = 0; i < p.count; ++i) {
    cur->v[i] = p[i];
    cur->onQ[i] = false;
  }
  double side[2 * kMaxPolygonVertices];
  for (int j = 0; j < q.count && cur->count > 0; ++j) {
    const Vec2 a = q[j];
    const Vec2 e = q[j + 1 == q.count ? 0 : j + 1] - a;
    // Side of each vertex: cross(e, v - a) > 0 on the interior (left) side of the CCW edge.
    bool anyOutside = false;
    for (int k = 0; k < cur->count; ++k) {
      side[k] = cross(e, cur->v[k] - a);
      anyOutside |= side[k] < 0.0;
    }
    if (!anyOutside) continue;  // this line clips nothing
    next->count = 0;
    for (int k = 0; k < cur->count; ++k) {
      const int k1 = k + 1 == cur->count ? 0 : k + 1;
      const double sc = side[k];
      const double sn = side[k1];
      if (sc >= 0.0) {
        next->v[next->count] = cur->v[k];
        next->onQ[next->count++] = cur->onQ[k];
        if (sn < 0.0) {  // leaves the half-plane: exit point, then the edge runs along q's line j
          const double t = sc / (sc - sn);
          next->v[next->count] = cur->v[k] + t * (cur->v[k1] - cur->v[k]);
          next->onQ[next->count++] = true;
        }
      } else if (sn >= 0.0) {  // enters the half-plane: entry point on the original edge
        const double t = sc / (sc - sn);
        next->v[next->count] = cur->v[k] + t * (cur->v[k1] - cur->v[k]);
        next->onQ[next->count++] = cur->onQ[k];
      }
    }
    LabelledPolygon* swap = cur;
    cur = next;
    next = swap;
  }
  *result = *cur;
  return result->count;
}

double shoelace(const Vec2* v, int n) {
  double twice = 0.0;
  for (int i = 1; i + 1 < n; ++i) twice += cross(v[i] - v[0], v[i + 1] - v[0]);
  return 0.5 * twice;
}

}  // namespace

double overlapArea(const ConvexPolygon& p, const ConvexPolygon& q) {
  LabelledPolygon o;
  if (clipLabelled(p, q, &o) < 3) return 0.0;
  const double area = shoelace(o.v, o.count);
  return area > 0.0 ? area : 0.0;
}

bool intersectConvex(const ConvexPolygon& p, const ConvexPolygon& q, ContactGeometry* out,
                     OverlapPolygon* overlapOut) {
  LabelledPolygon o;
  if (clipLabelled(p, q, &o) < 3) return false;
  const double area = shoelace(o.v, o.count);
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
      sQ += rightPerp(o.v[k1] - o.v[k]);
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
    g.lineStart = o.v[runStart];
    g.lineEnd = o.v[runEnd];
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
      const double s = dot(t, o.v[k]);
      if (s < lo) { lo = s; g.lineStart = o.v[k]; }
      if (s > hi) { hi = s; g.lineEnd = o.v[k]; }
    }
  } else {
    // One polygon contains the other (no crossing, S_q = 0): no contact line exists. The normal
    // falls back to the direction between the centroids (or +x when they coincide) and the force
    // acts at the centroid of the overlap, so the answer stays finite.
    const Vec2 d = centroid(q) - centroid(p);
    const double dl = length(d);
    g.normal = dl > 0.0 ? (1.0 / dl) * d : Vec2{1.0, 0.0};
    g.lineStart = g.lineEnd = centroid(o.v, o.count);
  }
  g.point = 0.5 * (g.lineStart + g.lineEnd);
  g.lineLength = length(g.lineEnd - g.lineStart);
  *out = g;
  if (overlapOut != nullptr) {
    overlapOut->count = o.count;
    for (int k = 0; k < o.count; ++k) (*overlapOut)[k] = o.v[k];
  }
  return true;
}

}  // namespace polycrack

#include "polycrack/geometry/separating_vector.hpp"

#include <cmath>

namespace polycrack {
namespace {

inline int supportMax(PolygonView p, Vec2 s) {
  int best = 0;
  double bestValue = dot(s, p[0]);
  for (int i = 1; i < p.count; ++i) {
    const double v = dot(s, p[i]);
    if (v > bestValue) { bestValue = v; best = i; }
  }
  return best;
}

inline int supportMin(PolygonView p, Vec2 s) {
  int best = 0;
  double bestValue = dot(s, p[0]);
  for (int i = 1; i < p.count; ++i) {
    const double v = dot(s, p[i]);
    if (v < bestValue) { bestValue = v; best = i; }
  }
  return best;
}

// True when some outward edge normal of `a` separates `a` from `b` strictly.
bool edgeOfFirstSeparates(PolygonView a, PolygonView b, Vec2* axis) {
  for (int i = 0; i < a.count; ++i) {
    const Vec2 v0 = a[i];
    const Vec2 e = a[i + 1 == a.count ? 0 : i + 1] - v0;
    const Vec2 n{e.y, -e.x};  // outward for CCW
    const double aMax = dot(n, v0);
    bool separated = true;
    for (int k = 0; k < b.count; ++k) {
      if (dot(n, b[k]) <= aMax) { separated = false; break; }
    }
    if (separated) {
      *axis = n;
      return true;
    }
  }
  return false;
}

}  // namespace

bool findSeparatingVector(PolygonView p, PolygonView q, Vec2* direction,
                          int maxIterations, double* gap) {
  Vec2 s = *direction;
  if (s.x == 0.0 && s.y == 0.0) s = {1.0, 0.0};
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    const Vec2 pStar = p[supportMax(p, s)];
    const Vec2 qStar = q[supportMin(q, s)];
    const double pReach = dot(s, pStar), qReach = dot(s, qStar);
    if (pReach < qReach) {
      *direction = s;
      if (gap != nullptr) *gap = (qReach - pReach) / length(s);
      return true;
    }
    const Vec2 d = qStar - pStar;
    const double dl2 = lengthSquared(d);
    if (dl2 == 0.0) break;  // shared support vertex: touching or overlapping
    s = s - (2.0 * dot(d, s) / dl2) * d;
    // Keep |s| near 1 so that repeated reflections cannot under- or overflow.
    const double sl = length(s);
    if (!(sl > 0.0)) break;
    s = (1.0 / sl) * s;
  }
  *direction = s;
  return false;
}

bool separatedByEdgeAxis(PolygonView p, PolygonView q, Vec2* axis) {
  if (edgeOfFirstSeparates(p, q, axis)) return true;
  if (edgeOfFirstSeparates(q, p, axis)) {
    *axis = -*axis;  // normal of q points from Q to P: flip to point from P to Q
    return true;
  }
  return false;
}

double gapAlong(PolygonView p, PolygonView q, Vec2 s) {
  return (dot(s, q[supportMin(q, s)]) - dot(s, p[supportMax(p, s)])) / length(s);
}

}  // namespace polycrack

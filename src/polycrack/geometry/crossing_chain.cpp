#include "polycrack/geometry/crossing_chain.hpp"

#include <algorithm>
#include <cmath>

namespace polycrack {
namespace {

inline int nextIndex(int i, int n) { return i + 1 == n ? 0 : i + 1; }

// Right-hand normal of an edge vector e of a CCW polygon: the outward normal times |e|.
inline Vec2 rightPerp(Vec2 e) { return {e.y, -e.x}; }

// Side of v against the directed line through a along e: cross(e, v - a), > 0 on the left, the
// interior side of a CCW polygon's edge (the clip's expression, so that both classify alike).
inline double side(Vec2 a, Vec2 e, Vec2 v) { return e.x * (v.y - a.y) - e.y * (v.x - a.x); }

// `inside` &= v lies inside or on every edge line of the CCW polygon q (the clip's rule: s >= 0 is
// inside), and the smallest squared distance of v from those lines, min |s|^2 / |e|^2 with
// s = side(a, e, v), into `smallest`. Branch-free over the edges.
inline void insideWithDepth(PolygonView q, Vec2 v, bool* inside, double* smallest) {
  Vec2 a = q[q.count - 1];
  for (int j = 0; j < q.count; ++j) {
    const Vec2 b = q[j];
    const Vec2 e = b - a;
    const double s = side(a, e, v);
    *inside &= s >= 0.0;
    *smallest = std::min(*smallest, s * s / dot(e, e));
    a = b;
  }
}

// Sides of the edge i of p against the line of the edge j of q and of the edge j against the line
// of i: sp0, sp1 for p_i, p_(i+1) against q's line j; sq0, sq1 for q_j, q_(j+1) against p's line i.
struct EdgePair {
  double sp0, sp1, sq0, sq1;
};
inline EdgePair edgePairSides(PolygonView p, int i, PolygonView q, int j) {
  const Vec2 pa = p[i], pb = p[nextIndex(i, p.count)];
  const Vec2 qa = q[j], qb = q[nextIndex(j, q.count)];
  const Vec2 ep = pb - pa, eq = qb - qa;
  return {side(qa, eq, pa), side(qa, eq, pb), side(pa, ep, qa), side(pa, ep, qb)};
}

// p's edge enters q across q's edge: p_i outside q's line, p_(i+1) inside (or on it); then q's
// edge leaves p: q_j inside p's line, q_(j+1) outside. Half-open on both, so that a crossing at a
// vertex is counted on one edge only.
inline bool enters(const EdgePair& s) { return s.sp0 < 0.0 && s.sp1 >= 0.0 && s.sq0 >= 0.0 && s.sq1 < 0.0; }
inline bool leaves(const EdgePair& s) { return s.sp0 >= 0.0 && s.sp1 < 0.0 && s.sq0 < 0.0 && s.sq1 >= 0.0; }

// The crossing point on p's edge i: p_i + t (p_(i+1) - p_i), t = sp0 / (sp0 - sp1), the clip's
// formula on the original edge (sp0 and sp1 have opposite signs, or sp1 is 0: t in [0, 1]).
inline Vec2 crossingPoint(PolygonView p, int i, const EdgePair& s, double* t) {
  *t = s.sp0 / (s.sp0 - s.sp1);
  const Vec2 a = p[i], b = p[nextIndex(i, p.count)];
  return {a.x + *t * (b.x - a.x), a.y + *t * (b.y - a.y)};
}

}  // namespace

ChainOutcome overlapFromCrossings(PolygonView p, PolygonView q, CrossingEdges e, ContactGeometry* out,
                                  OverlapPolygon* overlapOut, ChainDepth* depth) {
  const int n = p.count, m = q.count;
  const int a = e.enterP, b = e.enterQ, c = e.exitP, d = e.exitQ;
  if (a >= n || c >= n || b >= m || d >= m) return ChainOutcome::NotTheCrossings;
  const EdgePair s1 = edgePairSides(p, a, q, b);
  const EdgePair s2 = edgePairSides(p, c, q, d);
  if (!enters(s1) || !leaves(s2)) return ChainOutcome::NotTheCrossings;
  double t1, t2;
  const Vec2 x1 = crossingPoint(p, a, s1, &t1);
  const Vec2 x2 = crossingPoint(p, c, s2, &t2);
  // Both crossings on one edge: the chain between them is empty, so X1 must come first along it.
  if (a == c && !(t1 <= t2)) return ChainOutcome::NotTheCrossings;
  if (b == d && !(dot(x1 - x2, q[nextIndex(b, m)] - q[b]) >= 0.0)) return ChainOutcome::NotTheCrossings;
  const int chainP = c >= a ? c - a : c - a + n;  // p_(a+1) .. p_c
  const int chainQ = b >= d ? b - d : b - d + m;  // q_(d+1) .. q_b
  ChainDepth checked;  // the checks run when the caller keeps no depth
  ChainDepth& chainDepth = depth != nullptr ? *depth : checked;
  if (!chainDepth.skip) {
    bool inside = true;
    double smallest = chainP + chainQ == 0 ? 0.0 : INFINITY;  // no chain vertex: nothing to keep
    for (int k = 0, v = a; k < chainP; ++k) {
      v = nextIndex(v, n);
      insideWithDepth(q, p[v], &inside, &smallest);
    }
    for (int k = 0, v = d; k < chainQ; ++k) {
      v = nextIndex(v, m);
      insideWithDepth(p, q[v], &inside, &smallest);
    }
    if (!inside) return ChainOutcome::NotTheCrossings;
    chainDepth.depth = std::isfinite(smallest) ? std::sqrt(smallest) : 0.0;
  }

  // Shoelace about X1 over X1, p-chain, X2, q-chain (the closing term about X1 vanishes).
  double twice = 0.0;
  Vec2 previous = x1;
  auto add = [&](Vec2 v) {
    twice += (previous.x - x1.x) * (v.y - x1.y) - (previous.y - x1.y) * (v.x - x1.x);
    previous = v;
  };
  for (int k = 0, v = a; k < chainP; ++k) {
    v = nextIndex(v, n);
    add(p[v]);
  }
  add(x2);
  for (int k = 0, v = d; k < chainQ; ++k) {
    v = nextIndex(v, m);
    add(q[v]);
  }
  const double area = 0.5 * twice;
  if (!(area > 0.0)) return ChainOutcome::NoArea;

  // S_q: the q-chain's summed outward normals, rightPerp(X1 - X2) (docs/model.md section 4).
  // The clip's limit |S_q| > 1e-12 sqrt(area), squared (one square root fewer on the path).
  const Vec2 sQ = rightPerp(x1 - x2);
  const double sSquared = dot(sQ, sQ);
  if (!(sSquared > 1e-24 * area)) return ChainOutcome::NotTheCrossings;
  const double sLength = std::sqrt(sSquared);
  ContactGeometry g;
  g.area = area;
  g.normal = (-1.0 / sLength) * sQ;
  g.lineStart = x2;
  g.lineEnd = x1;
  g.point = 0.5 * (g.lineStart + g.lineEnd);
  g.lineLength = sLength;  // |X1 - X2|
  *out = g;
  if (overlapOut != nullptr) {
    overlapOut->clear();
    overlapOut->push(x1);
    for (int k = 0, v = a; k < chainP; ++k) overlapOut->push(p[v = nextIndex(v, n)]);
    overlapOut->push(x2);
    for (int k = 0, v = d; k < chainQ; ++k) overlapOut->push(q[v = nextIndex(v, m)]);
  }
  return ChainOutcome::Overlap;
}

bool findCrossingEdges(PolygonView p, PolygonView q, CrossingEdges* e) {
  int entering = 0, leaving = 0;
  CrossingEdges found;
  for (int i = 0; i < p.count; ++i) {
    for (int j = 0; j < q.count; ++j) {
      const EdgePair s = edgePairSides(p, i, q, j);
      if (enters(s)) {
        if (++entering > 1) return false;
        found.enterP = static_cast<std::uint8_t>(i);
        found.enterQ = static_cast<std::uint8_t>(j);
      } else if (leaves(s)) {
        if (++leaving > 1) return false;
        found.exitP = static_cast<std::uint8_t>(i);
        found.exitQ = static_cast<std::uint8_t>(j);
      }
    }
  }
  if (entering != 1 || leaving != 1) return false;
  *e = found;
  return true;
}

}  // namespace polycrack

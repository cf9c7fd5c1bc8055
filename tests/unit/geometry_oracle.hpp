#pragma once
// Shared helpers of the geometry tests (tests only, never linked into the library):
//  - reproducible random convex polygons of 3..12 vertices with random size, aspect ratio,
//    orientation and position, and random relative placements of a pair;
//  - conversions to Boost.Geometry, the independent oracle for areas, crossings and distances;
//  - an independent segment-by-segment list of the points where two outlines cross, with the
//    sine of the crossing angle (the condition number of each crossing point);
//  - an exact rational clip (Boost.Multiprecision) for cases where double oracles are too coarse.
//
// Boost.Geometry 1.74 rescales overlay inputs to an integer grid by default
// (BOOST_GEOMETRY_USE_RESCALING); measured on the random pairs of convex_intersection_test that
// limits its intersection areas to ~3e-7 relative (the exact rational clip agrees with
// intersectConvex to 1e-14 where Boost's rescaled answer is off by 2.6e-7). Without rescaling
// (the default of later Boost versions) it agrees with the exact clip to 1e-14, so the oracle
// must be compiled with BOOST_GEOMETRY_NO_ROBUSTNESS, before any Boost.Geometry header.
#if defined(BOOST_GEOMETRY_CORE_CONFIG_HPP) && !defined(BOOST_GEOMETRY_NO_ROBUSTNESS)
#error "include geometry_oracle.hpp before any Boost.Geometry header"
#endif
#ifndef BOOST_GEOMETRY_NO_ROBUSTNESS
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#endif
// Boost 1.74's own headers include deprecated Boost headers, which print a #pragma message in
// every build; this is Boost's documented switch to silence those messages.
#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#endif
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "polycrack/core/rng.hpp"
#include "polycrack/core/vec2.hpp"
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack::test {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
// Counter-clockwise, closed (first point repeated): Boost's best-tested configuration.
using BgPolygon = bg::model::polygon<BgPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BgLinestring = bg::model::linestring<BgPoint>;

// Unit roundoff of double, u = 2^-53.
inline constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2.0;

// --- small polygon utilities --------------------------------------------------------------------

inline ConvexPolygon translated(const ConvexPolygon& p, Vec2 d) {
  ConvexPolygon out = p;
  for (int i = 0; i < out.count; ++i) out[i] = p[i] + d;
  return out;
}

// p rotated by `angle` about the point c.
inline ConvexPolygon rotatedAbout(const ConvexPolygon& p, Vec2 c, double angle) {
  const Rotation r = Rotation::fromAngle(angle);
  ConvexPolygon out = p;
  for (int i = 0; i < out.count; ++i) out[i] = c + r.apply(p[i] - c);
  return out;
}

inline double perimeter(const ConvexPolygon& p) {
  double sum = 0.0;
  for (int i = 0; i < p.count; ++i) sum += length(p[(i + 1) % p.count] - p[i]);
  return sum;
}

// Largest |coordinate| of the vertices (the scale of the absolute roundoff of a coordinate).
inline double maxAbsCoordinate(const ConvexPolygon& p) {
  double m = 0.0;
  for (int i = 0; i < p.count; ++i) m = std::max({m, std::abs(p[i].x), std::abs(p[i].y)});
  return m;
}

inline double boundingRadiusOf(const ConvexPolygon& p) {
  return boundingRadius(p.data(), p.count, centroid(p));
}

inline ConvexPolygon makePolygon(std::initializer_list<Vec2> vertices) {
  ConvexPolygon p;
  for (Vec2 v : vertices) p.push(v);
  return p;
}

// Projection interval [min, max] of p onto the direction s.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};
inline Interval project(const ConvexPolygon& p, Vec2 s) {
  Interval r{dot(s, p[0]), dot(s, p[0])};
  for (int i = 1; i < p.count; ++i) {
    r.lo = std::min(r.lo, dot(s, p[i]));
    r.hi = std::max(r.hi, dot(s, p[i]));
  }
  return r;
}

// --- random convex polygons ----------------------------------------------------------------------

// Valtr's algorithm (1995): a uniformly random convex n-gon in the unit square, up to translation.
// Coordinates sorted and split into two chains give n edge vectors that sum to zero; sorted by
// angle they form a convex polygon.
inline std::vector<Vec2> valtrPolygon(Rng& rng, int n) {
  std::vector<double> xs(static_cast<std::size_t>(n)), ys(static_cast<std::size_t>(n));
  for (auto& x : xs) x = rng.uniform01();
  for (auto& y : ys) y = rng.uniform01();
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  auto chainVectors = [&rng, n](const std::vector<double>& c) {
    std::vector<double> d;
    double lastTop = c.front(), lastBottom = c.front();
    for (int i = 1; i + 1 < n; ++i) {
      const double v = c[static_cast<std::size_t>(i)];
      if (rng.uniform01() < 0.5) {
        d.push_back(v - lastTop);
        lastTop = v;
      } else {
        d.push_back(lastBottom - v);
        lastBottom = v;
      }
    }
    d.push_back(c.back() - lastTop);
    d.push_back(lastBottom - c.back());
    return d;
  };
  std::vector<double> dx = chainVectors(xs), dy = chainVectors(ys);
  // Random pairing of the x and y components (Fisher-Yates with our own uniform mapping).
  for (std::size_t i = dy.size() - 1; i > 0; --i) {
    const auto j = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(i + 1));
    std::swap(dy[i], dy[std::min(j, i)]);
  }
  std::vector<Vec2> e(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = {dx[i], dy[i]};
  std::sort(e.begin(), e.end(), [](Vec2 a, Vec2 b) { return std::atan2(a.y, a.x) < std::atan2(b.y, b.x); });
  std::vector<Vec2> v(e.size());
  Vec2 at{};
  for (std::size_t i = 0; i < e.size(); ++i) {
    v[i] = at;
    at += e[i];
  }
  return v;
}

// Vertices on an ellipse at sorted random angles (strictly convex by construction).
inline std::vector<Vec2> ellipsePolygon(Rng& rng, int n) {
  std::vector<double> angles(static_cast<std::size_t>(n));
  for (auto& a : angles) a = 2.0 * M_PI * rng.uniform01();
  std::sort(angles.begin(), angles.end());
  std::vector<Vec2> v;
  for (double a : angles) v.push_back({std::cos(a), std::sin(a)});
  return v;
}

// Minimum relative turn of a polygon: min over vertices of cross(e_in, e_out) / (|e_in| |e_out|)
// (the sine of the exterior angle), and the shortest edge relative to the bounding radius.
inline bool wellShaped(const ConvexPolygon& p, double minSine, double minRelativeEdge) {
  if (!isConvexCounterClockwise(p.data(), p.count)) return false;
  const double r = boundingRadiusOf(p);
  for (int i = 0; i < p.count; ++i) {
    const Vec2 a = p[(i + 1) % p.count] - p[i];
    const Vec2 b = p[(i + 2) % p.count] - p[(i + 1) % p.count];
    if (length(a) < minRelativeEdge * r) return false;
    if (cross(a, b) < minSine * length(a) * length(b)) return false;
  }
  return true;
}

struct RandomPolygonSpec {
  int minVertices = 3;
  int maxVertices = 12;
  double maxAspect = 6.0;  // largest stretch of one axis against the other, >= 1
};

// Random convex polygon with bounding radius `radius` about the centroid `centre`: a Valtr or an
// ellipse polygon, stretched by a random aspect ratio, rotated at random. Regenerated until it
// is strictly convex with every exterior angle above ~1e-3 rad and no edge below 1e-3 of the
// radius, so that "generic" pairs are not accidentally degenerate.
inline ConvexPolygon randomConvexPolygon(Rng& rng, Vec2 centre, double radius,
                                         const RandomPolygonSpec& spec = {}) {
  for (;;) {
    const int n = spec.minVertices +
                  static_cast<int>(rng.uniform01() * (spec.maxVertices - spec.minVertices + 1));
    std::vector<Vec2> v = rng.uniform01() < 0.5 ? valtrPolygon(rng, n) : ellipsePolygon(rng, n);
    const double aspect = std::exp(rng.uniform01() * std::log(spec.maxAspect));
    const Rotation rot = Rotation::fromAngle(2.0 * M_PI * rng.uniform01());
    ConvexPolygon p;
    for (Vec2 w : v) p.push(rot.apply(Vec2{w.x * aspect, w.y}));
    const Vec2 c = centroid(p);
    const double r = boundingRadius(p.data(), p.count, c);
    if (!(r > 0.0)) continue;
    for (int i = 0; i < p.count; ++i) p[i] = centre + (radius / r) * (p[i] - c);
    if (wellShaped(p, 1e-3, 1e-3)) return p;
  }
}

// A random pair at a random relative placement: q's centroid at distance t (r_p + r_q) from p's
// along a random direction, t uniform in [0, tMax] (t >= 1: disjoint bounding circles, so
// tMax slightly above 1 covers disjoint, touching-near and deep overlap alike). Half of the
// pairs live at unit scale near the origin, half at the scale of the specimen (cell size
// 1.4 mm, positions anywhere in a 10 cm square), where absolute roundoff is relatively larger.
struct RandomPair {
  ConvexPolygon p;
  ConvexPolygon q;
  double scale = 0.0;  // cell size of the pair [m]
};
inline RandomPair randomPair(Rng& rng, double tMax = 1.1, const RandomPolygonSpec& spec = {}) {
  RandomPair pair;
  const bool specimenScale = rng.uniform01() < 0.5;
  pair.scale = specimenScale ? 1.4e-3 : 1.0;
  const Vec2 origin = specimenScale ? Vec2{0.1 * rng.uniform01(), 0.1 * rng.uniform01()} : Vec2{};
  // Radii between 0.25 and 2.5 cells, so that one may be up to 10x the other.
  const double rp = pair.scale * 0.25 * std::exp(rng.uniform01() * std::log(10.0));
  const double rq = pair.scale * 0.25 * std::exp(rng.uniform01() * std::log(10.0));
  const double phi = 2.0 * M_PI * rng.uniform01();
  const double t = tMax * rng.uniform01();
  pair.p = randomConvexPolygon(rng, origin, rp, spec);
  pair.q = randomConvexPolygon(rng, origin + t * (rp + rq) * Vec2{std::cos(phi), std::sin(phi)}, rq, spec);
  return pair;
}

// --- Boost.Geometry oracle ----------------------------------------------------------------------

inline BgPolygon toBoost(const ConvexPolygon& p) {
  BgPolygon out;
  for (int i = 0; i < p.count; ++i) bg::append(out.outer(), BgPoint(p[i].x, p[i].y));
  bg::append(out.outer(), BgPoint(p[0].x, p[0].y));
  return out;
}

// The outline as a closed linestring (first point repeated).
inline BgLinestring boundaryLinestring(const ConvexPolygon& p) {
  BgLinestring out;
  for (int i = 0; i <= p.count; ++i) bg::append(out, BgPoint(p[i % p.count].x, p[i % p.count].y));
  return out;
}

inline double oracleOverlapArea(const ConvexPolygon& p, const ConvexPolygon& q) {
  std::vector<BgPolygon> pieces;
  bg::intersection(toBoost(p), toBoost(q), pieces);
  double sum = 0.0;
  for (const BgPolygon& piece : pieces) sum += bg::area(piece);
  return sum;
}

// Points where the two outlines meet, by Boost's linestring/linestring intersection, with
// duplicates (closer than `mergeDistance`) merged.
inline std::vector<Vec2> oracleBoundaryCrossings(const ConvexPolygon& p, const ConvexPolygon& q,
                                                 double mergeDistance) {
  std::vector<BgPoint> raw;
  bg::intersection(boundaryLinestring(p), boundaryLinestring(q), raw);
  std::vector<Vec2> out;
  for (const BgPoint& b : raw) {
    const Vec2 v{b.x(), b.y()};
    bool seen = false;
    for (Vec2 w : out) seen |= length(v - w) <= mergeDistance;
    if (!seen) out.push_back(v);
  }
  return out;
}

// --- independent segment crossings ---------------------------------------------------------------

struct Crossing {
  Vec2 point;
  double sine = 0.0;  // |sin| of the angle between the two crossing edges
};

// Proper crossings of the outlines, edge against edge: the end points of each edge lie strictly
// on opposite sides of the other edge's line. Touching and collinear contacts are not listed,
// so for a generic pair (no vertex on the other outline) this is the full crossing set.
inline std::vector<Crossing> properCrossings(const ConvexPolygon& p, const ConvexPolygon& q) {
  std::vector<Crossing> out;
  for (int i = 0; i < p.count; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.count];
    for (int j = 0; j < q.count; ++j) {
      const Vec2 c = q[j], d = q[(j + 1) % q.count];
      const double sa = cross(d - c, a - c), sb = cross(d - c, b - c);
      const double sc = cross(b - a, c - a), sd = cross(b - a, d - a);
      if (!((sa < 0.0) != (sb < 0.0) && sa != 0.0 && sb != 0.0)) continue;
      if (!((sc < 0.0) != (sd < 0.0) && sc != 0.0 && sd != 0.0)) continue;
      const double t = sa / (sa - sb);
      Crossing x;
      x.point = a + t * (b - a);
      x.sine = std::abs(cross(b - a, d - c)) / (length(b - a) * length(d - c));
      out.push_back(x);
    }
  }
  return out;
}

// Sine of the smallest crossing angle of a list (1 for none): the condition number of its points.
inline double minSine(const std::vector<Crossing>& crossings) {
  double s = 1.0;
  for (const Crossing& c : crossings) s = std::min(s, c.sine);
  return s;
}

// Per-pair scales of the overlap tolerances.
struct OverlapScales {
  double x = 0.0;          // X: largest |coordinate| of the two polygons
  double r = 0.0;          // R: smaller bounding radius
  double minArea = 0.0;    // smaller polygon area
  double areaRound = 0.0;  // absolute roundoff of a clipped area: 64 u X R (vertex error u X
                           // times an overlap perimeter <= 2 pi R, with a safety factor ~10)
};
inline OverlapScales overlapScales(const ConvexPolygon& p, const ConvexPolygon& q) {
  OverlapScales s;
  s.x = std::max(maxAbsCoordinate(p), maxAbsCoordinate(q));
  s.r = std::min(boundingRadiusOf(p), boundingRadiusOf(q));
  s.minArea = std::min(signedArea(p), signedArea(q));
  s.areaRound = 64.0 * kUnitRoundoff * s.x * s.r;
  return s;
}

// Independent area gradient: S_q = sum over the edges of q of rightPerp(part of the edge inside
// p), the outward normals of q's outline inside p times their lengths (Cyrus-Beck clip of each
// edge of q against p). Moving q by dx changes the overlap area by S_q . dx (to first order),
// and intersectConvex's normal must be -S_q / |S_q|.
inline Vec2 chainNormalSum(const ConvexPolygon& p, const ConvexPolygon& q) {
  Vec2 sum{};
  for (int j = 0; j < q.count; ++j) {
    const Vec2 a = q[j], b = q[(j + 1) % q.count];
    double t0 = 0.0, t1 = 1.0;
    bool empty = false;
    for (int i = 0; i < p.count && !empty; ++i) {
      const Vec2 v = p[i], e = p[(i + 1) % p.count] - v;
      const double f0 = cross(e, a - v), f1 = cross(e, b - v);
      if (f0 < 0.0 && f1 < 0.0) empty = true;
      else if (f0 < 0.0) t0 = std::max(t0, f0 / (f0 - f1));
      else if (f1 < 0.0) t1 = std::min(t1, f0 / (f0 - f1));
    }
    if (empty || !(t1 > t0)) continue;
    const Vec2 piece = (t1 - t0) * (b - a);
    sum += Vec2{piece.y, -piece.x};
  }
  return sum;
}

// --- exact rational oracle -----------------------------------------------------------------------

// Exact area of the intersection of two convex CCW polygons whose vertices are the given doubles
// (every double is a rational), by Sutherland-Hodgman in rational arithmetic. Slow: a few
// polygons per test only.
inline double exactOverlapArea(const ConvexPolygon& p, const ConvexPolygon& q) {
  using Q = boost::multiprecision::cpp_rational;
  struct P2 {
    Q x, y;
  };
  std::vector<P2> cur;
  for (int i = 0; i < p.count; ++i) cur.push_back({Q(p[i].x), Q(p[i].y)});
  for (int j = 0; j < q.count && !cur.empty(); ++j) {
    const P2 a{Q(q[j].x), Q(q[j].y)};
    const P2 b{Q(q[(j + 1) % q.count].x), Q(q[(j + 1) % q.count].y)};
    auto side = [&](const P2& v) { return (b.x - a.x) * (v.y - a.y) - (b.y - a.y) * (v.x - a.x); };
    std::vector<P2> next;
    for (std::size_t k = 0; k < cur.size(); ++k) {
      const P2& u = cur[k];
      const P2& w = cur[(k + 1) % cur.size()];
      const Q su = side(u), sw = side(w);
      if (su >= 0) next.push_back(u);
      if ((su > 0 && sw < 0) || (su < 0 && sw > 0)) {
        const Q t = su / (su - sw);
        next.push_back({u.x + t * (w.x - u.x), u.y + t * (w.y - u.y)});
      }
    }
    cur.swap(next);
  }
  if (cur.size() < 3) return 0.0;
  Q twice = 0;
  for (std::size_t k = 0; k < cur.size(); ++k) {
    const P2& u = cur[k];
    const P2& w = cur[(k + 1) % cur.size()];
    twice += u.x * w.y - u.y * w.x;
  }
  return static_cast<double>(Q(twice / 2));
}

// Signed separation along the best edge normal, in doubles: max over the unit outward edge
// normals n of either polygon of (min over the other of n.v - max over its own of n.v).
// Positive: the gap; negative: the smallest overlap depth of the projections. Used only to
// tell how close to touching a pair is (roundoff ~ u X).
inline double separatingAxisGap(const ConvexPolygon& p, const ConvexPolygon& q) {
  double best = -INFINITY;
  for (int pass = 0; pass < 2; ++pass) {
    const ConvexPolygon& a = pass == 0 ? p : q;
    const ConvexPolygon& b = pass == 0 ? q : p;
    for (int i = 0; i < a.count; ++i) {
      const Vec2 e = a[(i + 1) % a.count] - a[i];
      const Vec2 n = normalized(Vec2{e.y, -e.x});
      best = std::max(best, project(b, n).lo - project(a, n).hi);
    }
  }
  return best;
}

// Exact separating-axis test: true when some edge normal of p or q separates the two vertex
// sets strictly (for convex polygons that is exact separation; touching polygons are not
// separated). Every double is m 2^e with an integer m, so all coordinates become exact integers
// after one common scaling by 2^k; the test then runs in arbitrary-precision integers (no
// rounding, no gcd). For a strictly convex polygon its maximum along its own outward edge normal
// is attained at the edge's vertex.
inline bool exactlySeparated(const ConvexPolygon& p, const ConvexPolygon& q) {
  using Z = boost::multiprecision::cpp_int;
  int k = 0;
  for (const ConvexPolygon* poly : {&p, &q}) {
    for (int i = 0; i < poly->count; ++i) {
      for (double c : {(*poly)[i].x, (*poly)[i].y}) {
        int e = 0;
        if (c != 0.0) std::frexp(c, &e);
        if (c != 0.0) k = std::max(k, 53 - e);
      }
    }
  }
  struct Z2 {
    Z x, y;
  };
  auto toInteger = [k](const ConvexPolygon& poly) {
    std::vector<Z2> out;
    for (int i = 0; i < poly.count; ++i) {
      // ldexp by 2^k is exact while the result stays finite (coordinates below 2^970).
      out.push_back({Z(std::ldexp(poly[i].x, k)), Z(std::ldexp(poly[i].y, k))});
    }
    return out;
  };
  const std::vector<Z2> a0 = toInteger(p), b0 = toInteger(q);
  auto separatedBy = [](const std::vector<Z2>& a, const std::vector<Z2>& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Z2& v = a[i];
      const Z2& w = a[(i + 1) % a.size()];
      const Z ex = w.x - v.x, ey = w.y - v.y;  // outward normal (ey, -ex)
      const Z aMax = ey * v.x - ex * v.y;
      bool all = true;
      for (std::size_t j = 0; j < b.size() && all; ++j) all = ey * b[j].x - ex * b[j].y > aMax;
      if (all) return true;
    }
    return false;
  };
  return separatedBy(a0, b0) || separatedBy(b0, a0);
}

}  // namespace polycrack::test

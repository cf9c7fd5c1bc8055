// findSeparatingVector (Chung & Wang 1996 iteration) and separatedByEdgeAxis (exact separating
// axis test) against Boost.Geometry (intersects, distance) and a reference iteration written from
// the header's pseudocode (docs/model.md section 5, level 3).
//
// Convention (header): touching polygons are not separated; both functions test strictly.
// Oracle: Boost's intersects() (true for touching polygons), so "separated" = !intersects. But
// Boost 1.74 compares with a relative epsilon: it reports gaps up to ~1.2e-9 of the radius as
// touching (measured against an exact test), so wherever Boost's answer is that close to the
// boundary (intersecting with an intersection area <= 1e-9 of the smaller polygon, or disjoint
// at a distance <= 1e-6 of the smaller radius) the exact rational separating-axis test of
// geometry_oracle.hpp decides. Where the polygons are within roundoff of touching (the signed
// separating-axis gap within 64 u X, u = 2^-53, X = largest |coordinate|) the answer depends on
// the rounding of the projections, not on the geometry: such pairs are counted, not judged.
#include "polycrack/geometry/separating_vector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry_oracle.hpp"
#include "support/figures.hpp"
#include "polycrack/geometry/convex_intersection.hpp"

namespace polycrack {
namespace {

using test::kUnitRoundoff;

using test::recordFigure;

constexpr int kRandomPairs = 10000;
constexpr double kCell = 1.4e-3;  // nominal particle size of the paper [m]

double roundoffBand(const ConvexPolygon& p, const ConvexPolygon& q) {
  return 64.0 * kUnitRoundoff * std::max(test::maxAbsCoordinate(p), test::maxAbsCoordinate(q));
}

// The direction s separates strictly: max over P of s.v < min over Q of s.v (all vertices).
bool separates(const ConvexPolygon& p, const ConvexPolygon& q, Vec2 s) {
  return test::project(p, s).hi < test::project(q, s).lo;
}

// Oracle facts of one pair.
struct Oracle {
  bool separated = false;     // exactly, touching = not separated
  bool exactTest = false;     // Boost was too close to call, the exact test decided
  double distance = 0.0;      // Boost distance (0 when Boost reports intersecting)
  bool nearTouching = false;  // within the roundoff band: not judged
};
Oracle oracleOf(const ConvexPolygon& p, const ConvexPolygon& q) {
  const test::BgPolygon bp = test::toBoost(p), bq = test::toBoost(q);
  Oracle o;
  const bool intersects = test::bg::intersects(bp, bq);
  o.distance = intersects ? 0.0 : test::bg::distance(bp, bq);
  const double r = std::min(test::boundingRadiusOf(p), test::boundingRadiusOf(q));
  const double minArea = std::min(signedArea(p), signedArea(q));
  o.exactTest = intersects ? test::oracleOverlapArea(p, q) <= 1e-9 * minArea : o.distance <= 1e-6 * r;
  o.separated = o.exactTest ? test::exactlySeparated(p, q) : !intersects;
  o.nearTouching = o.exactTest && std::abs(test::separatingAxisGap(p, q)) <= roundoffBand(p, q);
  return o;
}

// Reference iteration, written independently from the header's pseudocode:
//   p* = argmax_P s.v, q* = argmin_Q s.v; separated if s.p* < s.q*;
//   else r = (q* - p*) / |q* - p*|, s <- s - 2 (r.s) r.
// Returns the number of iterations that found a separating direction (0: none within the cap).
struct Reference {
  int iterations = 0;
  Vec2 direction;
  double smallestMargin = INFINITY;  // smallest |s.q* - s.p*| / |s| seen (closeness to a tie)
};
Reference referenceIteration(const ConvexPolygon& p, const ConvexPolygon& q, Vec2 s, int cap) {
  Reference ref;
  for (int k = 1; k <= cap; ++k) {
    Vec2 pStar = p[0], qStar = q[0];
    for (int i = 1; i < p.count; ++i) {
      if (dot(s, p[i]) > dot(s, pStar)) pStar = p[i];
    }
    for (int i = 1; i < q.count; ++i) {
      if (dot(s, q[i]) < dot(s, qStar)) qStar = q[i];
    }
    // Second-best support values, to know how close the choice of p*, q* was to a tie.
    double margin = std::abs(dot(s, qStar) - dot(s, pStar));
    for (int i = 0; i < p.count; ++i) {
      if (!(p[i] == pStar)) margin = std::min(margin, dot(s, pStar) - dot(s, p[i]));
    }
    for (int i = 0; i < q.count; ++i) {
      if (!(q[i] == qStar)) margin = std::min(margin, dot(s, q[i]) - dot(s, qStar));
    }
    ref.smallestMargin = std::min(ref.smallestMargin, margin / length(s));
    if (dot(s, pStar) < dot(s, qStar)) {
      ref.iterations = k;
      ref.direction = s;
      return ref;
    }
    const Vec2 r = normalized(qStar - pStar);
    s = s - 2.0 * dot(r, s) * r;
  }
  ref.direction = s;
  return ref;
}

double angleBetween(Vec2 a, Vec2 b) { return std::atan2(std::abs(cross(a, b)), dot(a, b)); }

// Translation t along the unit vector u at which q, first moved so that its centroid sits on
// p's (intersecting), just stops touching p: bisection on Boost's intersects over t, to 1e-15
// of the bracket.
double touchingTranslation(const ConvexPolygon& p, const ConvexPolygon& q, Vec2 u) {
  const ConvexPolygon centred = test::translated(q, centroid(p) - centroid(q));
  const test::BgPolygon bp = test::toBoost(p);
  double lo = 0.0;
  double hi = 2.0 * (test::boundingRadiusOf(p) + test::boundingRadiusOf(q));
  const double bracket = hi;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * bracket; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (test::bg::intersects(bp, test::toBoost(test::translated(centred, mid * u)))) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return hi;
}

// =================================================================================================

// findSeparatingVector never claims separation of an overlapping or touching pair (oracle above,
// cross-checked: a claimed pair has no clip area), for caps 1, 2, 8, 64,
// and a claimed direction separates all vertices strictly. With cap 64 it finds a direction for
// nearly all separated pairs (>= 99% of those farther apart than 1e-2 of the smaller radius,
// measured 100%; the reflection zig-zags slowly for nearly touching pairs, which is what the
// exact fallback is for).
TEST(SeparatingVectorRandom, NeverClaimsSeparationOfOverlappingPairs) {
  Rng rng(11);
  int overlapping = 0, separated = 0, separatedFarEnough = 0, foundFarEnough = 0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 1.3);
    const Oracle o = oracleOf(pair.p, pair.q);
    if (o.nearTouching) continue;
    const Vec2 start = centroid(pair.q) - centroid(pair.p);
    bool found64 = false;
    for (int cap : {1, 2, 8, 64}) {
      Vec2 s = start;
      const bool found = findSeparatingVector(pair.p, pair.q, &s, cap);
      ASSERT_TRUE(std::isfinite(s.x) && std::isfinite(s.y)) << "pair " << i;
      if (found) {
        ASSERT_TRUE(o.separated) << "pair " << i << " cap " << cap;
        EXPECT_EQ(overlapArea(pair.p, pair.q), 0.0) << "pair " << i;
        EXPECT_TRUE(separates(pair.p, pair.q, s)) << "pair " << i << " cap " << cap;
      }
      found64 = found;
    }
    if (!o.separated) {
      ++overlapping;
    } else {
      ++separated;
      const double r = std::min(test::boundingRadiusOf(pair.p), test::boundingRadiusOf(pair.q));
      if (o.distance > 1e-2 * r) {
        ++separatedFarEnough;
        foundFarEnough += found64;
      }
    }
  }
  EXPECT_GT(overlapping, kRandomPairs / 4);
  EXPECT_GT(separated, kRandomPairs / 4);
  EXPECT_GE(foundFarEnough, 0.99 * separatedFarEnough);
  recordFigure("found_with_cap_64_fraction", double(foundFarEnough) / separatedFarEnough);
}

// Pairs placed at controlled, tiny distances from touching (q slid along a random direction to
// the touching translation t*, then moved by +-delta, delta = 1e-6 .. 1e-10 of the radius):
// the iteration must never claim separation of the overlapping ones, and separatedByEdgeAxis
// must classify both sides exactly. Here the exact test is the oracle throughout (most of
// these placements are inside Boost's epsilon).
TEST(SeparatingVectorRandom, NearTouchingPairsAreClassifiedExactly) {
  Rng rng(12);
  int judged = 0;
  for (int i = 0; i < 300; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 0.0);
    const double phi = 2.0 * M_PI * rng.uniform01();
    const Vec2 u{std::cos(phi), std::sin(phi)};
    const double tTouch = touchingTranslation(pair.p, pair.q, u);
    const Vec2 toCentre = centroid(pair.p) - centroid(pair.q);
    const double r0 = std::min(test::boundingRadiusOf(pair.p), test::boundingRadiusOf(pair.q));
    for (double delta : {1e-6, 1e-8, 1e-10, -1e-10, -1e-8, -1e-6}) {
      const ConvexPolygon q = test::translated(pair.q, toCentre + (tTouch + delta * r0) * u);
      const Oracle o = oracleOf(pair.p, q);
      if (o.nearTouching) continue;
      ++judged;
      Vec2 axis{};
      const bool byAxis = separatedByEdgeAxis(pair.p, q, &axis);
      EXPECT_EQ(byAxis, o.separated) << "pair " << i << " delta " << delta;
      if (byAxis) {
        EXPECT_TRUE(separates(pair.p, q, axis)) << "pair " << i << " delta " << delta;
      }
      Vec2 s = u;
      if (findSeparatingVector(pair.p, q, &s, 64)) {
        EXPECT_TRUE(o.separated) << "pair " << i << " delta " << delta;
        EXPECT_TRUE(separates(pair.p, q, s)) << "pair " << i << " delta " << delta;
      }
    }
  }
  EXPECT_GT(judged, 300 * 6 * 9 / 10);
  recordFigure("judged_placements", judged);
}

// separatedByEdgeAxis == oracle on every random pair outside the roundoff band (counted; none
// is expected at random). The axis is an outward edge normal of P or the reverse
// of one of Q, it points from P towards Q (s.(c_Q - c_P) > 0) and separates all vertices.
TEST(SeparatingVectorRandom, EdgeAxisTestAgreesWithBoost) {
  Rng rng(13);
  int nearTouching = 0, separated = 0, overlapping = 0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 1.3);
    const Oracle o = oracleOf(pair.p, pair.q);
    if (o.nearTouching) {
      ++nearTouching;
      continue;
    }
    Vec2 axis{};
    const bool result = separatedByEdgeAxis(pair.p, pair.q, &axis);
    ASSERT_EQ(result, o.separated) << "pair " << i << " distance " << o.distance;
    if (!result) {
      ++overlapping;
      continue;
    }
    ++separated;
    EXPECT_TRUE(separates(pair.p, pair.q, axis)) << "pair " << i;
    EXPECT_GT(dot(axis, centroid(pair.q) - centroid(pair.p)), 0.0) << "pair " << i;
    bool isEdgeNormal = false;
    for (const ConvexPolygon* poly : {&pair.p, &pair.q}) {
      for (int k = 0; k < poly->count; ++k) {
        const Vec2 e = (*poly)[(k + 1) % poly->count] - (*poly)[k];
        const Vec2 outward = poly == &pair.p ? Vec2{e.y, -e.x} : Vec2{-e.y, e.x};
        isEdgeNormal |= angleBetween(axis, outward) <= 1e-12;
      }
    }
    EXPECT_TRUE(isEdgeNormal) << "pair " << i;
  }
  EXPECT_GT(separated, kRandomPairs / 4);
  EXPECT_GT(overlapping, kRandomPairs / 4);
  EXPECT_EQ(nearTouching, 0);
}

// The gap along a separating direction (gapAlong, and the one findSeparatingVector returns from
// its last supports) is a lower bound of the distance between the polygons (Boost.Geometry's
// distance, to the roundoff band of the coordinates), positive exactly when the direction
// separates; along the best edge normal of a pair whose closest points are a vertex and an edge
// it is the distance itself.
TEST(SeparatingVectorRandom, GapAlongADirectionBoundsTheDistance) {
  Rng rng(14);
  int separated = 0, tight = 0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 1.3);
    const Oracle o = oracleOf(pair.p, pair.q);
    if (o.nearTouching || !o.separated || o.distance <= 0.0) continue;
    ++separated;
    const double band = roundoffBand(pair.p, pair.q);  // the rounding of both distances
    Vec2 s = centroid(pair.q) - centroid(pair.p);
    double gap = -1.0;
    if (findSeparatingVector(pair.p, pair.q, &s, 64, &gap)) {
      EXPECT_GT(gap, 0.0) << "pair " << i;
      EXPECT_NEAR(gap, gapAlong(pair.p, pair.q, s), 1e-12 * o.distance) << "pair " << i;
      EXPECT_LE(gap, o.distance + band) << "pair " << i;
    }
    // The best outward edge normal of either polygon.
    double best = -INFINITY;
    for (const ConvexPolygon* poly : {&pair.p, &pair.q}) {
      for (int k = 0; k < poly->count; ++k) {
        const Vec2 e = (*poly)[(k + 1) % poly->count] - (*poly)[k];
        const Vec2 n = poly == &pair.p ? Vec2{e.y, -e.x} : Vec2{-e.y, e.x};
        best = std::max(best, gapAlong(pair.p, pair.q, n));
      }
    }
    EXPECT_GT(best, 0.0) << "pair " << i << ": some edge normal separates a separated pair";
    EXPECT_LE(best, o.distance + band) << "pair " << i;
    tight += best >= o.distance - band;
  }
  EXPECT_GT(separated, kRandomPairs / 4);
  // A vertex against an edge is the usual closest pair of two random convex polygons.
  EXPECT_GT(tight, separated / 2);
  recordFigure("gap_equals_distance_share", static_cast<double>(tight) / separated);
}

// Exact touching (exactly representable coordinates): edge on edge, vertex on edge, vertex on
// vertex are not separated, by either function nor by the exact test; a gap of 1e-12 of the
// side (1.25e-13 m, above the roundoff band 64 u X = 5.3e-15 m at these coordinates) is
// separated by both.
TEST(SeparatingVectorDegenerate, TouchingIsNotSeparatedAndATinyGapIs) {
  const double a = 0.125, x = 0.5, y = 0.25;  // powers of two: all sums below are exact
  const ConvexPolygon p = test::makePolygon({{x, y}, {x + a, y}, {x + a, y + a}, {x, y + a}});
  struct Case {
    ConvexPolygon q;
    Vec2 gapDirection;  // moving q along it opens a gap
  };
  const Case cases[] = {
      {test::makePolygon({{x + a, y}, {x + 2 * a, y}, {x + 2 * a, y + a}, {x + a, y + a}}), {1.0, 0.0}},
      {test::makePolygon({{x + a, y + 0.5 * a}, {x + 2 * a, y}, {x + 2 * a, y + a}}), {1.0, 0.0}},
      {test::makePolygon({{x + a, y + a}, {x + 2 * a, y + a}, {x + 2 * a, y + 2 * a}, {x + a, y + 2 * a}}), {1.0, 1.0}},
  };
  for (const Case& c : cases) {
    ASSERT_TRUE(test::bg::intersects(test::toBoost(p), test::toBoost(c.q)));  // Boost: touching
    ASSERT_FALSE(test::exactlySeparated(p, c.q));
    Vec2 axis{};
    EXPECT_FALSE(separatedByEdgeAxis(p, c.q, &axis));
    EXPECT_FALSE(separatedByEdgeAxis(c.q, p, &axis));
    for (int cap : {1, 16, 1000}) {
      Vec2 s = c.gapDirection;
      EXPECT_FALSE(findSeparatingVector(p, c.q, &s, cap)) << "cap " << cap;
      s = -c.gapDirection;
      EXPECT_FALSE(findSeparatingVector(c.q, p, &s, cap)) << "cap " << cap;
    }
    const ConvexPolygon apart = test::translated(c.q, 1e-12 * a * normalized(c.gapDirection));
    ASSERT_TRUE(test::exactlySeparated(p, apart));  // (inside Boost's epsilon, see the top)
    EXPECT_TRUE(separatedByEdgeAxis(p, apart, &axis));
    EXPECT_TRUE(separates(p, apart, axis));
    Vec2 s = c.gapDirection;
    EXPECT_TRUE(findSeparatingVector(p, apart, &s, 1));  // the gap direction itself separates
    EXPECT_EQ(s, c.gapDirection);                         // and is returned as it is
  }
}

// Cached direction: for separated near pairs (Boost distance <= 0.1 R), the direction found by
// a cold start (from the centre difference, cap 64) is cached; after a small motion of q
// (translation 1e-3 R in a random direction and rotation up to 5e-4 rad, still separated) the
// cached direction separates at the first iteration (cap 1) for >= 90% of the pairs (measured
// 99%: the iteration stops at the first separating direction, whose margin can be smaller than
// the motion for the closest pairs). The test also checks that the cache helps: a cold start
// from the centre difference succeeds at the first iteration less often (measured 23%).
TEST(SeparatingVectorRandom, CachedDirectionConvergesInOneIterationAfterSmallMotion) {
  Rng rng(14);
  int cached = 0, cachedOneIteration = 0, coldOneIteration = 0;
  for (int i = 0; i < 4 * kRandomPairs && cached < 1000; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 1.3);
    const double r = std::min(test::boundingRadiusOf(pair.p), test::boundingRadiusOf(pair.q));
    // Cheap pre-selection (the separating-axis gap is a lower bound of the distance), then the
    // oracle.
    const double gap = test::separatingAxisGap(pair.p, pair.q);
    if (!(gap > 0.0 && gap <= 0.1 * r)) continue;
    const Oracle o = oracleOf(pair.p, pair.q);
    if (!o.separated || o.nearTouching || o.distance > 0.1 * r) continue;
    Vec2 s = centroid(pair.q) - centroid(pair.p);
    if (!findSeparatingVector(pair.p, pair.q, &s, 64)) continue;
    const double phi = 2.0 * M_PI * rng.uniform01();
    const ConvexPolygon moved = test::rotatedAbout(test::translated(pair.q, 1e-3 * r * Vec2{std::cos(phi), std::sin(phi)}),
                                                   centroid(pair.q), 1e-3 * (rng.uniform01() - 0.5));
    const Oracle om = oracleOf(pair.p, moved);
    if (!om.separated || om.nearTouching) continue;
    ++cached;
    Vec2 fromCache = s;
    cachedOneIteration += findSeparatingVector(pair.p, moved, &fromCache, 1);
    Vec2 cold = centroid(moved) - centroid(pair.p);
    coldOneIteration += findSeparatingVector(pair.p, moved, &cold, 1);
  }
  ASSERT_GE(cached, 500);
  EXPECT_GE(cachedOneIteration, 0.90 * cached);
  EXPECT_LT(coldOneIteration, cachedOneIteration);
  recordFigure("cached_one_iteration_fraction", double(cachedOneIteration) / cached);
  recordFigure("cold_one_iteration_fraction", double(coldOneIteration) / cached);
}

// The iteration cap is respected: with cap k the function performs exactly min(k, k*) support
// iterations, k* the count of the reference iteration. Checked on random pairs (overlapping and
// separated) for every cap 0..40: found == (k* <= cap), the returned direction is the reference's
// k-th iterate (angle <= 1e-12 per iteration: rounding of the reflections), and with cap 0 the
// start direction is returned untouched and nothing is found. Pairs whose reference run met a
// near tie between support vertices (margin <= 1e-12 R), where roundoff may pick another
// support point, are skipped (counted).
TEST(SeparatingVectorRandom, IterationCapIsRespected) {
  Rng rng(15);
  int compared = 0, ties = 0, foundLate = 0;
  for (int i = 0; i < 2000; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 1.3);
    const Vec2 start = centroid(pair.q) - centroid(pair.p);
    const double r = std::min(test::boundingRadiusOf(pair.p), test::boundingRadiusOf(pair.q));
    {
      Vec2 s = start;
      EXPECT_FALSE(findSeparatingVector(pair.p, pair.q, &s, 0));
      EXPECT_EQ(s, start);
    }
    const Reference full = referenceIteration(pair.p, pair.q, start, 40);
    if (full.smallestMargin <= 1e-12 * r) {
      ++ties;
      continue;
    }
    ++compared;
    foundLate += full.iterations > 2;
    for (int cap = 1; cap <= 40; ++cap) {
      const Reference ref = referenceIteration(pair.p, pair.q, start, cap);
      Vec2 s = start;
      const bool found = findSeparatingVector(pair.p, pair.q, &s, cap);
      ASSERT_EQ(found, full.iterations != 0 && full.iterations <= cap) << "pair " << i << " cap " << cap;
      EXPECT_LE(angleBetween(s, ref.direction), 1e-12 * cap) << "pair " << i << " cap " << cap;
    }
  }
  EXPECT_GT(compared, 1900);
  EXPECT_GT(foundLate, 20);  // enough pairs need several iterations for the cap to matter (51 here)
  recordFigure("near_ties_skipped", ties);
  recordFigure("found_after_more_than_two_iterations", foundLate);
}

// Overlapping pairs: the iteration stops at the cap (a large one) with a finite unit direction
// and never reports separation; deep overlap, identical and nested polygons included.
TEST(SeparatingVectorDegenerate, OverlappingPairsStopAtTheCap) {
  Rng rng(16);
  int tested = 0;
  for (int i = 0; i < 400; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 0.5);
    if (oracleOf(pair.p, pair.q).separated) continue;
    ++tested;
    for (const ConvexPolygon* q : {&pair.q, &pair.p}) {
      Vec2 s = centroid(*q) - centroid(pair.p);
      EXPECT_FALSE(findSeparatingVector(pair.p, *q, &s, 5000)) << "pair " << i;
      EXPECT_TRUE(std::isfinite(s.x) && std::isfinite(s.y));
      Vec2 axis{};
      EXPECT_FALSE(separatedByEdgeAxis(pair.p, *q, &axis));
    }
  }
  EXPECT_GT(tested, 200);
}

}  // namespace
}  // namespace polycrack

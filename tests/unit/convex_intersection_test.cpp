// intersectConvex / overlapArea against independent oracles (docs/model.md section 4):
//  - Boost.Geometry for overlap areas and outline crossings, an own edge-by-edge crossing list
//    for the conditioning of each crossing, an exact rational clip for slivers;
//  - finite differences of the area for the normal (the area gradient w.r.t. a translation of q
//    is S_q = -L n in the generic case, see convex_intersection.hpp);
//  - closed forms for the degenerate placements.
//
// Notation used in the tolerances: u = 2^-53 (unit roundoff), X = largest |coordinate| of the
// two polygons (absolute roundoff of a coordinate is u X), R = smaller bounding radius,
// sin = sine of the angle at which the two outlines cross (a crossing point computed from
// rounded lines moves by ~u X / sin along the edge), L = contact line length.
#include "polycrack/geometry/convex_intersection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry_oracle.hpp"
#include "support/figures.hpp"

namespace polycrack {
namespace {

using test::kUnitRoundoff;

using test::recordFigure;

constexpr int kRandomPairs = 10000;
constexpr double kCell = 1.4e-3;  // nominal particle size of the paper [m]

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const ContactGeometry& g) {
  return std::isfinite(g.area) && finite(g.normal) && finite(g.point) && finite(g.lineStart) &&
         finite(g.lineEnd) && std::isfinite(g.lineLength);
}

using Scales = test::OverlapScales;
Scales scalesOf(const ConvexPolygon& p, const ConvexPolygon& q) { return test::overlapScales(p, q); }

using test::minSine;

// Point strictly inside a convex CCW polygon (own orientation test, not the code under test).
bool strictlyInside(const ConvexPolygon& poly, Vec2 v) {
  for (int i = 0; i < poly.count; ++i) {
    if (!(cross(poly[(i + 1) % poly.count] - poly[i], v - poly[i]) > 0.0)) return false;
  }
  return true;
}

// Point inside a convex CCW polygon or within `tolerance` of it.
bool insideWithin(const ConvexPolygon& poly, Vec2 v, double tolerance) {
  for (int i = 0; i < poly.count; ++i) {
    const Vec2 e = poly[(i + 1) % poly.count] - poly[i];
    if (cross(e, v - poly[i]) < -tolerance * length(e)) return false;
  }
  return true;
}

// Classification of a pair by its proper outline crossings (independent of the code under test).
enum class Kind { kDisjoint, kContained, kGeneric, kMulti, kOther };
Kind classify(const ConvexPolygon& p, const ConvexPolygon& q, const std::vector<test::Crossing>& c) {
  if (c.empty()) {
    // No crossing: one inside the other exactly when a vertex of one is inside the other.
    return strictlyInside(q, p[0]) || strictlyInside(p, q[0]) ? Kind::kContained : Kind::kDisjoint;
  }
  if (c.size() == 2) return Kind::kGeneric;
  if (c.size() % 2 == 0) return Kind::kMulti;
  return Kind::kOther;
}

// =================================================================================================
// (a) random pairs
// =================================================================================================

// Overlap area against Boost.Geometry: |A - A_boost| <= 1e-9 min(A_p, A_q) + 64 u X R.
// intersectConvex returns true exactly when overlapArea > 0, with the same area.
TEST(ConvexIntersectionRandom, OverlapAreaMatchesBoostGeometry) {
  Rng rng(20240501);
  int overlapping = 0, disjoint = 0;
  double worstRelative = 0.0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng);
    const Scales s = scalesOf(pair.p, pair.q);
    const double oracle = test::oracleOverlapArea(pair.p, pair.q);
    const double area = overlapArea(pair.p, pair.q);
    const double tolerance = 1e-9 * s.minArea + s.areaRound;
    ASSERT_NEAR(area, oracle, tolerance) << "pair " << i;
    worstRelative = std::max(worstRelative, std::abs(area - oracle) / s.minArea);
    ContactGeometry g;
    const bool hit = intersectConvex(pair.p, pair.q, &g);
    ASSERT_EQ(hit, area > 0.0) << "pair " << i;
    if (hit) {
      ASSERT_EQ(g.area, area) << "pair " << i;
      ASSERT_TRUE(finite(g)) << "pair " << i;
      ASSERT_NEAR(length(g.normal), 1.0, 1e-14) << "pair " << i;
      ++overlapping;
    } else {
      ++disjoint;
    }
  }
  // The placement covers both regimes in bulk (t uniform in [0, 1.1] of the radius sum).
  EXPECT_GT(overlapping, kRandomPairs / 4);
  EXPECT_GT(disjoint, kRandomPairs / 10);
  recordFigure("worst_relative_area_error", worstRelative);
}

// Contact line end points against the crossing points of the outlines.
//  generic (two crossings): {lineStart, lineEnd} equals, as a set, the two points of
//    boost::geometry::intersection(ring_p, ring_q) to 1e-9 R + 64 u X / sin;
//  more crossings (deep overlaps of e.g. two triangles): both ends are crossing points, and they
//    are the extreme crossings along the contact line (every crossing projects inside);
//  containment (no crossing): no contact line, ends and point coincide (documented fallback).
TEST(ConvexIntersectionRandom, ContactLineJoinsTheOutlineCrossings) {
  Rng rng(777);
  int generic = 0, multi = 0, contained = 0, other = 0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng);
    const std::vector<test::Crossing> crossings = test::properCrossings(pair.p, pair.q);
    const Kind kind = classify(pair.p, pair.q, crossings);
    if (kind == Kind::kDisjoint) continue;
    const Scales s = scalesOf(pair.p, pair.q);
    ContactGeometry g;
    ASSERT_TRUE(intersectConvex(pair.p, pair.q, &g)) << "pair " << i;
    if (kind == Kind::kContained) {
      ++contained;
      EXPECT_EQ(g.lineStart, g.lineEnd) << "pair " << i;
      EXPECT_EQ(g.lineLength, 0.0) << "pair " << i;
      continue;
    }
    if (kind == Kind::kOther) {
      ++other;
      continue;
    }
    const double tolerance = 1e-9 * s.r + 64.0 * kUnitRoundoff * s.x / minSine(crossings);
    const std::vector<Vec2> oracle = test::oracleBoundaryCrossings(pair.p, pair.q, tolerance);
    // Boost's count must match the independent edge-by-edge count (else the pair is degenerate
    // and the comparison below would not be meaningful).
    ASSERT_EQ(oracle.size(), crossings.size()) << "pair " << i;
    auto distanceToOracle = [&oracle](Vec2 v) {
      double d = INFINITY;
      for (Vec2 w : oracle) d = std::min(d, length(v - w));
      return d;
    };
    EXPECT_LE(distanceToOracle(g.lineStart), tolerance) << "pair " << i;
    EXPECT_LE(distanceToOracle(g.lineEnd), tolerance) << "pair " << i;
    if (kind == Kind::kGeneric) {
      ++generic;
      // As a set: the two ends are the two different crossings.
      const double separation = length(oracle[0] - oracle[1]);
      ASSERT_GT(separation, 2.0 * tolerance) << "pair " << i;
      const bool direct = length(g.lineStart - oracle[0]) <= tolerance && length(g.lineEnd - oracle[1]) <= tolerance;
      const bool swapped = length(g.lineStart - oracle[1]) <= tolerance && length(g.lineEnd - oracle[0]) <= tolerance;
      EXPECT_TRUE(direct || swapped) << "pair " << i;
      EXPECT_NEAR(g.lineLength, separation, 2.0 * tolerance) << "pair " << i;
    } else {
      ++multi;
      const Vec2 t = perp(g.normal);
      const double lo = std::min(dot(t, g.lineStart), dot(t, g.lineEnd));
      const double hi = std::max(dot(t, g.lineStart), dot(t, g.lineEnd));
      for (Vec2 w : oracle) {
        EXPECT_GE(dot(t, w), lo - tolerance) << "pair " << i;
        EXPECT_LE(dot(t, w), hi + tolerance) << "pair " << i;
      }
    }
    // The force point is the midpoint of the contact line.
    EXPECT_LE(length(g.point - 0.5 * (g.lineStart + g.lineEnd)), 4.0 * kUnitRoundoff * s.x) << "pair " << i;
  }
  // Each regime must be represented, so that the checks above cannot pass vacuously. Random
  // pairs have no vertex on the other outline, so "other" (odd crossing counts) stays empty.
  EXPECT_GT(generic, kRandomPairs / 4);
  EXPECT_GT(multi, 50);
  EXPECT_GT(contained, 50);
  EXPECT_EQ(other, 0);
  recordFigure("generic_pairs", generic);
  recordFigure("multi_crossing_pairs", multi);
  recordFigure("contained_pairs", contained);
}

// Roundoff of a chain sum S = sum of run chords: each of the n crossing points carries
// 64 u X / sin (see the header comment), so |S_computed - S| <= n * 64 u X / sin.
double chainSumRoundoff(const Scales& s, const std::vector<test::Crossing>& crossings) {
  return static_cast<double>(crossings.size()) * 64.0 * kUnitRoundoff * s.x / minSine(crossings);
}

// Normal, against the independent gradient S_q = test::chainNormalSum (edges of q clipped to p
// one by one) and against finite differences of the area:
//  - unit; n = -S_q / |S_q| to 4 e_S / |S_q| + 1e-14, e_S = chainSumRoundoff (both sides carry
//    e_S; pairs with |S_q| <= 8 e_S, where the direction is lost in roundoff, are counted);
//  - generic pairs: perpendicular to the contact line, |n . (c2 - c1)| <= 1e-12 R (roundoff of
//    a sum of edge vectors), and |S_q| = L to 2 e_S;
//  - central differences of the area with step h = 1e-7 R give S_q to
//    2 n h / sin (a change of crossing edge inside the step bends S_q, whose rate is <= n / sin)
//    + 2 * 64 u X R / h (area roundoff) + e_S, so dA/dx_q . n < 0 wherever |S_q| exceeds twice
//    that bound: moving q along +n lowers the overlap.
TEST(ConvexIntersectionRandom, NormalIsTheAreaGradientDirection) {
  Rng rng(4242);
  int checked = 0, tooSmallForDifferences = 0, illConditioned = 0, multi = 0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng);
    const std::vector<test::Crossing> crossings = test::properCrossings(pair.p, pair.q);
    const Kind kind = classify(pair.p, pair.q, crossings);
    if (kind != Kind::kGeneric && kind != Kind::kMulti) continue;
    multi += kind == Kind::kMulti;
    const Scales s = scalesOf(pair.p, pair.q);
    ContactGeometry g;
    ASSERT_TRUE(intersectConvex(pair.p, pair.q, &g)) << "pair " << i;
    EXPECT_NEAR(length(g.normal), 1.0, 1e-14) << "pair " << i;
    const Vec2 sQ = test::chainNormalSum(pair.p, pair.q);
    const double eS = chainSumRoundoff(s, crossings);
    if (kind == Kind::kGeneric) {
      EXPECT_LE(std::abs(dot(g.normal, g.lineEnd - g.lineStart)), 1e-12 * s.r) << "pair " << i;
      EXPECT_NEAR(length(sQ), g.lineLength, 2.0 * eS) << "pair " << i;
    }
    if (length(sQ) <= 8.0 * eS) {
      ++illConditioned;
      continue;
    }
    EXPECT_LE(length(g.normal + normalized(sQ)), 4.0 * eS / length(sQ) + 1e-14) << "pair " << i;
    const double h = 1e-7 * s.r;
    auto areaAt = [&](Vec2 d) { return overlapArea(pair.p, test::translated(pair.q, d)); };
    const Vec2 grad{(areaAt({h, 0.0}) - areaAt({-h, 0.0})) / (2.0 * h),
                    (areaAt({0.0, h}) - areaAt({0.0, -h})) / (2.0 * h)};
    const double bound = 2.0 * static_cast<double>(crossings.size()) * h / minSine(crossings) +
                         2.0 * s.areaRound / h + eS;
    EXPECT_LE(length(grad - sQ), bound) << "pair " << i;
    if (length(sQ) > 2.0 * bound) {
      EXPECT_LT(dot(grad, g.normal), 0.0) << "pair " << i;
      ++checked;
    } else {
      ++tooSmallForDifferences;
    }
  }
  EXPECT_GT(checked, kRandomPairs / 4);
  EXPECT_GT(multi, 50);
  EXPECT_LT(tooSmallForDifferences + illConditioned, checked / 20);
  recordFigure("gradient_sign_checked", checked);
  recordFigure("too_small_for_differences", tooSmallForDifferences);
  recordFigure("ill_conditioned_chain_sum", illConditioned);
}

// Swapping p and q: same area (1e-12 relative to the smaller polygon + 2 * 64 u X R), opposite
// normal and same force point. In exact arithmetic S_p = -S_q (the overlap outline is closed)
// and the crossings are the same points, so only roundoff separates the two answers:
// contact point to 2 * 64 u X / sin, normal to 2 * (4 e_S / |S_q| + 1e-14) (twice the bound of
// the previous test); contained pairs use the centroid fallback, exactly antisymmetric.
TEST(ConvexIntersectionRandom, SwappingPAndQFlipsTheNormalOnly) {
  Rng rng(99);
  int compared = 0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng);
    ContactGeometry a, b;
    const bool hitA = intersectConvex(pair.p, pair.q, &a);
    const bool hitB = intersectConvex(pair.q, pair.p, &b);
    const Scales s = scalesOf(pair.p, pair.q);
    if (!hitA || !hitB) {
      // Both must agree unless the overlap is within roundoff of zero.
      EXPECT_LE(std::max(hitA ? a.area : 0.0, hitB ? b.area : 0.0), 2.0 * s.areaRound) << "pair " << i;
      continue;
    }
    ++compared;
    EXPECT_NEAR(a.area, b.area, 1e-12 * s.minArea + 2.0 * s.areaRound) << "pair " << i;
    const std::vector<test::Crossing> crossings = test::properCrossings(pair.p, pair.q);
    const Kind kind = classify(pair.p, pair.q, crossings);
    if (kind == Kind::kContained) {
      EXPECT_EQ(a.normal, -b.normal) << "pair " << i;
      EXPECT_LE(length(a.point - b.point), 1e-12 * s.r + 64.0 * kUnitRoundoff * s.x) << "pair " << i;
      continue;
    }
    EXPECT_LE(length(a.point - b.point), 2.0 * 64.0 * kUnitRoundoff * s.x / minSine(crossings)) << "pair " << i;
    const double sQ = length(test::chainNormalSum(pair.p, pair.q));
    const double eS = chainSumRoundoff(s, crossings);
    if (sQ > 8.0 * eS) {
      EXPECT_LE(length(a.normal + b.normal), 2.0 * (4.0 * eS / sQ + 1e-14)) << "pair " << i;
    }
  }
  EXPECT_GT(compared, kRandomPairs / 4);
}

// =================================================================================================
// (c) continuity
// =================================================================================================

// Moving q by delta = 1e-9 R in a random direction, pairs with the same number n of crossings
// before and after (each crossing slides along the fixed edge at a rate <= 1 / sin, so the
// chain sum S_q = sum of run chords changes by <= n (delta + 2 * 64 u X) / sin =: dS):
//   |dA|     <= |S_q| delta + dS delta + 2 * 64 u X R      (|grad_q A| = |S_q|, = L if n = 2);
//   |dn|     <= 2 dS / |S_q|                               (n = -S_q / |S_q|);
//   n = 2: |dpoint| <= (delta + 2 * 64 u X) / sin          (the chord midpoint moves at most as
//                                                           fast as the crossings).
// sin is the smaller crossing sine of the two configurations (a crossing may change edges).
// For n > 2 the force point is the midpoint of the two extreme crossings along the tangent
// (convex_intersection.cpp); it jumps where two crossings swap their order along the tangent
// (and where crossings appear or vanish), so it is not asserted here; the figure
// multi_crossing_point_jumps counts the moves that exceeded the two-crossing bound.
TEST(ConvexIntersectionContinuity, SmallMoveOfQGivesSmallChanges) {
  Rng rng(31337);
  int generic = 0, multi = 0, multiPointJumps = 0;
  for (int i = 0; i < kRandomPairs / 2; ++i) {
    const test::RandomPair pair = test::randomPair(rng, 0.9);
    const Scales s = scalesOf(pair.p, pair.q);
    const double phi = 2.0 * M_PI * rng.uniform01();
    const double delta = 1e-9 * s.r;
    const ConvexPolygon moved = test::translated(pair.q, delta * Vec2{std::cos(phi), std::sin(phi)});
    const auto c0 = test::properCrossings(pair.p, pair.q);
    const auto c1 = test::properCrossings(pair.p, moved);
    if (c0.size() < 2 || c0.size() != c1.size() || c0.size() % 2 != 0) continue;
    ContactGeometry a, b;
    ASSERT_TRUE(intersectConvex(pair.p, pair.q, &a));
    ASSERT_TRUE(intersectConvex(pair.p, moved, &b));
    const double sine = std::min(minSine(c0), minSine(c1));
    const double round = 64.0 * kUnitRoundoff * s.x;
    const double sQ = length(test::chainNormalSum(pair.p, pair.q));
    const double dS = static_cast<double>(c0.size()) * (delta + 2.0 * round) / sine;
    if (sQ <= 8.0 * chainSumRoundoff(s, c0)) continue;  // direction lost in roundoff (see above)
    EXPECT_LE(std::abs(b.area - a.area), (sQ + dS) * delta + 2.0 * s.areaRound) << "pair " << i;
    EXPECT_LE(length(b.normal - a.normal), 2.0 * dS / sQ) << "pair " << i;
    const double pointBound = (delta + 2.0 * round) / sine;
    if (c0.size() == 2) {
      ++generic;
      EXPECT_LE(length(b.point - a.point), pointBound) << "pair " << i;
    } else {
      ++multi;
      multiPointJumps += length(b.point - a.point) > pointBound;
    }
  }
  EXPECT_GT(generic, kRandomPairs / 10);
  EXPECT_GT(multi, 50);
  recordFigure("multi_crossing_point_jumps", multiPointJumps);
  recordFigure("multi_crossing_pairs_moved", multi);
}

// Sweep of q straight across p (from disjoint through the deepest overlap to disjoint again) in
// 1000 steps of length ds. The area is Lipschitz: |A_k+1 - A_k| <= min(perimeter) ds (+ roundoff,
// 2 * 64 u X R). Where both configurations have two crossings the area also integrates the
// contact normal: A_k+1 - A_k = 1/2 (g_k + g_k+1) . ds u with g = -L n (trapezoid rule, exact for
// the piecewise linear gradient except across a change of crossing edge: ds^2 * 4 / sin).
TEST(ConvexIntersectionContinuity, SweepAcrossGivesLipschitzAreaThatIntegratesTheNormal) {
  Rng rng(2718);
  constexpr int kSteps = 1000;
  int trapezoidChecks = 0;
  for (int sweep = 0; sweep < 30; ++sweep) {
    const test::RandomPair pair = test::randomPair(rng, 0.0);  // concentric, then moved
    const double rp = test::boundingRadiusOf(pair.p), rq = test::boundingRadiusOf(pair.q);
    const double phi = 2.0 * M_PI * rng.uniform01();
    const Vec2 dir{std::cos(phi), std::sin(phi)};
    const double span = 1.05 * (rp + rq);
    const double ds = 2.0 * span / kSteps;
    const double lipschitz = std::min(test::perimeter(pair.p), test::perimeter(pair.q)) * ds;
    const Scales s = scalesOf(pair.p, test::translated(pair.q, span * dir));
    double previousArea = 0.0;
    ContactGeometry previous;
    bool previousGeneric = false;
    double previousSine = 1.0;
    for (int k = 0; k <= kSteps; ++k) {
      const ConvexPolygon q = test::translated(pair.q, (-span + k * ds) * dir);
      ContactGeometry g;
      const bool hit = intersectConvex(pair.p, q, &g);
      const double area = hit ? g.area : 0.0;
      ASSERT_TRUE(!hit || finite(g)) << "sweep " << sweep << " step " << k;
      const auto crossings = test::properCrossings(pair.p, q);
      const bool generic = hit && crossings.size() == 2;
      if (k > 0) {
        EXPECT_LE(std::abs(area - previousArea), lipschitz + 2.0 * s.areaRound)
            << "sweep " << sweep << " step " << k;
        if (generic && previousGeneric) {
          const double sine = std::min(previousSine, minSine(crossings));
          const double predicted = -0.5 * ds * dot(g.lineLength * g.normal + previous.lineLength * previous.normal, dir);
          EXPECT_NEAR(area - previousArea, predicted, 4.0 * ds * ds / sine + 2.0 * s.areaRound)
              << "sweep " << sweep << " step " << k;
          ++trapezoidChecks;
        }
      }
      previousArea = area;
      previous = g;
      previousGeneric = generic;
      previousSine = generic ? minSine(crossings) : 1.0;
    }
    EXPECT_EQ(previousArea, 0.0) << "sweep " << sweep << " must end disjoint";
  }
  EXPECT_GT(trapezoidChecks, 30 * kSteps / 10);
}

// =================================================================================================
// (b) degenerate placements
// =================================================================================================

// Axis-aligned box [x0, x1] x [y0, y1], CCW.
ConvexPolygon box(double x0, double y0, double x1, double y1) {
  return test::makePolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

const Vec2 kOrigin{0.05, 0.03};  // a position inside the 10 cm specimen [m]

// Touching outlines have no overlap area: false, `out` untouched, overlapArea 0. Exact
// coordinates make the touch exact: edge on edge (full and partial), vertex on edge, vertex on
// vertex. Rotated copies are touching only up to the rounding of their vertices: the area must
// stay within the roundoff 64 u X R, and the answer finite.
TEST(ConvexIntersectionDegenerate, TouchingGivesNoOverlap) {
  const double a = kCell, x = kOrigin.x, y = kOrigin.y;
  const ConvexPolygon p = box(x, y, x + a, y + a);
  const ConvexPolygon touching[] = {
      box(x + a, y, x + 2 * a, y + a),                                      // edge on edge
      box(x + a, y + 0.5 * a, x + 2 * a, y + 1.5 * a),                      // half the edge
      test::makePolygon({{x + a, y + 0.5 * a}, {x + 2 * a, y}, {x + 2 * a, y + a}}),  // vertex on edge
      box(x + a, y + a, x + 2 * a, y + 2 * a),                              // vertex on vertex
  };
  for (const ConvexPolygon& q : touching) {
    for (int swap = 0; swap < 2; ++swap) {
      const ConvexPolygon& first = swap ? q : p;
      const ConvexPolygon& second = swap ? p : q;
      ContactGeometry g;
      g.area = -1.0;  // sentinel: must stay untouched
      EXPECT_FALSE(intersectConvex(first, second, &g));
      EXPECT_EQ(g.area, -1.0);
      EXPECT_EQ(overlapArea(first, second), 0.0);
    }
  }
  // Rotated edge-on-edge touch at 100 angles.
  for (int k = 0; k < 100; ++k) {
    const double angle = 0.0628 * k + 0.001;
    const Vec2 c = kOrigin + Vec2{a, 0.5 * a};
    const ConvexPolygon pr = test::rotatedAbout(p, c, angle);
    const ConvexPolygon qr = test::rotatedAbout(touching[0], c, angle);
    const Scales s = scalesOf(pr, qr);
    ContactGeometry g;
    if (intersectConvex(pr, qr, &g)) {
      EXPECT_TRUE(finite(g));
      EXPECT_LE(g.area, s.areaRound) << "angle " << angle;
    }
    EXPECT_LE(overlapArea(pr, qr), s.areaRound) << "angle " << angle;
  }
}

// Aligned squares side by side, overlapping by depth d (shared, exactly collinear top and bottom
// edges). Overlap = d x a; the crossings are ill-defined (the outlines overlap along segments)
// and the code keeps a shared edge with the label of p, so the q-chain is q's inner edge alone
// and n = (1, 0) exactly, along the line of centres (tolerance 1e-12 rad). Rotated and placed
// anywhere the edges are collinear only up to rounding and either label may win: then the
// normal may tilt by up to atan(d / a) (a shared piece of length <= d joins the chain), the
// bound asserted here, and must stay finite. Area d a to 1e-9 relative (+ roundoff).
TEST(ConvexIntersectionDegenerate, SharedCollinearEdgesGiveNormalAlongCentreLine) {
  const double a = kCell, x = kOrigin.x, y = kOrigin.y;
  for (double depth : {1e-6, 1e-3, 1e-2, 0.1, 0.5}) {
    const double d = depth * a;
    const ConvexPolygon p = box(x, y, x + a, y + a);
    const ConvexPolygon q = box(x + a - d, y, x + 2 * a - d, y + a);
    const double dEff = (x + a) - (x + a - d);  // depth as rounded into the coordinates
    ContactGeometry g;
    ASSERT_TRUE(intersectConvex(p, q, &g));
    EXPECT_NEAR(g.area, dEff * a, 1e-12 * dEff * a);
    EXPECT_NEAR(g.normal.x, 1.0, 1e-12);
    EXPECT_NEAR(g.normal.y, 0.0, 1e-12);
    ContactGeometry h;
    ASSERT_TRUE(intersectConvex(q, p, &h));
    EXPECT_NEAR(h.normal.x, -1.0, 1e-12);
    EXPECT_NEAR(h.normal.y, 0.0, 1e-12);
    // Rotations about a point far from the origin: collinearity only up to rounding.
    for (int k = 0; k < 200; ++k) {
      const double angle = 0.0314159 * k + 1e-3;
      const Vec2 c = kOrigin + Vec2{a, 0.5 * a};
      const ConvexPolygon pr = test::rotatedAbout(p, c, angle);
      const ConvexPolygon qr = test::rotatedAbout(q, c, angle);
      const Scales s = scalesOf(pr, qr);
      ContactGeometry r;
      ASSERT_TRUE(intersectConvex(pr, qr, &r)) << "depth " << depth << " angle " << angle;
      ASSERT_TRUE(finite(r));
      EXPECT_NEAR(r.area, dEff * a, 1e-9 * dEff * a + s.areaRound) << "depth " << depth << " angle " << angle;
      const Vec2 centreLine = normalized(centroid(qr) - centroid(pr));
      const double tilt = std::atan2(std::abs(cross(centreLine, r.normal)), dot(centreLine, r.normal));
      EXPECT_LE(tilt, std::atan(d / a) * (1.0 + 1e-6) + 1e-9) << "depth " << depth << " angle " << angle;
    }
  }
}

// The normal of the paper's chord definition is not continuous where two edges become exactly
// collinear. Squares [0, a]^2 and [a - d, 2a - d] x [e, a + e] (d: depth, e: vertical offset):
//   e > 0: crossings (a, e) and (a - d, a): n = (a - e, d) / |.|, tilted up by atan(d / (a - e));
//   e < 0: crossings (a - d, 0) and (a, a + e): n = (a + e, -d) / |.|, tilted down;
//   e = 0: shared edges, n = (1, 0).
// So as q slides past the collinear position the normal jumps by 2 sin(atan(d / a)) <= 2 d / a,
// proportional to overlap depth over edge length, while the area d (a - |e|) stays continuous.
// The jump is inherent in the definition (the gradient S_q of the area jumps the same way); the
// test pins the derived normals and bounds the jump by C d / a with C = 2.
TEST(ConvexIntersectionContinuity, CollinearEdgesGiveNormalJumpBoundedByDepthOverLength) {
  const double a = kCell, x = kOrigin.x, y = kOrigin.y;
  const ConvexPolygon p = box(x, y, x + a, y + a);
  for (double depth : {1e-4, 1e-3, 1e-2, 1e-1}) {
    const double d = depth * a;
    const double eta = 1e-9 * a;
    ContactGeometry up, mid, down;
    const ConvexPolygon qUp = box(x + a - d, y + eta, x + 2 * a - d, y + a + eta);
    const ConvexPolygon qMid = box(x + a - d, y, x + 2 * a - d, y + a);
    const ConvexPolygon qDown = box(x + a - d, y - eta, x + 2 * a - d, y + a - eta);
    ASSERT_TRUE(intersectConvex(p, qUp, &up));
    ASSERT_TRUE(intersectConvex(p, qMid, &mid));
    ASSERT_TRUE(intersectConvex(p, qDown, &down));
    // Expected normals from the crossing points of the rounded coordinates (chord c1 -> c2
    // along q's chain inside p; n = perp(c2 - c1) / |c2 - c1|).
    const Vec2 upChord = Vec2{x + a, qUp[0].y} - Vec2{qUp[0].x, y + a};
    const Vec2 downChord = Vec2{qDown[0].x, y} - Vec2{x + a, qDown[2].y};
    const Vec2 nUp = normalized(perp(upChord)), nDown = normalized(perp(downChord));
    EXPECT_LE(length(up.normal - nUp), 1e-12) << "depth " << depth;
    EXPECT_LE(length(down.normal - nDown), 1e-12) << "depth " << depth;
    EXPECT_LE(length(mid.normal - Vec2{1.0, 0.0}), 1e-12) << "depth " << depth;
    const double jump = length(up.normal - down.normal);
    EXPECT_LE(jump, 2.0 * d / (a - eta) * (1.0 + 1e-9)) << "depth " << depth;
    EXPECT_GE(jump, 1.9 * d / a) << "depth " << depth << ": the kink is real, see comment";
    // The area is continuous: |A(+-eta) - A(0)| <= d eta (+ roundoff).
    EXPECT_NEAR(up.area, mid.area, d * eta * 1.01 + 1e-28);
    EXPECT_NEAR(down.area, mid.area, d * eta * 1.01 + 1e-28);
  }
}

// A vertex of q exactly on p's edge (the crossing point is a vertex). p = [0, a]^2 and the
// triangle q = (a, 0.2a), (1.5a, 0.8a), (0.6a, 0.8a) (all relative to kOrigin): the overlap is
// the triangle (a, 0.2a), (a, 0.8a), (0.6a, 0.8a), area 1/2 * 0.4a * 0.6a = 0.12 a^2 (checked
// against the exact rational clip, 1e-12); crossings (a, 0.2a), (a, 0.8a), so n = (1, 0) and the
// point (a, 0.5a). Moving q by +-delta along x (vertex out of / into p): the crossings slide
// along q's edges whose sines against p's edge are 0.5/|(0.5, 0.6)| and 0.4/|(-0.4, 0.6)| >= 0.55,
// so |dpoint| <= delta / 0.55 and |dn| <= 2 delta / (0.55 * 0.6 a) (+ roundoff).
// The same with p and q swapped gives -n and the same point.
TEST(ConvexIntersectionDegenerate, VertexOnEdge) {
  const double a = kCell, x = kOrigin.x, y = kOrigin.y;
  const ConvexPolygon p = box(x, y, x + a, y + a);
  const ConvexPolygon q = test::makePolygon({{x + a, y + 0.2 * a}, {x + 1.5 * a, y + 0.8 * a}, {x + 0.6 * a, y + 0.8 * a}});
  const double round = 64.0 * kUnitRoundoff * x;
  for (int swap = 0; swap < 2; ++swap) {
    const ConvexPolygon& first = swap ? q : p;
    const ConvexPolygon& second = swap ? p : q;
    const double sign = swap ? -1.0 : 1.0;
    ContactGeometry g;
    ASSERT_TRUE(intersectConvex(first, second, &g));
    EXPECT_NEAR(g.area, test::exactOverlapArea(p, q), 1e-12 * g.area);
    EXPECT_NEAR(g.area, 0.12 * a * a, 1e-9 * a * a);
    EXPECT_LE(length(g.normal - sign * Vec2{1.0, 0.0}), 1e-12);
    EXPECT_LE(length(g.point - Vec2{x + a, y + 0.5 * a}), round);
    for (double delta : {1e-9 * a, -1e-9 * a}) {
      const ConvexPolygon moved = test::translated(q, {delta, 0.0});
      ContactGeometry m;
      ASSERT_TRUE(swap ? intersectConvex(moved, p, &m) : intersectConvex(p, moved, &m));
      EXPECT_LE(length(m.point - g.point), (std::abs(delta) + 2 * round) / 0.55) << "delta " << delta;
      EXPECT_LE(length(m.normal - g.normal), 2.0 * (std::abs(delta) + 2 * round) / (0.55 * 0.6 * a)) << "delta " << delta;
      EXPECT_NEAR(m.area, g.area, 0.6 * a * std::abs(delta) + 2.0 * 64.0 * kUnitRoundoff * x * a);
    }
  }
}

// One polygon inside the other (no crossing, S_q = 0): the overlap is the inner polygon (area
// to 1e-12 relative), the documented fallback gives a finite unit normal along the centroid
// difference (or +x when the centroids coincide) and the point at the inner centroid
// (1e-12 R + 64 u X). Both roles, random shapes, inner touching the outer boundary included.
TEST(ConvexIntersectionDegenerate, OneInsideTheOther) {
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const ConvexPolygon outer = test::randomConvexPolygon(rng, kOrigin, kCell);
    const Vec2 c = centroid(outer);
    // Inner: the outer shrunk about a point between centroid and vertex 0 (scale 0.2..0.9),
    // or exactly scaled about its vertex 0 so that two inner edges lie on the outer ones.
    const double f = 0.2 + 0.7 * rng.uniform01();
    const bool touchesBoundary = i % 4 == 0;
    const Vec2 pivot = touchesBoundary ? outer[0] : c + 0.3 * (outer[0] - c);
    ConvexPolygon inner = outer;
    for (int k = 0; k < inner.count; ++k) inner[k] = pivot + f * (outer[k] - pivot);
    const Scales s = scalesOf(outer, inner);
    for (int swap = 0; swap < 2; ++swap) {
      const ConvexPolygon& p = swap ? inner : outer;
      const ConvexPolygon& q = swap ? outer : inner;
      ContactGeometry g;
      ASSERT_TRUE(intersectConvex(p, q, &g)) << "case " << i;
      ASSERT_TRUE(finite(g));
      EXPECT_NEAR(g.area, signedArea(inner), 1e-12 * signedArea(inner) + s.areaRound) << "case " << i;
      EXPECT_NEAR(length(g.normal), 1.0, 1e-14);
      if (!touchesBoundary) {
        EXPECT_LE(length(g.normal - normalized(centroid(q) - centroid(p))), 1e-12) << "case " << i;
        EXPECT_LE(length(g.point - centroid(inner)), 1e-12 * s.r + 64.0 * kUnitRoundoff * s.x) << "case " << i;
      } else {
        // Edges on the outer outline may carry either label (collinear only up to rounding);
        // whatever the branch, the force point must lie in the inner polygon.
        EXPECT_TRUE(insideWithin(inner, g.point, 64.0 * kUnitRoundoff * s.x)) << "case " << i;
      }
    }
  }
}

// Identical polygons: overlap = the polygon (1e-14 relative), finite unit normal, the point at
// the centroid; also for identical rotated copies (same double coordinates).
TEST(ConvexIntersectionDegenerate, IdenticalPolygons) {
  Rng rng(6);
  for (int i = 0; i < 200; ++i) {
    const ConvexPolygon p = test::randomConvexPolygon(rng, kOrigin + Vec2{0.01 * rng.uniform01(), 0.0}, kCell);
    const ConvexPolygon q = p;
    ContactGeometry g;
    ASSERT_TRUE(intersectConvex(p, q, &g));
    ASSERT_TRUE(finite(g));
    EXPECT_NEAR(g.area, signedArea(p), 1e-14 * signedArea(p));
    EXPECT_NEAR(length(g.normal), 1.0, 1e-14);
    EXPECT_LE(length(g.point - centroid(p)), 64.0 * kUnitRoundoff * kOrigin.x);
  }
}

// Slivers of 1e-12 of the cell area, at specimen coordinates:
//  corner poke: a square rotated by 45 deg whose corner enters p's edge by h = 1e-6 a (overlap
//    a right triangle of legs sqrt(2) h, area h^2 = 1e-12 a^2), at random positions and angles;
//    its vertices are well conditioned, so the area must match the exact rational clip to 1e-6
//    relative;
//  near-parallel edges: q's edge crosses p's edge at the angle alpha = 2.5e-12 and leaves p
//    through the far edge (area 0.405 alpha a^2 = 1e-12 a^2). That crossing is ill conditioned:
//    a vertex rounded by u X against a sliver width of ~1e-15 m moves it by u X / alpha along
//    the edge, which changes the area by ~u X a / 2 (relative ~3e-3 here), so no algorithm in
//    doubles reaches 1e-6 of this sliver; the bound is |dA| <= 64 u X a (roundoff of a strip
//    of width 64 u X along the sliver). No NaN, unit normal, force point in the sliver's box.
TEST(ConvexIntersectionDegenerate, SliversAreFiniteAndAccurate) {
  Rng rng(7);
  const double a = kCell;
  for (int i = 0; i < 100; ++i) {
    const Vec2 o = kOrigin + Vec2{0.02 * rng.uniform01(), 0.02 * rng.uniform01()};
    const double turn = 2.0 * M_PI * rng.uniform01();
    const ConvexPolygon p = test::rotatedAbout(box(o.x, o.y, o.x + a, o.y + a), o, turn);
    // Corner poke into p's edge 0 (from o along the rotated x axis), from outside (below).
    const double h = 1e-6 * a;
    const Vec2 ex = Rotation::fromAngle(turn).apply({1.0, 0.0});
    const Vec2 ey = perp(ex);
    const Vec2 tip = o + (0.3 + 0.4 * rng.uniform01()) * a * ex + h * ey;
    const double r = 0.5 * a;  // circumradius of the diamond
    const ConvexPolygon q = test::makePolygon({tip, tip - r * ex - r * ey, tip - 2.0 * r * ey, tip + r * ex - r * ey});
    const double exact = test::exactOverlapArea(p, q);
    ASSERT_GT(exact, 0.0);
    EXPECT_NEAR(exact, h * h, 1e-3 * h * h);  // the rounded construction is close to h^2
    ContactGeometry g;
    ASSERT_TRUE(intersectConvex(p, q, &g)) << "case " << i;
    ASSERT_TRUE(finite(g));
    EXPECT_NEAR(g.area, exact, 1e-6 * exact) << "case " << i;
    EXPECT_NEAR(overlapArea(q, p), exact, 1e-6 * exact) << "case " << i;
    EXPECT_NEAR(length(g.normal), 1.0, 1e-14);
    EXPECT_LE(length(g.point - (tip - h * ey)), 1e-3 * h) << "case " << i;
  }
  for (int i = 0; i < 100; ++i) {
    const Vec2 o = kOrigin + Vec2{0.02 * rng.uniform01(), 0.02 * rng.uniform01()};
    const double turn = 2.0 * M_PI * rng.uniform01();
    const Rotation rot = Rotation::fromAngle(turn);
    const Vec2 ex = rot.apply({1.0, 0.0}), ey = perp(ex);
    const ConvexPolygon p = test::rotatedAbout(box(o.x, o.y, o.x + a, o.y + a), o, turn);
    // q: a quadrilateral below p whose top edge is the line y = alpha (x - 0.1 a) in p's frame;
    // it cuts the sliver triangle (0.1a, 0), (a, 0), (a, 0.9 alpha a), area 0.405 alpha a^2.
    const double alpha = 1e-12 / 0.405;
    auto at = [&](double lx, double ly) { return o + lx * ex + ly * ey; };
    const ConvexPolygon q = test::makePolygon({at(-0.5 * a, -a), at(1.5 * a, -a), at(1.5 * a, 1.4 * alpha * a),
                                               at(-0.5 * a, -0.6 * alpha * a)});
    ASSERT_TRUE(isConvexCounterClockwise(q.data(), q.count));
    const double exact = test::exactOverlapArea(p, q);
    // The rounded construction is a sliver of about 1e-12 a^2 (its top vertices carry u X
    // against an offset of ~1e-15 m, hence the loose band).
    EXPECT_GT(exact, 0.5e-12 * a * a);
    EXPECT_LT(exact, 1.5e-12 * a * a);
    const double x = test::maxAbsCoordinate(q);
    const double bound = 64.0 * kUnitRoundoff * x * a;
    ContactGeometry g;
    const bool hit = intersectConvex(p, q, &g);
    EXPECT_NEAR(hit ? g.area : 0.0, exact, bound) << "case " << i;
    EXPECT_NEAR(overlapArea(q, p), exact, bound) << "case " << i;
    ASSERT_TRUE(hit) << "case " << i;
    ASSERT_TRUE(finite(g)) << "case " << i;
    EXPECT_NEAR(length(g.normal), 1.0, 1e-14);
    // Force point inside the sliver's box [0.1a, a] x [0, 0.9 alpha a], the ill-conditioned
    // crossing being free to slide by 64 u X / alpha along p's edge.
    const double along = dot(g.point - o, ex), across = dot(g.point - o, ey);
    EXPECT_GE(along, 0.1 * a - 64.0 * kUnitRoundoff * x / alpha) << "case " << i;
    EXPECT_LE(along, a + 64.0 * kUnitRoundoff * x) << "case " << i;
    EXPECT_GE(across, -64.0 * kUnitRoundoff * x) << "case " << i;
    EXPECT_LE(across, 0.9 * alpha * a + 64.0 * kUnitRoundoff * x) << "case " << i;
  }
}

}  // namespace
}  // namespace polycrack

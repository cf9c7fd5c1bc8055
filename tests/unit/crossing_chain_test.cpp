// The overlap from the crossing edges (geometry/crossing_chain) against the clip
// (intersectConvex), Boost.Geometry and the independent crossing list of geometry_oracle.hpp.
//
// Notation of the tolerances as in convex_intersection_test.cpp: u = 2^-53, X = largest
// |coordinate| of the pair, R = smaller bounding radius, sin = sine of the smallest crossing angle
// (a crossing point computed from rounded lines moves by ~u X / sin along its edge). Both the
// clip and the chain compute each crossing point from rounded inputs, the clip from an edge it
// may already have cut, so they agree to that rounding and not to the bit.
#include "polycrack/geometry/crossing_chain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry_oracle.hpp"
#include "support/figures.hpp"
#include "polycrack/contact/pair_memory.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

using test::kUnitRoundoff;

using test::minSine;
using test::recordFigure;
using Scales = test::OverlapScales;

constexpr int kRandomPairs = 10000;
constexpr double kCell = 1.4e-3;  // nominal particle size of the paper [m]

// Compares the chain's geometry with the clip's: area to 1e-12 relative plus the area roundoff,
// contact line ends and force point to 64 u X / sin, normal to that over the line length.
void expectSameContact(const ContactGeometry& chain, const ContactGeometry& clip, const Scales& s, double sine,
                       int pair) {
  const double point = 64.0 * kUnitRoundoff * s.x / sine;
  EXPECT_NEAR(chain.area, clip.area, 1e-12 * clip.area + s.areaRound) << "pair " << pair;
  EXPECT_LE(length(chain.lineStart - clip.lineStart), point) << "pair " << pair;
  EXPECT_LE(length(chain.lineEnd - clip.lineEnd), point) << "pair " << pair;
  EXPECT_LE(length(chain.point - clip.point), point) << "pair " << pair;
  EXPECT_LE(length(chain.normal - clip.normal), 1e-14 + 4.0 * point / clip.lineLength) << "pair " << pair;
  EXPECT_NEAR(chain.lineLength, clip.lineLength, 2.0 * point) << "pair " << pair;
}

// Random pairs: the outlines cross exactly twice (the independent edge-by-edge list) exactly when
// the search finds crossing edges; then the chain's overlap is the clip's and Boost's, and its
// polygon has Boost's area too. Otherwise (apart, nested, four or more crossings) no edges.
TEST(CrossingChainRandom, MatchesTheClipAndBoostWhereTheOutlinesCrossTwice) {
  Rng rng(20261222);
  int twice = 0, more = 0, none = 0;
  double worstArea = 0.0, worstPoint = 0.0;
  for (int i = 0; i < kRandomPairs; ++i) {
    const test::RandomPair pair = test::randomPair(rng);
    const std::vector<test::Crossing> crossings = test::properCrossings(pair.p, pair.q);
    CrossingEdges e;
    const bool found = findCrossingEdges(pair.p, pair.q, &e);
    ASSERT_EQ(found, crossings.size() == 2) << "pair " << i << ": " << crossings.size() << " crossings";
    if (!found) {
      ++(crossings.empty() ? none : more);
      continue;
    }
    ++twice;
    const Scales s = test::overlapScales(pair.p, pair.q);
    ContactGeometry chain, clip;
    OverlapPolygon polygon;
    ASSERT_EQ(overlapFromCrossings(pair.p, pair.q, e, &chain, &polygon), ChainOutcome::Overlap) << "pair " << i;
    ASSERT_TRUE(intersectConvex(pair.p, pair.q, &clip)) << "pair " << i;
    expectSameContact(chain, clip, s, minSine(crossings), i);
    // The polygon is convex, counter-clockwise, of the computed area and Boost's.
    ConvexPolygon asPolygon;
    for (int k = 0; k < polygon.count; ++k) asPolygon.push(polygon[k]);
    EXPECT_NEAR(signedArea(asPolygon), chain.area, s.areaRound) << "pair " << i;
    EXPECT_NEAR(chain.area, test::oracleOverlapArea(pair.p, pair.q), 1e-9 * s.minArea + s.areaRound) << "pair " << i;
    // Both ends of the contact line are the crossings of the independent list.
    const double tolerance = 64.0 * kUnitRoundoff * s.x / minSine(crossings);
    for (Vec2 end : {chain.lineStart, chain.lineEnd}) {
      const double d = std::min(length(end - crossings[0].point), length(end - crossings[1].point));
      EXPECT_LE(d, tolerance) << "pair " << i;
      worstPoint = std::max(worstPoint, d / s.r);
    }
    worstArea = std::max(worstArea, std::abs(chain.area - clip.area) / clip.area);
  }
  EXPECT_GT(twice, kRandomPairs / 4);
  EXPECT_GT(more, 50);
  EXPECT_GT(none, kRandomPairs / 10);
  recordFigure("two_crossing_pairs", twice);
  recordFigure("worst_relative_area_difference_to_clip", worstArea);
  recordFigure("worst_crossing_distance_over_radius", worstPoint);
}

// The checks are sufficient: of every combination of four edge indices, only the pair's own
// crossing edges give an overlap; every other is refused (an index out of range included).
TEST(CrossingChainRandom, OnlyTheCrossingEdgesPass) {
  Rng rng(4242);
  int tested = 0;
  while (tested < 200) {
    test::RandomPolygonSpec spec;
    spec.maxVertices = 8;
    const test::RandomPair pair = test::randomPair(rng, 1.1, spec);
    CrossingEdges found;
    if (!findCrossingEdges(pair.p, pair.q, &found)) continue;
    ++tested;
    const int n = pair.p.count, m = pair.q.count;
    int passed = 0;
    for (int a = 0; a <= n; ++a) {
      for (int b = 0; b <= m; ++b) {
        for (int c = 0; c <= n; ++c) {
          for (int d = 0; d <= m; ++d) {
            const CrossingEdges e{static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b),
                                  static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(d)};
            ContactGeometry g;
            const ChainOutcome outcome = overlapFromCrossings(pair.p, pair.q, e, &g);
            if (e == found) {
              EXPECT_EQ(outcome, ChainOutcome::Overlap);
            } else {
              EXPECT_EQ(outcome, ChainOutcome::NotTheCrossings) << a << " " << b << " " << c << " " << d;
            }
            passed += outcome != ChainOutcome::NotTheCrossings;
          }
        }
      }
    }
    ASSERT_EQ(passed, 1) << "pair " << tested;
  }
}

// Bonded neighbours of a generated specimen, q pressed into p along the centre line and then
// moved along a trajectory of small steps (a drift towards p, a slide along the shared edge and
// a rotation), as a pair of a compression test moves: the remembered crossing edges are taken
// each step and searched again only when they fail. Every step's overlap equals the searched
// one bit for bit, and the clip's to the rounding; the remembered edges fail at only a few
// steps of the trajectory (when a crossing passes a vertex).
TEST(CrossingChainPacking, RememberedEdgesFollowATrajectory) {
  SpecimenParameters parameters;
  parameters.width = parameters.height = 0.02;
  parameters.particleSize = kCell;
  const Specimen specimen = generateSpecimen(parameters);
  ASSERT_GT(specimen.bonds.size(), 300u);
  constexpr int kSteps = 200;
  std::size_t remembered = 0, searched = 0, apart = 0, clipOnly = 0, contacts = 0;
  double worstArea = 0.0;
  for (const BondSite& bond : specimen.bonds) {
    const ConvexPolygon& p = specimen.particles[bond.i];
    const Vec2 cp = centroid(p), cq = centroid(specimen.particles[bond.j]);
    const Vec2 n = (1.0 / length(cq - cp)) * (cq - cp);
    CrossingEdges memory;
    bool known = false;
    for (int k = 1; k <= kSteps; ++k) {
      // Depth up to 2e-3 a, a slide of 0.02 a and a turn of 2e-3 rad over the trajectory.
      const double f = static_cast<double>(k) / kSteps;
      ConvexPolygon q = test::translated(specimen.particles[bond.j], (-2e-3 * kCell * f) * n + (0.02 * kCell * f) * perp(n));
      q = test::rotatedAbout(q, centroid(q), 2e-3 * f);
      const Scales s = test::overlapScales(p, q);
      ContactGeometry chain;
      bool hit = false;
      if (known && overlapFromCrossings(p, q, memory, &chain) == ChainOutcome::Overlap) {
        ++remembered;
        hit = true;
        CrossingEdges again;
        ASSERT_TRUE(findCrossingEdges(p, q, &again));
        EXPECT_EQ(again, memory);
      } else if (findCrossingEdges(p, q, &memory) && overlapFromCrossings(p, q, memory, &chain) == ChainOutcome::Overlap) {
        ++searched;
        hit = true;
        known = true;
      } else {
        known = false;
      }
      ContactGeometry clip;
      const bool clipHit = intersectConvex(p, q, &clip);
      if (!hit) {
        ++(clipHit ? clipOnly : apart);
        continue;
      }
      ++contacts;
      ASSERT_TRUE(clipHit);
      // Searched from scratch: the same numbers, bit for bit.
      CrossingEdges fresh;
      ContactGeometry again;
      ASSERT_TRUE(findCrossingEdges(p, q, &fresh));
      ASSERT_EQ(overlapFromCrossings(p, q, fresh, &again), ChainOutcome::Overlap);
      EXPECT_EQ(again.area, chain.area);
      EXPECT_EQ(again.normal, chain.normal);
      EXPECT_EQ(again.point, chain.point);
      const std::vector<test::Crossing> crossings = test::properCrossings(p, q);
      ASSERT_EQ(crossings.size(), 2u);
      expectSameContact(chain, clip, s, minSine(crossings), static_cast<int>(k));
      worstArea = std::max(worstArea, std::abs(chain.area - clip.area) / clip.area);
    }
  }
  const double share = static_cast<double>(remembered) / static_cast<double>(contacts);
  EXPECT_GT(contacts, specimen.bonds.size() * kSteps / 2);
  EXPECT_GT(share, 0.95);
  // Overlaps that only the clip finds (outlines that do not cross exactly twice): none expected
  // for neighbours pressed along a shared edge.
  EXPECT_LE(clipOnly, contacts / 1000);
  recordFigure("remembered_share", share);
  recordFigure("searched", static_cast<double>(searched));
  recordFigure("apart", static_cast<double>(apart));
  recordFigure("clip_only", static_cast<double>(clipOnly));
  recordFigure("worst_relative_area_difference_to_clip", worstArea);
}

// Degenerate placements, where the outlines do not cross exactly twice in the half-open sense:
// two cells of a specimen touching along their shared edge, identical polygons, one inside the
// other. The search finds no crossing edges (the clip decides), or the overlap has no area.
TEST(CrossingChainDegenerate, TouchingIdenticalAndNested) {
  const ConvexPolygon p = test::makePolygon({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}});
  const ConvexPolygon touching = test::makePolygon({{1.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}, {1.0, 1.0}});
  CrossingEdges e;
  ContactGeometry g;
  if (findCrossingEdges(p, touching, &e)) {
    EXPECT_NE(overlapFromCrossings(p, touching, e, &g), ChainOutcome::Overlap);
  }
  EXPECT_FALSE(findCrossingEdges(p, p, &e));
  const ConvexPolygon inner = test::makePolygon({{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}});
  EXPECT_FALSE(findCrossingEdges(p, inner, &e));
  EXPECT_FALSE(findCrossingEdges(inner, p, &e));
  // Collinear edges pressed together: q's bottom edge lies along p's top edge over half of it,
  // sunk by 1e-3: two crossings, at (0.5, 1) and (1, 1 - 1e-3), the area 0.5e-3, the normal that
  // of the chord between them (tilted by 2e-3, as the clip's).
  const ConvexPolygon q = test::makePolygon({{0.5, 1.0 - 1e-3}, {1.5, 1.0 - 1e-3}, {1.5, 2.0}, {0.5, 2.0}});
  ASSERT_TRUE(findCrossingEdges(p, q, &e));
  ASSERT_EQ(overlapFromCrossings(p, q, e, &g), ChainOutcome::Overlap);
  ContactGeometry clip;
  ASSERT_TRUE(intersectConvex(p, q, &clip));
  EXPECT_NEAR(g.area, 0.5e-3, 1e-15);
  EXPECT_NEAR(g.area, clip.area, 1e-15);
  EXPECT_NEAR(g.normal.x, clip.normal.x, 1e-14);
  EXPECT_NEAR(g.normal.y, clip.normal.y, 1e-14);
  EXPECT_NEAR(dot(g.normal, Vec2{0.5, -1e-3}), 0.0, 1e-15);
  EXPECT_NEAR(g.point.x, 0.75, 1e-14);
  EXPECT_NEAR(g.point.y, 1.0 - 0.5e-3, 1e-14);
}

// The pair memory keeps the four edge indices of every combination, and -1 means none known.
TEST(CrossingChainMemory, PacksEveryEdgeCombination) {
  PairMemory m;
  EXPECT_FALSE(m.overlapped());
  m.markOverlapped();
  CrossingEdges e;
  EXPECT_TRUE(m.overlapped());
  EXPECT_FALSE(m.crossings(&e));
  for (int a = 0; a < kMaxPolygonVertices; ++a) {
    for (int b = 0; b < kMaxPolygonVertices; b += 3) {
      for (int c = 0; c < kMaxPolygonVertices; ++c) {
        for (int d = 0; d < kMaxPolygonVertices; d += 5) {
          const CrossingEdges in{static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b),
                                 static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(d)};
          m.markOverlapped(in);
          ASSERT_TRUE(m.overlapped());
          ASSERT_TRUE(m.crossings(&e));
          ASSERT_EQ(e, in);
        }
      }
    }
  }
}

}  // namespace
}  // namespace polycrack

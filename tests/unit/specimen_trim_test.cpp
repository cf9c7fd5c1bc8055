// The particle trim (specimen/outline_partition.hpp, specimen/trim.hpp): convex pieces of the
// outline, cells split only in concave sections, and the generated specimens of convex and
// concave outlines tiling their outline exactly.
#include "polycrack/specimen/trim.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {
namespace {

std::vector<Vec2> squareOutline() { return rectangleOutline(0.1, 0.1); }

std::vector<Vec2> lShape() {
  return {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.05}, {0.05, 0.05}, {0.05, 0.1}, {0.0, 0.1}};
}

// Beam 0.2 x 0.05 with a slot 4 mm wide and 15 mm deep at mid-span of the lower edge.
std::vector<Vec2> notchedBeam() {
  return {{0.0, 0.0}, {0.098, 0.0}, {0.098, 0.015}, {0.102, 0.015}, {0.102, 0.0},
          {0.2, 0.0}, {0.2, 0.05},  {0.0, 0.05}};
}

// Tensile dog-bone: grips 40 mm wide, neck 20 mm wide, tapered shoulders, 100 mm long.
std::vector<Vec2> dogBone() {
  return {{0.0, 0.0},    {0.04, 0.0},   {0.04, 0.025}, {0.03, 0.035}, {0.03, 0.065}, {0.04, 0.075},
          {0.04, 0.1},   {0.0, 0.1},    {0.0, 0.075},  {0.01, 0.065}, {0.01, 0.035}, {0.0, 0.025}};
}

// Square rotated by 20 degrees about (0.05, 0.05): convex, no edge on a lattice line.
std::vector<Vec2> tiltedSquare() {
  std::vector<Vec2> v;
  const Rotation r = Rotation::fromAngle(20.0 * M_PI / 180.0);
  for (const Vec2 c : {Vec2{-1, -1}, Vec2{1, -1}, Vec2{1, 1}, Vec2{-1, 1}}) v.push_back(Vec2{0.05, 0.05} + r.apply(0.03 * c));
  return v;
}

double outlineArea(const std::vector<Vec2>& v) { return signedArea(v.data(), static_cast<int>(v.size())); }

CellPolygon squareCell(Vec2 centre, double side, double angle) {
  const Rotation r = Rotation::fromAngle(angle);
  Vec2 v[4];
  const Vec2 corners[4] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  for (int k = 0; k < 4; ++k) v[k] = centre + r.apply(side * corners[k]);
  return CellPolygon(v, 4);
}

double totalArea(const std::vector<ConvexPolygon>& particles) {
  double sum = 0.0;
  for (const ConvexPolygon& p : particles) sum += signedArea(p);
  return sum;
}

TEST(specimenOutlinePartition, PiecesAreConvexAndCoverTheOutline) {
  for (const auto& outline : {squareOutline(), lShape(), notchedBeam(), dogBone(), tiltedSquare()}) {
    const std::vector<OutlinePiece> pieces = convexPartition(outline);
    double sum = 0.0;
    for (const OutlinePiece& piece : pieces) {
      EXPECT_TRUE(isConvexCounterClockwise(piece.vertices.data(), static_cast<int>(piece.vertices.size())));
      sum += outlineArea(piece.vertices);
      for (const Vec2& v : piece.vertices) {  // no constructed point: an outline vertex, bit for bit
        EXPECT_NE(std::find(outline.begin(), outline.end(), v), outline.end());
      }
    }
    EXPECT_NEAR(sum, outlineArea(outline), 1e-14 * outlineArea(outline));
  }
  EXPECT_EQ(convexPartition(squareOutline()).size(), 1u);
  EXPECT_EQ(convexPartition(lShape()).size(), 2u);      // one reflex vertex: 2 pieces (optimal)
  EXPECT_EQ(convexPartition(notchedBeam()).size(), 3u); // two reflex vertices, not joinable: 3
}

TEST(specimenTrim, CellAroundAReflexCornerSplitsIntoTwoConvexParticles) {
  // A square centred on the L's reflex corner: the 270-degree wedge holds 3/4 of it for any
  // rotation (four quarter-wedges tile a square about its centre), and that L-shaped part needs
  // two convex particles. Area to 1e-12 relative.
  const std::vector<OutlinePiece> pieces = convexPartition(lShape());
  for (double angle : {0.0, 0.3, 1.1}) {
    std::vector<ConvexPolygon> out;
    const double side = 0.02;
    EXPECT_EQ(trimCell(squareCell({0.05, 0.05}, side, angle), pieces, 0.01, &out), 2);
    EXPECT_NEAR(totalArea(out), 0.75 * side * side, 1e-12 * side * side);
    for (const ConvexPolygon& p : out) EXPECT_TRUE(isConvexCounterClockwise(p.data(), p.count));
  }
}

TEST(specimenTrim, CellAcrossTheSlotFallsApartIntoTwoParticles) {
  // The cell [0.095, 0.105] x [0.001, 0.011] lies below the slot's tip (y = 0.015) and across the
  // slot [0.098, 0.102]: two rectangles of 3 mm x 10 mm remain.
  const std::vector<OutlinePiece> pieces = convexPartition(notchedBeam());
  std::vector<ConvexPolygon> out;
  EXPECT_EQ(trimCell(squareCell({0.1, 0.006}, 0.01, 0.0), pieces, 0.01, &out), 2);
  ASSERT_EQ(out.size(), 2u);
  for (const ConvexPolygon& p : out) EXPECT_NEAR(signedArea(p), 0.003 * 0.01, 1e-12 * 0.003 * 0.01);
  // A cell entirely in the slot, or outside the beam, leaves nothing.
  EXPECT_EQ(trimCell(squareCell({0.1, 0.005}, 0.003, 0.0), pieces, 0.01, &out), 0);
  EXPECT_EQ(trimCell(squareCell({0.1, 0.07}, 0.01, 0.0), pieces, 0.01, &out), 0);
}

TEST(specimenTrim, CellOverAPieceBoundaryInAConvexRegionStaysWhole) {
  // A cell centred on the cut between the L's two convex pieces, away from the outline: its two
  // parts have a convex union and merge back into the whole cell (area to 1e-12 relative).
  const std::vector<OutlinePiece> pieces = convexPartition(lShape());
  ASSERT_EQ(pieces.size(), 2u);
  // The cut: the piece edge whose ends are both on the other piece.
  Vec2 cutMid{};
  bool found = false;
  const auto& v = pieces[0].vertices;
  for (std::size_t k = 0; k < v.size() && !found; ++k) {
    const Vec2 e0 = v[k], e1 = v[(k + 1) % v.size()];
    const auto& w = pieces[1].vertices;
    found = std::find(w.begin(), w.end(), e0) != w.end() && std::find(w.begin(), w.end(), e1) != w.end();
    cutMid = 0.5 * (e0 + e1);
  }
  ASSERT_TRUE(found);
  const double side = 0.01;
  std::vector<ConvexPolygon> out;
  const CellPolygon cell = squareCell(cutMid, side, 0.4);
  EXPECT_EQ(trimCell(cell, pieces, 0.01, &out), 1);
  EXPECT_NEAR(totalArea(out), side * side, 1e-12 * side * side);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].count, 4);  // the crossing points on the cut were collinear and are dropped
}

TEST(specimenTrim, PartsOverTheVertexCapacityAreCutIntoConvexHalves) {
  // A regular 40-gon cell inside the square: more vertices than a particle holds, so it is cut
  // along chords into convex particles of at most 16 vertices; the area is kept (1e-12).
  const int n = 40;
  Vec2 v[n];
  const double radius = 0.004;
  for (int k = 0; k < n; ++k) v[k] = Vec2{0.05, 0.05} + radius * Vec2{std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n)};
  std::vector<ConvexPolygon> out;
  EXPECT_GE(trimCell(CellPolygon(v, n), convexPartition(squareOutline()), 0.005, &out), 3);
  const double area = 0.5 * n * radius * radius * std::sin(2 * M_PI / n);
  EXPECT_NEAR(totalArea(out), area, 1e-12 * area);
  for (const ConvexPolygon& p : out) {
    EXPECT_LE(p.count, kMaxPolygonVertices);
    EXPECT_TRUE(isConvexCounterClockwise(p.data(), p.count));
  }
}

// Largest overlap area of two particles, over the pairs that share a cell of a uniform grid of
// cell size a (each particle listed in every grid cell its bounding box meets).
double largestOverlap(const Specimen& s, int* pairsTested) {
  Vec2 lo, hi;
  outlineBounds(s.outline, &lo, &hi);
  const double a = s.particleSize;
  const int columns = static_cast<int>(std::ceil((hi.x - lo.x) / a)) + 1;
  const int rows = static_cast<int>(std::ceil((hi.y - lo.y) / a)) + 1;
  std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(columns * rows));
  auto index = [&](double value, double origin, int count) {
    return std::clamp(static_cast<int>(std::floor((value - origin) / a)), 0, count - 1);
  };
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const ConvexPolygon& p = s.particles[i];
    Vec2 bl = p[0], tr = p[0];
    for (int k = 1; k < p.count; ++k) {
      bl = {std::min(bl.x, p[k].x), std::min(bl.y, p[k].y)};
      tr = {std::max(tr.x, p[k].x), std::max(tr.y, p[k].y)};
    }
    for (int r = index(bl.y, lo.y, rows); r <= index(tr.y, lo.y, rows); ++r) {
      for (int c = index(bl.x, lo.x, columns); c <= index(tr.x, lo.x, columns); ++c) grid[static_cast<std::size_t>(r * columns + c)].push_back(i);
    }
  }
  double largest = 0.0;
  *pairsTested = 0;
  for (const auto& members : grid) {
    for (std::size_t x = 0; x < members.size(); ++x) {
      for (std::size_t y = x + 1; y < members.size(); ++y) {
        largest = std::max(largest, overlapArea(s.particles[members[x]], s.particles[members[y]]));
        ++*pairsTested;
      }
    }
  }
  return largest;
}

struct Case {
  const char* name;
  std::vector<Vec2> outline;
  double particleSize;
  bool concave;
};

TEST(specimenTrim, SpecimensTileTheirOutlineExactly) {
  // For convex and concave outlines: total particle area = outline area (relative 1e-12); every
  // particle convex, CCW (isConvexCounterClockwise, relative 1e-12), within the 16-vertex
  // capacity, its centroid inside the outline; no two particles overlap by more than 1e-12 a^2;
  // cells are split only where the outline is concave.
  const std::vector<Case> cases = {{"square", squareOutline(), 0.005, false},
                                   {"tilted square", tiltedSquare(), 0.004, false},
                                   {"L-shape", lShape(), 0.005, true},
                                   {"notched beam", notchedBeam(), 0.005, true},
                                   {"dog-bone", dogBone(), 0.004, true}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    for (std::uint64_t seed : {1u, 2u}) {
      SpecimenParameters p;
      p.outline = c.outline;
      p.particleSize = c.particleSize;
      p.disorder = 1.0;
      p.seed = seed;
      const Specimen s = generateSpecimen(p);
      const double area = outlineArea(c.outline);
      EXPECT_NEAR(totalArea(s.particles), area, 1e-12 * area);
      for (const ConvexPolygon& q : s.particles) {
        EXPECT_LE(q.count, kMaxPolygonVertices);
        EXPECT_TRUE(isConvexCounterClockwise(q.data(), q.count));
        EXPECT_TRUE(outlineContains(c.outline, centroid(q)));
      }
      int pairs = 0;
      EXPECT_LT(largestOverlap(s, &pairs), 1e-12 * c.particleSize * c.particleSize);
      EXPECT_GT(pairs, static_cast<int>(s.particles.size()));
      if (c.concave) {
        EXPECT_GT(s.subParticleCount, 0u);
      } else {
        EXPECT_EQ(s.subParticleCount, 0u);
      }
    }
  }
}

}  // namespace
}  // namespace polycrack

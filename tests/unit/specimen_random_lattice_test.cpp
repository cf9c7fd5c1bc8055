// The VRL points and their O(N) Voronoi cells (specimen/random_lattice.hpp): lattice size, point
// positions and draw order, the 36-neighbour stencil against a brute-force Voronoi cell.
#include "polycrack/specimen/random_lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {
namespace {

// Voronoi cell of point `cell` by brute force: the box clipped by the bisector with every other
// active point.
CellPolygon bruteForceCell(const RandomLattice& lattice, int cell, Vec2 boxMin, Vec2 boxMax) {
  const Vec2 box[4] = {boxMin, {boxMax.x, boxMin.y}, boxMax, {boxMin.x, boxMax.y}};
  CellPolygon out(box, 4);
  const Vec2 p = lattice.points[static_cast<std::size_t>(cell)];
  for (int k = 0; k < lattice.cellCount(); ++k) {
    if (k == cell || lattice.active[static_cast<std::size_t>(k)] == 0) continue;
    const Vec2 r = lattice.points[static_cast<std::size_t>(k)];
    out.clip(r - p, 0.5 * (p + r));
  }
  return out;
}

bool containsPoint(const CellPolygon& c, Vec2 x) {
  for (int i = 0; i < c.size(); ++i) {
    if (cross(c[(i + 1) % c.size()] - c[i], x - c[i]) < 0.0) return false;
  }
  return true;
}

TEST(specimenRandomLattice, CellsAlongAnAxisIsCeilOfTheRatio) {
  EXPECT_EQ(latticeCellsAlong(0.1, 0.0014), 72);  // 71.43 cells: the last column is partial
  EXPECT_EQ(latticeCellsAlong(0.1, 0.005), 20);   // 20.000000000000004 in doubles: no sliver column
  EXPECT_EQ(latticeCellsAlong(0.1, 0.03), 4);
  EXPECT_EQ(latticeCellsAlong(0.1, 0.1), 1);
  EXPECT_EQ(latticeCellsAlong(0.1, 0.0999), 2);
}

TEST(specimenRandomLattice, PointsFollowTheDocumentedDrawOrder) {
  // Rows bottom to top, columns left to right, x then y; bit for bit.
  const Vec2 origin{-0.3, 1.7};
  const double a = 0.01, xi = 0.37;
  const RandomLattice lattice = makeRandomLattice(origin, {origin.x + 0.13, origin.y + 0.07}, a, xi, 42);
  ASSERT_EQ(lattice.columns, 13);
  ASSERT_EQ(lattice.rows, 7);
  Rng rng(42);
  for (int row = 0; row < lattice.rows; ++row) {
    for (int column = 0; column < lattice.columns; ++column) {
      const double ux = rng.uniform01();
      const double uy = rng.uniform01();
      const Vec2 p = lattice.points[static_cast<std::size_t>(lattice.cellIndex(column, row))];
      EXPECT_EQ(p.x, origin.x + a * (column + 0.5 + xi * (ux - 0.5)));
      EXPECT_EQ(p.y, origin.y + a * (row + 0.5 + xi * (uy - 0.5)));
      // Within the centred sub-square of side xi a (slack: round-off of the coordinates).
      const Vec2 centre{origin.x + a * (column + 0.5), origin.y + a * (row + 0.5)};
      EXPECT_LE(std::abs(p.x - centre.x), 0.5 * xi * a + 1e-15);
      EXPECT_LE(std::abs(p.y - centre.y), 0.5 * xi * a + 1e-15);
    }
  }
}

TEST(specimenRandomLattice, RandomStreamIsReproducible) {
  // Stored points of seed 1 (unit cells at the origin, xi = 1), exact as hex floats: this fails
  // when the engine, the mapping to doubles or the draw order changes, on any platform.
  const RandomLattice lattice = makeRandomLattice({0.0, 0.0}, {3.0, 1.0}, 1.0, 1.0, 1);
  ASSERT_EQ(lattice.points.size(), 3u);
  EXPECT_EQ(lattice.points[0].x, 0x1.122deafddb434p-3);
  EXPECT_EQ(lattice.points[0].y, 0x1.175c928118c7cp-3);
  EXPECT_EQ(lattice.points[1].x, 0x1.7382d1e77ae64p+0);
  EXPECT_EQ(lattice.points[1].y, 0x1.5876015e4d7p-6);
  EXPECT_EQ(lattice.points[2].x, 0x1.2cea3ab9767e3p+1);
  EXPECT_EQ(lattice.points[2].y, 0x1.d29d85a57326dp-1);
}

TEST(specimenRandomLattice, StencilCellsEqualBruteForceCellsOnFullLattices) {
  // Every point active: the 36-neighbour stencil alone gives the exact cell (no point outside
  // it ever cuts), for full and partial disorder and several seeds. Areas to 1e-12 relative.
  for (double xi : {1.0, 0.6}) {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const Vec2 boxMin{0.0, 0.0}, boxMax{0.16, 0.12};
      const RandomLattice lattice = makeRandomLattice(boxMin, boxMax, 0.01, xi, seed);
      double totalArea = 0.0;
      for (int k = 0; k < lattice.cellCount(); ++k) {
        CellPolygon cell;
        int extraCuts = -1;
        voronoiCell(lattice, k, boxMin, boxMax, &cell, &extraCuts);
        EXPECT_EQ(extraCuts, 0) << "seed " << seed << " cell " << k;
        const double area = signedArea(cell.data(), cell.size());
        const CellPolygon reference = bruteForceCell(lattice, k, boxMin, boxMax);
        EXPECT_NEAR(area, signedArea(reference.data(), reference.size()), 1e-12 * area);
        EXPECT_TRUE(containsPoint(cell, lattice.points[static_cast<std::size_t>(k)]));
        totalArea += area;
      }
      EXPECT_NEAR(totalArea, 0.16 * 0.12, 1e-12 * 0.16 * 0.12);
    }
  }
}

// A 9 x 9 unit lattice with its points at the cell centres, except p (cell (4, 4)) and the
// listed cells, given relative to the centre of p's cell.
struct Placement {
  int di, dj;
  Vec2 offset;
};

RandomLattice adversarialLattice(const std::vector<Placement>& placements) {
  RandomLattice lattice = makeRandomLattice({0.0, 0.0}, {9.0, 9.0}, 1.0, 1e-9, 1);
  for (int k = 0; k < lattice.cellCount(); ++k) {
    lattice.points[static_cast<std::size_t>(k)] = {k % 9 + 0.5, k / 9 + 0.5};
  }
  for (const Placement& pl : placements) {
    lattice.points[static_cast<std::size_t>(lattice.cellIndex(4 + pl.di, 4 + pl.dj))] = Vec2{4.5, 4.5} + pl.offset;
  }
  return lattice;
}

TEST(specimenRandomLattice, StencilHoldsTheRareFarNeighbours) {
  // Configurations (xi = 1) in which a point of cell (3, 1), (2, 2) or (3, 0) relative to p is a
  // true Voronoi neighbour of p: the disc through p and r is kept empty by pushing the points of
  // the cells between them to their far corners. (On random lattices these occur ~1e-4 per cell
  // or less, too rarely for the random test above.) The stencil alone must give the exact cell.
  const std::vector<std::vector<Placement>> cases = {
      // (3, 1): p and r at facing corners; empty disc centred (1.5, 0.5), radius 1.01.
      {{0, 0, {0.49, 0.49}}, {3, 1, {2.51, 0.51}}, {1, 0, {0.51, -0.49}}, {2, 0, {2.49, -0.49}},
       {1, 1, {0.51, 1.49}}, {2, 1, {2.49, 1.49}}},
      // (2, 2): empty disc centred (1.03, 0.97), radius 0.7225.
      {{0, 0, {0.49, 0.49}}, {2, 2, {1.51, 1.51}}, {1, 1, {0.51, 1.49}}, {2, 1, {2.49, 1.49}},
       {1, 2, {0.51, 2.49}}, {1, 0, {1.49, -0.49}}},
      // (3, 0): empty disc centred (1.5, 0), radius 1.01.
      {{0, 0, {0.49, 0.0}}, {3, 0, {2.51, 0.0}}, {1, 0, {0.51, 0.49}}, {2, 0, {2.49, -0.49}}},
  };
  const Vec2 boxMin{0.0, 0.0}, boxMax{9.0, 9.0};
  for (const auto& placements : cases) {
    RandomLattice lattice = adversarialLattice(placements);
    const int p = lattice.cellIndex(4, 4);
    const int r = lattice.cellIndex(4 + placements[1].di, 4 + placements[1].dj);
    const CellPolygon reference = bruteForceCell(lattice, p, boxMin, boxMax);
    const double area = signedArea(reference.data(), reference.size());
    // r is a neighbour: without it the cell is larger.
    lattice.active[static_cast<std::size_t>(r)] = 0;
    const CellPolygon withoutR = bruteForceCell(lattice, p, boxMin, boxMax);
    EXPECT_GT(signedArea(withoutR.data(), withoutR.size()), area + 1e-6);
    lattice.active[static_cast<std::size_t>(r)] = 1;
    CellPolygon cell;
    int extraCuts = -1;
    voronoiCell(lattice, p, boxMin, boxMax, &cell, &extraCuts);
    EXPECT_EQ(extraCuts, 0) << "neighbour (" << placements[1].di << ", " << placements[1].dj << ")";
    EXPECT_NEAR(signedArea(cell.data(), cell.size()), area, 1e-12 * area);
  }
}

TEST(specimenRandomLattice, CheckRepairsCellsNextToSwitchedOffPoints) {
  // A 6x6 hole of switched-off points: the cells around it reach across the hole, beyond the
  // stencil; the exact check must find the cutting points. Same areas as brute force, and the
  // cells of the active points still tile the box.
  const Vec2 boxMin{0.0, 0.0}, boxMax{0.16, 0.16};
  RandomLattice lattice = makeRandomLattice(boxMin, boxMax, 0.01, 1.0, 7);
  for (int row = 5; row < 11; ++row) {
    for (int column = 5; column < 11; ++column) lattice.active[static_cast<std::size_t>(lattice.cellIndex(column, row))] = 0;
  }
  int cellsWithExtraCuts = 0;
  double totalArea = 0.0;
  for (int k = 0; k < lattice.cellCount(); ++k) {
    if (lattice.active[static_cast<std::size_t>(k)] == 0) continue;
    CellPolygon cell;
    int extraCuts = 0;
    voronoiCell(lattice, k, boxMin, boxMax, &cell, &extraCuts);
    cellsWithExtraCuts += extraCuts > 0 ? 1 : 0;
    const double area = signedArea(cell.data(), cell.size());
    const CellPolygon reference = bruteForceCell(lattice, k, boxMin, boxMax);
    EXPECT_NEAR(area, signedArea(reference.data(), reference.size()), 1e-12 * area) << "cell " << k;
    totalArea += area;
  }
  EXPECT_GT(cellsWithExtraCuts, 0);
  EXPECT_NEAR(totalArea, 0.16 * 0.16, 1e-12 * 0.16 * 0.16);
}

}  // namespace
}  // namespace polycrack

#pragma once
// Vectorizable Random Lattice (Moukarzel & Herrmann 1992), docs/model.md section 2: one random point
// per cell of a square lattice, and the Voronoi cell of each point in O(1) from its lattice
// neighbourhood.
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/specimen/cell_polygon.hpp"

namespace polycrack {

struct RandomLattice {
  Vec2 origin{};               // lower-left corner of cell (0, 0) [m]
  double cellSize = 0.0;       // a [m]
  double disorder = 1.0;       // xi [-] in (0, 1]
  int columns = 0;
  int rows = 0;
  std::vector<Vec2> points;            // one per cell, index row * columns + column [m]
  std::vector<std::uint8_t> active;    // 1: the point takes part in the tessellation

  int cellCount() const { return columns * rows; }
  int cellIndex(int column, int row) const { return row * columns + column; }
};

// Number of lattice cells along an extent [m]: ceil(extent / a), except that a ratio which is
// an integer up to round-off (0.1 / 0.005 = 20.000000000000004) does not open an extra column of
// width ~1e-15 a: ceil(extent / a - 1e-9), at least 1.
int latticeCellsAlong(double extent, double cellSize);

// The lattice over the box [boxMin, boxMax]: latticeCellsAlong(...) cells per axis of size a,
// starting at boxMin. When the extent is not a multiple of a, the last column (row) overhangs
// the box by less than one cell; its points are drawn over the whole cell like every other, so
// that the point density stays uniform, and those that fall outside the specimen are switched off
// by the caller.
// Draw order (part of the reproducible output): rows bottom to top, within a row columns left to
// right, per cell first x then y, each u = Rng::uniform01() in [0, 1):
//   point = origin + a * (column + 1/2 + xi (u_x - 1/2), row + 1/2 + xi (u_y - 1/2)).
// Every point starts active.
RandomLattice makeRandomLattice(Vec2 boxMin, Vec2 boxMax, double cellSize, double disorder,
                                std::uint64_t seed);

// The Voronoi cell of the active point of `cell` among all active points, within the box
// [boxMin, boxMax] (which must lie inside the lattice's cells). Exact: the 36-neighbour stencil
// first, then a check against every active point that could still cut the cell (random_lattice.cpp
// explains both). `extraCuts`, when given, receives the number of points outside the stencil
// that did cut the cell (0 wherever all the lattice's points are active).
void voronoiCell(const RandomLattice& lattice, int cell, Vec2 boxMin, Vec2 boxMax, CellPolygon* out,
                 int* extraCuts = nullptr);

}  // namespace polycrack

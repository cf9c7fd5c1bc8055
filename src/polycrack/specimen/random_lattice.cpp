#include "polycrack/specimen/random_lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "polycrack/core/assert.hpp"
#include "polycrack/core/rng.hpp"

namespace polycrack {
namespace {

// The VRL stencil: the 7x7 block of cells around a point's cell, minus the cell itself and the
// three cells at each corner ((3,3), (3,2), (2,3) and their mirror images): 36 neighbours.
//
// Why 36 suffice when every cell holds a point (xi <= 1). Units of a; cell (i, j) is
// [i - 1/2, i + 1/2] x [j - 1/2, j + 1/2]; p lies in cell (0, 0).
//  1. Distance bound. A Voronoi vertex v of p is the centre of a disc through p that holds no
//     point inside. v lies in some cell, whose point q is within (1 + xi) / 2 of v along each
//     axis, so |v - p| <= |v - q| <= (1 + xi) / sqrt(2) <= sqrt(2). The same holds for every point
//     of p's cell (it is the convex hull of its vertices).
//  2. A point r cuts the cell only if its bisector comes within that distance of p, so
//     |r - p| <= 2 sqrt(2) = 2.83. Points of cells with |di| >= 4 or |dj| >= 4 are at least
//     4 - xi >= 3 away; points of the corner cell (3, 3) are at least sqrt(2) (3 - xi) >= 2 sqrt(2)
//     away, with equality only for xi = 1 and p at the corner (1/2, 1/2), which the half-open
//     draw never reaches. That proves the 7x7 block minus its four corners (44 neighbours).
//  3. Cells (3, 2) and (2, 3): their points can be sqrt(5) = 2.24 away, so 2. does not exclude
//     them. The finer argument uses the empty disc itself: its centre x (on the common edge of
//     p and r) is at distance rho = |x - p| = |x - r| >= the distances from x to the cells (0, 0)
//     and (3, 2), while rho <= the distance from x to the farthest corner of the cell holding x
//     (else that cell's point lies inside the disc). Over all positions of x these bounds meet
//     only with equality (e.g. x in the upper right quarter of cell (1, 1): the nearest point of
//     cell (0, 0) and the farthest corner of cell (1, 1) are the same corner (1/2, 1/2)), which
//     needs p and the point of cell (1, 1) or (2, 1) to coincide. So (3, 2) never cuts.
//     (Checked numerically over a fine grid of x; the unit tests count the cuts by points outside
//     the stencil on full lattices: none.)
// Where points are switched off (outside a specimen, or the lattice edge) the bound of 1. fails,
// so voronoiCell() follows the stencil with an exact check (see there).
constexpr bool inStencil(int di, int dj) {
  const int ai = di < 0 ? -di : di;
  const int aj = dj < 0 ? -dj : dj;
  return ai <= 3 && aj <= 3 && ai + aj <= 4 && (ai != 0 || aj != 0);
}

struct Offset {
  int di = 0;
  int dj = 0;
};

// The stencil ordered by distance (nearest first, so that the cell shrinks fast and later clips
// touch few vertices), ties in row-major order.
constexpr std::array<Offset, 36> makeStencil() {
  std::array<Offset, 36> stencil{};
  std::size_t n = 0;
  for (int r2 = 1; r2 <= 18; ++r2) {
    for (int dj = -3; dj <= 3; ++dj) {
      for (int di = -3; di <= 3; ++di) {
        if (di * di + dj * dj == r2 && inStencil(di, dj)) stencil[n++] = {di, dj};
      }
    }
  }
  return stencil;
}

constexpr int stencilSize() {
  int n = 0;
  for (int dj = -3; dj <= 3; ++dj) {
    for (int di = -3; di <= 3; ++di) n += inStencil(di, dj) ? 1 : 0;
  }
  return n;
}
static_assert(stencilSize() == 36, "the VRL stencil has 36 neighbours");

constexpr std::array<Offset, 36> kStencil = makeStencil();

// Keeps the half of the plane closer to p than to r: dot(r - p, x - (p + r) / 2) <= 0. From r's
// side the normal is p - r = -(r - p) and the midpoint (r + p) / 2 is the same double, so both
// cells of a pair are cut by bit-identical lines.
inline bool clipBisector(CellPolygon* cell, Vec2 p, Vec2 r) { return cell->clip(r - p, 0.5 * (p + r)); }

int clampIndex(double value, int count) {
  if (!(value > 0.0)) return 0;
  if (value >= static_cast<double>(count - 1)) return count - 1;
  return static_cast<int>(value);
}

}  // namespace

int latticeCellsAlong(double extent, double cellSize) {
  const double cells = std::ceil(extent / cellSize - 1e-9);
  return cells < 1.0 ? 1 : static_cast<int>(cells);
}

RandomLattice makeRandomLattice(Vec2 boxMin, Vec2 boxMax, double cellSize, double disorder,
                                std::uint64_t seed) {
  POLYCRACK_ASSERT(cellSize > 0.0 && disorder > 0.0 && disorder <= 1.0, "lattice parameters");
  RandomLattice lattice;
  lattice.origin = boxMin;
  lattice.cellSize = cellSize;
  lattice.disorder = disorder;
  lattice.columns = latticeCellsAlong(boxMax.x - boxMin.x, cellSize);
  lattice.rows = latticeCellsAlong(boxMax.y - boxMin.y, cellSize);
  const auto count = static_cast<std::size_t>(lattice.cellCount());
  lattice.points.resize(count);
  lattice.active.assign(count, 1);
  Rng rng(seed);
  for (int row = 0; row < lattice.rows; ++row) {
    for (int column = 0; column < lattice.columns; ++column) {
      const double ux = rng.uniform01();
      const double uy = rng.uniform01();
      lattice.points[static_cast<std::size_t>(lattice.cellIndex(column, row))] = {
          boxMin.x + cellSize * (column + 0.5 + disorder * (ux - 0.5)),
          boxMin.y + cellSize * (row + 0.5 + disorder * (uy - 0.5))};
    }
  }
  return lattice;
}

void voronoiCell(const RandomLattice& lattice, int cell, Vec2 boxMin, Vec2 boxMax, CellPolygon* out,
                 int* extraCuts) {
  POLYCRACK_ASSERT(lattice.active[static_cast<std::size_t>(cell)] != 0, "cell of an inactive point");
  const Vec2 box[4] = {boxMin, {boxMax.x, boxMin.y}, boxMax, {boxMin.x, boxMax.y}};
  out->assign(box, 4);
  const int column = cell % lattice.columns;
  const int row = cell / lattice.columns;
  const Vec2 p = lattice.points[static_cast<std::size_t>(cell)];

  // 1. The stencil.
  for (const Offset& o : kStencil) {
    const int c = column + o.di;
    const int r = row + o.dj;
    if (c < 0 || c >= lattice.columns || r < 0 || r >= lattice.rows) continue;
    const auto k = static_cast<std::size_t>(lattice.cellIndex(c, r));
    if (lattice.active[k] != 0) clipBisector(out, p, lattice.points[k]);
  }

  // 2. Exact check. A point r cuts the convex cell C only if some vertex v of C is closer to r
  // than to p, i.e. r lies in the union of the discs B(v, |v - p|) (the "flower" of C). Every
  // active point in the bounding box of the flower that is not in the stencil is clipped.
  // Clipping only shrinks C, and with it the flower, so one pass over the first flower's box is
  // exact. With all points active this cuts nothing (see the stencil); it matters next to
  // switched-off points, where a cell can reach far.
  Vec2 lo{INFINITY, INFINITY};
  Vec2 hi{-INFINITY, -INFINITY};
  for (int k = 0; k < out->size(); ++k) {
    const Vec2 v = (*out)[k];
    const double reach = length(v - p);
    lo = {std::min(lo.x, v.x - reach), std::min(lo.y, v.y - reach)};
    hi = {std::max(hi.x, v.x + reach), std::max(hi.y, v.y + reach)};
  }
  // Margin: a point on a cell's boundary may round to the neighbouring cell.
  const double margin = 1e-9 * lattice.cellSize;
  const double a = lattice.cellSize;
  const int c0 = clampIndex((lo.x - margin - lattice.origin.x) / a, lattice.columns);
  const int c1 = clampIndex((hi.x + margin - lattice.origin.x) / a, lattice.columns);
  const int r0 = clampIndex((lo.y - margin - lattice.origin.y) / a, lattice.rows);
  const int r1 = clampIndex((hi.y + margin - lattice.origin.y) / a, lattice.rows);
  int cuts = 0;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (inStencil(c - column, r - row) || (c == column && r == row)) continue;
      const auto k = static_cast<std::size_t>(lattice.cellIndex(c, r));
      if (lattice.active[k] != 0 && clipBisector(out, p, lattice.points[k])) ++cuts;
    }
  }
  if (extraCuts != nullptr) *extraCuts = cuts;
}

}  // namespace polycrack

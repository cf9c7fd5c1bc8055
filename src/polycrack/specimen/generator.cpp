#include "polycrack/specimen/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "polycrack/core/assert.hpp"
#include "polycrack/specimen/aggregates.hpp"
#include "polycrack/specimen/bond_topology.hpp"
#include "polycrack/specimen/outline.hpp"
#include "polycrack/specimen/outline_partition.hpp"
#include "polycrack/specimen/phase_cut.hpp"
#include "polycrack/specimen/random_lattice.hpp"
#include "polycrack/specimen/trim.hpp"

namespace polycrack {
namespace {

// The largest lattice the generator accepts (memory: ~300 bytes per particle).
constexpr double kMaxLatticeCells = 1e7;

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

[[noreturn]] void fail(const std::string& key, const std::string& message) {
  throw SpecimenError("specimen." + key + ": " + message);
}

std::vector<Vec2> validatedOutline(const SpecimenParameters& parameters) {
  if (parameters.disc) {
    if (!(std::isfinite(parameters.diameter) && parameters.diameter > 0.0)) {
      fail("diameter", number(parameters.diameter) + " m must be a positive length");
    }
    if (!(std::isfinite(parameters.particleSize) && parameters.particleSize > 0.0)) {
      fail("particle_size", number(parameters.particleSize) + " m must be a positive length");
    }
    return discOutline(parameters.diameter, parameters.particleSize);
  }
  if (!parameters.outline.empty()) {
    const std::string problem = outlineProblem(parameters.outline);
    if (!problem.empty()) fail("outline", problem);
    return counterClockwise(parameters.outline);
  }
  if (!(std::isfinite(parameters.width) && parameters.width > 0.0)) {
    fail("width", number(parameters.width) + " m must be a positive length (used when specimen.outline is empty)");
  }
  if (!(std::isfinite(parameters.height) && parameters.height > 0.0)) {
    fail("height", number(parameters.height) + " m must be a positive length (used when specimen.outline is empty)");
  }
  // The bending beam's notch (specimen.notch_depth is a key of the bending test only).
  if (parameters.notchDepth > 0.0) {
    if (!(parameters.notchDepth < parameters.height)) {
      fail("notch_depth", number(parameters.notchDepth) + " m must be less than the height " + number(parameters.height) + " m");
    }
    if (!(notchWidth(parameters) < parameters.width)) {
      fail("notch_width", number(notchWidth(parameters)) + " m must be less than the width " + number(parameters.width) + " m");
    }
    return notchedBeamOutline(parameters.width, parameters.height, parameters.notchDepth, notchWidth(parameters));
  }
  return rectangleOutline(parameters.width, parameters.height);
}

void validateLattice(const SpecimenParameters& parameters, Vec2 boxMin, Vec2 boxMax) {
  const double a = parameters.particleSize;
  if (!(std::isfinite(a) && a > 0.0)) fail("particle_size", number(a) + " m must be a positive length");
  const double smallerSide = std::min(boxMax.x - boxMin.x, boxMax.y - boxMin.y);
  if (a > smallerSide) {
    fail("particle_size", number(a) + " m is larger than the specimen (" + number(smallerSide) +
                              " m, the smaller side of its bounding box)");
  }
  // latticeCellsAlong's rule, in doubles so that it cannot overflow.
  const double cells = std::ceil((boxMax.x - boxMin.x) / a - 1e-9) * std::ceil((boxMax.y - boxMin.y) / a - 1e-9);
  if (cells > kMaxLatticeCells) {
    fail("particle_size", number(a) + " m gives " + number(cells) + " lattice cells, more than the " +
                              number(kMaxLatticeCells) + " the generator accepts");
  }
  const double xi = parameters.disorder;
  if (!(xi > 0.0 && xi <= 1.0)) fail("disorder", number(xi) + " must lie in (0, 1]");
}

// The aggregates whose bounding box meets each cell of a uniform grid (cells of side h over the
// outline's box), for the cut along the aggregates.
struct AggregateGrid {
  Vec2 origin{};
  double cell = 1.0;
  int columns = 1, rows = 1;
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<Vec2> boxMin, boxMax;  // per aggregate

  AggregateGrid(const std::vector<Aggregate>& aggregates, Vec2 lo, Vec2 hi, double h) : origin(lo), cell(h) {
    columns = std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) / h)));
    rows = std::max(1, static_cast<int>(std::ceil((hi.y - lo.y) / h)));
    members.resize(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
    for (std::size_t k = 0; k < aggregates.size(); ++k) {
      Vec2 a, b;
      outlineBounds(aggregates[k].vertices, &a, &b);
      boxMin.push_back(a);
      boxMax.push_back(b);
      forCells(a, b, [&](std::vector<std::uint32_t>& list) { list.push_back(static_cast<std::uint32_t>(k)); });
    }
  }
  template <class F>
  void forCells(Vec2 a, Vec2 b, F&& f) {
    const int c0 = std::clamp(static_cast<int>((a.x - origin.x) / cell), 0, columns - 1);
    const int c1 = std::clamp(static_cast<int>((b.x - origin.x) / cell), 0, columns - 1);
    const int r0 = std::clamp(static_cast<int>((a.y - origin.y) / cell), 0, rows - 1);
    const int r1 = std::clamp(static_cast<int>((b.y - origin.y) / cell), 0, rows - 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) f(members[static_cast<std::size_t>(r) * columns + c]);
    }
  }
  // The aggregates whose box meets the particle's box, ascending.
  void near(const ConvexPolygon& p, std::vector<std::uint32_t>* out) {
    Vec2 a = p[0], b = p[0];
    for (int i = 1; i < p.count; ++i) {
      a = {std::min(a.x, p[i].x), std::min(a.y, p[i].y)};
      b = {std::max(b.x, p[i].x), std::max(b.y, p[i].y)};
    }
    out->clear();
    forCells(a, b, [&](std::vector<std::uint32_t>& list) {
      for (std::uint32_t k : list) {
        if (boxMax[k].x < a.x || boxMin[k].x > b.x || boxMax[k].y < a.y || boxMin[k].y > b.y) continue;
        out->push_back(k);
      }
    });
    std::sort(out->begin(), out->end());
    out->erase(std::unique(out->begin(), out->end()), out->end());
  }
};

[[maybe_unused]] double outlineArea(const Specimen& s) { return signedArea(s.outline.data(), static_cast<int>(s.outline.size())); }

[[maybe_unused]] double particleArea(const Specimen& s) {
  double sum = 0.0;
  for (const ConvexPolygon& p : s.particles) sum += signedArea(p);
  return sum;
}

}  // namespace

Specimen generateSpecimen(const SpecimenParameters& parameters) {
  // 1. The outline and the lattice parameters.
  Specimen specimen;
  specimen.outline = validatedOutline(parameters);
  Vec2 boxMin, boxMax;
  outlineBounds(specimen.outline, &boxMin, &boxMax);
  validateLattice(parameters, boxMin, boxMax);
  const double a = parameters.particleSize;

  // 2. VRL points; those outside the outline generate no particle. (The alternative, keeping
  // them and trimming their cells, would add slivers of any size along every edge that does not
  // fall on a lattice line; switching them off keeps each particle around its own point and the
  // expected particle count at area / a^2.)
  RandomLattice lattice = makeRandomLattice(boxMin, boxMax, a, parameters.disorder, parameters.seed);
  int activeCount = 0;
  for (std::size_t k = 0; k < lattice.points.size(); ++k) {
    lattice.active[k] = outlineContains(specimen.outline, lattice.points[k]) ? 1 : 0;
    activeCount += lattice.active[k];
  }
  if (activeCount == 0) {
    fail("particle_size", number(a) + " m leaves no lattice point inside the outline; choose a smaller particle size");
  }
  specimen.particleSize = a;
  specimen.latticeOrigin = lattice.origin;
  specimen.latticeColumns = lattice.columns;
  specimen.latticeRows = lattice.rows;

  // 3. Voronoi cells, trimmed to the outline's convex pieces and, with a mesostructure, cut
  // along the aggregates (placed first, specimen/aggregates.hpp) into pieces of one phase each.
  const MesostructureParameters& meso = parameters.mesostructure;
  const bool phased = meso.areaFraction > 0.0;
  if (phased) specimen.aggregates = placeAggregates(specimen.outline, meso);
  AggregateGrid aggregateGrid(specimen.aggregates, boxMin, boxMax, std::max(meso.maxSize, a));
  const std::vector<OutlinePiece> pieces = convexPartition(specimen.outline);
  specimen.particles.reserve(static_cast<std::size_t>(activeCount) + activeCount / 8);
  // Slivers of the cut join a neighbouring piece (phase_cut.hpp); an aggregate grows by less than
  // half the least gap, so that two never touch.
  const SliverLimits slivers{meso.sliverArea * a * a, 0.5 * meso.minGap};
  CellPolygon cell;
  std::vector<ConvexPolygon> trimmed;
  std::vector<std::uint32_t> near;
  for (int k = 0; k < lattice.cellCount(); ++k) {
    if (lattice.active[static_cast<std::size_t>(k)] == 0) continue;
    voronoiCell(lattice, k, boxMin, boxMax, &cell);
    int added = 0;
    if (!phased) {
      added = trimCell(cell, pieces, a, &specimen.particles);
    } else {
      trimmed.clear();
      trimCell(cell, pieces, a, &trimmed);
      for (const ConvexPolygon& particle : trimmed) {
        aggregateGrid.near(particle, &near);
        added += cutAlongAggregates(particle, specimen.aggregates, near, a, slivers,
                                    &specimen.particles, &specimen.phase, &specimen.aggregateIndex, &specimen.slivers);
      }
    }
    for (int i = 0; i < added; ++i) {
      specimen.latticeCell.push_back(k);
      specimen.seedPoints.push_back(lattice.points[static_cast<std::size_t>(k)]);
    }
    if (added > 1) specimen.subParticleCount += static_cast<std::size_t>(added);
  }

  // Invariant of steps 2-3: the particles tile the outline (dropped round-off slivers and merged
  // hulls change the total by ~1e-12 a^2 each; the tests hold it to 1e-12 relative).
  POLYCRACK_ASSERT(std::abs(particleArea(specimen) - outlineArea(specimen)) <= 1e-10 * outlineArea(specimen),
                     "specimen particles do not tile the outline");

  // 4. Bond sites.
  specimen.bonds = findBondSites(specimen.particles, boxMin, boxMax, a);
  return specimen;
}

}  // namespace polycrack

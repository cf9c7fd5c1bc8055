#pragma once
// The cut of the particles along the aggregates' boundaries (docs/model.md, "Mesostructure"):
// a particle that crosses an aggregate's boundary becomes convex sub-particles of one phase each,
// so that the interface is a line of the tessellation.
#include <cstdint>
#include <span>
#include <vector>

#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

// Appends to `out` the convex particles of the convex CCW `particle` cut along the aggregates
// `aggregates[near[...]]` (disjoint convex CCW polygons), with their phase and aggregate index
// (-1: mortar) in `phase` and `aggregateIndex`; returns how many it appended. `cellSize` a [m]
// scales the tolerances (tolerances.hpp). The particle itself when no aggregate meets it.
//
// Per aggregate A with CCW edges e_0 .. e_m-1 and inner closed half-planes H_0 .. H_m-1, a
// (mortar) piece P splits into the disjoint convex pieces
//   P cut A = P n H_0 n ... n H_m-1                       (aggregate)
//   P \ A   = U_i  P n H_0 n ... n H_i-1 n not H_i          (mortar; the convex difference)
// by the half-plane clips of the trim (CellPolygon::clip); pieces of area <= kZeroArea a^2 are
// round-off and dropped. The mortar pieces go on to the next aggregate. At the end the pieces
// of each phase (and aggregate) are merged back wherever their union is convex and emitted
// (trim.hpp's mergeAndEmit), so a particle is split only where the boundary crosses it.
//
// Slivers: a boundary that passes close to a cell's vertex or along its edge leaves a piece far
// smaller than a^2 (a corner, a thin strip, an aggregate's tip). Before the emission, every piece
// below `slivers.area` (0: none) joins another piece of the same cell where their union is
// convex (the largest such one; for a cell cut in two, the union is the cell), and takes its
// phase: the interface then runs along the cell's edge, moved by less than the sliver's
// thickness (a mortar sliver joins an aggregate only within slivers.maxGrowth of it). `merges`
// counts them and the area that changed phase.
struct SliverLimits {
  double area = 0.0;       // [m^2] pieces below this join a neighbouring piece; 0 = none
  double maxGrowth = 0.0;  // [m] an aggregate takes mortar slivers only within this of itself
};
int cutAlongAggregates(const ConvexPolygon& particle, const std::vector<Aggregate>& aggregates,
                       std::span<const std::uint32_t> near, double cellSize, const SliverLimits& slivers,
                       std::vector<ConvexPolygon>* out, std::vector<Phase>* phase,
                       std::vector<std::int32_t>* aggregateIndex, SliverMerges* merges);

}  // namespace polycrack

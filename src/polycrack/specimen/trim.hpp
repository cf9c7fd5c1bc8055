#pragma once
// The particle trim (paper Fig. 1c, docs/model.md section 2): a Voronoi cell cut to the specimen
// outline becomes one or several convex particles.
#include <vector>

#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/specimen/cell_polygon.hpp"
#include "polycrack/specimen/outline_partition.hpp"

namespace polycrack {

// Appends to `out` the convex particles that the convex CCW `cell` leaves inside the outline
// given by its convex pieces (convexPartition), and returns how many it appended (0: the cell
// lies outside). `cellSize` a [m] scales the tolerances (tolerances.hpp).
//
// Design: the outline is cut into convex pieces once per specimen; a cell is then cut against
// each piece whose bounding box meets its own, by convex-convex clipping, which is exact up to
// round-off (no polygon Boolean operation on non-convex shapes, no snapping). The pieces of one
// cell are merged back wherever their union is convex, so that a cell is split only where it
// really lies in a concave section of the outline, or falls apart into disjoint parts:
//   parts = { clean(cell clipped to piece k) : area > kZeroArea a^2 }
//   if hull(all parts) has the summed area: one particle = that hull
//   else repeat: merge the first pair (i < j) whose hull has their summed area, until none
// (two convex parts with disjoint interiors have a convex union exactly when the hull of their
// union has their summed area). A part with more than kMaxPolygonVertices vertices (an outline
// with edges much shorter than a) is cut along vertex-to-vertex chords into convex halves.
// Adjacent particles of one cell share the cut edge, so they are bonded like any neighbours.
int trimCell(const CellPolygon& cell, const std::vector<OutlinePiece>& pieces, double cellSize,
             std::vector<ConvexPolygon>* out);

// The pieces of the trim, shared with the cut along the aggregates (phase_cut.hpp).
// The vertex tolerance [m] of cuts of `cell`: kVertex * a, never below 64 ulps of its largest
// coordinate.
double cutVertexTolerance(const CellPolygon& cell, double cellSize);
// Merges the convex `pieces` (disjoint interiors, each of area > kZeroArea a^2) back wherever
// their union is convex (the rule above), appends the results to `out` as particles (cut along
// chords above kMaxPolygonVertices) and returns how many it appended.
int mergeAndEmit(const std::vector<CellPolygon>& pieces, double vertexTolerance, std::vector<ConvexPolygon>* out);

}  // namespace polycrack

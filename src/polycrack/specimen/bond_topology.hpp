#pragma once
// The bond sites of a tessellation (docs/model.md section 3): every pair of particles that share an
// edge longer than kBondEdge * a.
#include <vector>

#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

// Length [m] of the common boundary of two convex CCW polygons with disjoint interiors: for
// every edge e of p and f of q that run antiparallel on one line (both ends of f within
// `lineTolerance` [m] of the line of e), the overlap of f's projection onto e with e itself,
//   u = (e1 - e0) / |e1 - e0|,  t = dot(f - e0, u),  overlap = [0, |e|] cut with [t_min, t_max].
// `midpoint`, when given, receives the length-weighted mean of the overlaps' midpoints (the
// midpoint of the common edge; untouched when the length is 0).
double sharedEdgeLength(const ConvexPolygon& p, const ConvexPolygon& q, double lineTolerance,
                        Vec2* midpoint = nullptr);

// Every pair (i < j) of `particles` (a tessellation: disjoint interiors) whose common boundary is
// longer than kBondEdge * cellSize, sorted by (i, j). Candidates come from a uniform grid of
// cells of size `cellSize` over [boxMin, boxMax] (the lattice): each particle is listed in the
// cells its bounding box covers, and only pairs listed in a common cell with overlapping boxes
// are tested. O(N) for particles of size ~ cellSize.
std::vector<BondSite> findBondSites(const std::vector<ConvexPolygon>& particles, Vec2 boxMin, Vec2 boxMax,
                                    double cellSize);

}  // namespace polycrack

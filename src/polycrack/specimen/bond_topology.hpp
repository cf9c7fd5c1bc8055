#pragma once
// The bond sites of a tessellation (docs/model.md section 3): every pair of particles that share an
// edge longer than kBondEdge * a.
#include <vector>

#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

// Every pair (i < j) of `particles` (a tessellation: disjoint interiors) whose common boundary is
// longer than kBondEdge * cellSize, sorted by (i, j). Candidates come from a uniform grid of
// cells of size `cellSize` over [boxMin, boxMax] (the lattice): each particle is listed in the
// cells its bounding box covers, and only pairs listed in a common cell with overlapping boxes
// are tested. O(N) for particles of size ~ cellSize.
std::vector<BondSite> findBondSites(const std::vector<ConvexPolygon>& particles, Vec2 boxMin, Vec2 boxMax,
                                    double cellSize);

}  // namespace polycrack

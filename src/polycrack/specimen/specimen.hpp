#pragma once
// A generated specimen: the particles (convex polygons in world coordinates, CCW) and the bond
// topology (pairs that share a tessellation edge). Produced once, before a run; the System is
// built from it (sim/system_builder). docs/model.md sections 2 and 3.
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// A pair of particles that share an edge of the tessellation.
struct BondSite {
  std::uint32_t i = 0;             // particle index, i < j
  std::uint32_t j = 0;
  double sharedEdgeLength = 0.0;   // length of the common edge [m]
  Vec2 edgeMidpoint{};             // midpoint of the common edge [m]
};

struct Specimen {
  std::vector<ConvexPolygon> particles;     // world coordinates, CCW, convex
  std::vector<std::int32_t> latticeCell;    // VRL cell each particle was cut from (-1: none)
  std::vector<Vec2> seedPoints;             // the VRL point of that cell [m]
  std::vector<BondSite> bonds;              // sorted by (i, j), i < j
  std::vector<Vec2> outline;                // the outline, CCW [m]
  std::size_t subParticleCount = 0;         // particles that are pieces of a split cell
  // The lattice the particles were cut from (specimen/random_lattice.hpp): cell (column, row)
  // is [origin + a (column, row), origin + a (column + 1, row + 1)], latticeCell = row *
  // latticeColumns + column.
  double particleSize = 0.0;                // a [m]
  Vec2 latticeOrigin{};                     // the outline's bounding box minimum [m]
  std::int32_t latticeColumns = 0;
  std::int32_t latticeRows = 0;
};

}  // namespace polycrack

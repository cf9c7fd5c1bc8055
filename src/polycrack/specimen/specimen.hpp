#pragma once
// A generated specimen: the particles (convex polygons in world coordinates, CCW) and the bond
// topology (pairs that share a tessellation edge). Produced once, before a run; the System is
// built from it (sim/system_builder). docs/model.md sections 2 and 3.
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// The phase of a particle (docs/model.md, "Mesostructure"): mortar or aggregate.
enum class Phase : std::uint8_t { Mortar = 0, Aggregate = 1 };

// The phase pair of a bond, the sum of its particles' phases: 0 mortar-mortar, 1 interface
// (aggregate-mortar, the ITZ), 2 aggregate-aggregate (inside one aggregate: aggregates never
// touch). The code in breaks.csv's column phase_pair.
enum class PhasePair : std::uint8_t { MortarMortar = 0, Interface = 1, AggregateAggregate = 2 };
inline PhasePair phasePairOf(Phase a, Phase b) {
  return static_cast<PhasePair>(static_cast<std::uint8_t>(a) + static_cast<std::uint8_t>(b));
}

// An aggregate (specimen/aggregates.hpp): a convex polygon, CCW, world coordinates [m].
struct Aggregate {
  std::vector<Vec2> vertices;  // CCW, convex [m]
  double sieveSize = 0.0;      // D [m]: its least width (the square mesh it just passes)
  double area = 0.0;           // [m^2]
};

// A pair of particles that share an edge of the tessellation.
struct BondSite {
  std::uint32_t i = 0;             // particle index, i < j
  std::uint32_t j = 0;
  double sharedEdgeLength = 0.0;   // length of the common edge [m]
  Vec2 edgeMidpoint{};             // midpoint of the common edge [m]
};

// The slivers of the cut along the aggregates merged into a neighbouring piece of their cell
// (specimen/phase_cut.hpp, mesostructure.sliver_area), and the area that changed phase with them.
struct SliverMerges {
  std::size_t count = 0;        // slivers merged
  std::size_t kept = 0;         // slivers that found no partner (no convex union within the rules);
                                // one may still grow later as another sliver's partner
  double toMortar = 0.0;        // [m^2] aggregate area given to the mortar
  double toAggregate = 0.0;     // [m^2] mortar area given to an aggregate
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
  // The mesostructure ([mesostructure], specimen/aggregates.hpp), all empty without aggregates
  // (mesostructure.area_fraction = 0): the aggregates in placing order (largest first), and per
  // particle its phase and the aggregate it lies in (-1: mortar).
  std::vector<Aggregate> aggregates;
  std::vector<Phase> phase;
  std::vector<std::int32_t> aggregateIndex;
  SliverMerges slivers;
};

}  // namespace polycrack

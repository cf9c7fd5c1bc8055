#pragma once
// Narrow phase, docs/model.md section 5 levels 1 to 4. For every candidate pair (i, j) of the
// neighbour list:
//   0. the pair was separated when last tested, and its particles have not travelled far enough
//      since to close the gap: T_i + T_j < c (contact/pair_memory, contact/particle_travel)
//                                                             -> separated: done;
//   1. bounding circles apart, |x_i - x_j| >= R_i + R_j      -> separated: done (memory cleared);
//   2. the pair overlapped in the previous step             -> its overlap from the edges where
//      the outlines crossed then (geometry/crossing_chain), when they still do -> contact; the
//      chain vertices' inside checks only when the pair's particles have travelled as far as
//      the chain's depth inside the other polygon since they last ran (its clearance);
//   3. else separating vector (Chung & Wang), started from the remembered direction (or the
//      centre difference), at most kSeparatingVectorIterations  -> separated: done;
//   4. else the exact separating-axis test                  -> separated: done (its axis is kept);
//   5. else the overlap: from the crossing edges, searched (the outlines cross exactly twice, as
//      for nearly every pair of a packing), or else by the clip (geometry/convex_intersection);
//      both give the area, normal and contact line.
// Reads the world polygons and each pair's memory of the previous step; writes slot k and the
// memory k of every candidate k (each pair only its own: any thread count gives the same).
//
// detectPair is the test of one pair; the step's sweep (sim/particle_sweep) calls it for a
// particle's pairs and then the contact law for its contacts, while their slots are in cache.
#include <cstdint>
#include <vector>

#include "polycrack/contact/contact_list.hpp"
#include "polycrack/contact/pair_memory.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/geometry/polygon_array.hpp"

namespace polycrack {

inline constexpr int kSeparatingVectorIterations = 6;

// Rounding allowance of a clearance, as a fraction of R_i + R_j: the world vertices and their
// projections are rounded at about 1e-16 of the coordinates, the travel at 1e-16 of itself (and
// upwards); the margin (about 2e-12 m for the cube's particles) lies far above that and far
// below the gaps that let a pair be skipped.
inline constexpr double kClearanceMargin = 1e-9;
// And of the coordinates' own rounding, as a fraction of |x_i|_1 + |x_j|_1 (about 90 units of the
// last place): for a specimen far from the origin.
inline constexpr double kClearanceCoordinateMargin = 1e-14;

struct NarrowPhaseStatistics {
  std::size_t separatedByClearance = 0;   // step 0: not tested
  std::size_t separatedByCircle = 0;
  std::size_t separatedByVector = 0;
  std::size_t separatedByAxis = 0;
  std::size_t clipped = 0;                // overlaps computed, steps 2 and 5 (contact or not)
  std::size_t rememberedCrossings = 0;    // of them: from the previous step's crossing edges
};

// The level that decided a pair (steps 0 to 5 above); the last three computed the overlap.
enum class PairOutcome : std::uint8_t {
  SeparatedByClearance, SeparatedByCircle, SeparatedByVector, SeparatedByAxis, ClippedApart, Contact, ContactByRememberedCrossings
};

// Steps 0 to 5 for the pair (i, j), i < j, with `travel` the particles' T_i of this step. Updates the
// pair's memory `m`; on Contact, `g` holds the overlap's area, normal and force point.
PairOutcome detectPair(const PolygonArray& worldPolygon, const std::vector<Vec2>& position,
                       const std::vector<double>& boundingRadius, const std::vector<double>& travel,
                       std::uint32_t i, std::uint32_t j, PairMemory* m, ContactGeometry* g);

// Adds one pair's outcome to the counts.
inline void countOutcome(PairOutcome outcome, NarrowPhaseStatistics* counts) {
  switch (outcome) {
    case PairOutcome::SeparatedByClearance: ++counts->separatedByClearance; break;
    case PairOutcome::SeparatedByCircle: ++counts->separatedByCircle; break;
    case PairOutcome::SeparatedByVector: ++counts->separatedByVector; break;
    case PairOutcome::SeparatedByAxis: ++counts->separatedByAxis; break;
    case PairOutcome::ContactByRememberedCrossings: ++counts->rememberedCrossings; [[fallthrough]];
    case PairOutcome::ClippedApart:
    case PairOutcome::Contact: ++counts->clipped; break;
  }
}

inline bool isContact(PairOutcome outcome) {
  return outcome == PairOutcome::Contact || outcome == PairOutcome::ContactByRememberedCrossings;
}


}  // namespace polycrack

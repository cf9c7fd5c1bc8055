#pragma once
// The narrow phase of one candidate pair of polyhedra with the pair's memory (docs/model.md
// section 12, "Detection in 3D"): the overlap of geometry3d/polyhedron_overlap where there is one,
// and otherwise a separating plane kept for the next step, which usually still separates the two
// and costs only the two supports (V_a + V_b dot products) instead of a search or a clip:
//   1. bounding spheres apart                                -> apart
//   2. the pair overlapped at the last call                  -> clip (3D Sutherland-Hodgman)
//   3. a plane remembered and still separating (`separates`) -> apart
//   4. a face plane of either that separates (`findSeparatingPlane`) -> apart, plane remembered
//   5. clip: overlap -> remembered as overlapping; none (apart along an edge-edge axis) -> apart
// The decision is the overlap's own (steps 1 and 5 are intersectPolyhedra's), but for pairs that
// touch within the clip's tolerance, where a plane that separates to that tolerance (3, 4) may
// declare apart a pair whose clip would give a volume of the tolerance's order. Allocates nothing.
#include <cstdint>

#include "polycrack/geometry3d/polyhedron_overlap.hpp"

namespace polycrack {

struct PairMemory3D {
  enum State : std::uint8_t { kNone = 0, kPlane = 1, kOverlap = 2 };
  SeparatingPlane plane;  // valid in state kPlane
  std::uint8_t state = kNone;
};

// Counts of the paths taken (statistics; the caller sums them).
struct NarrowPhase3DCounts {
  std::int64_t spheresApart = 0, planeKept = 0, planeFound = 0, clipped = 0, overlaps = 0;
};

// The pair (a, b) (world polyhedra with their bounding spheres) at this step: true with `out`
// set where they overlap; `memory` updated; `counts` may be null.
bool narrowPhase3D(PolyhedronView a, PolyhedronView b, PairMemory3D* memory,
                   PolyhedronOverlapScratch* scratch, PolyhedronOverlap* out, NarrowPhase3DCounts* counts);

}  // namespace polycrack

#pragma once
// Narrow phase, MODEL.md section 5 levels 3 and 4. For every candidate pair (i, j):
//   1. the pair overlapped in the previous step        -> clip directly;
//   2. else separating vector (Chung & Wang), started from the cached direction (or the centre
//      difference), at most kSeparatingVectorIterations  -> separated: done;
//   3. else the exact separating-axis test              -> separated: done (its axis is cached);
//   4. else clip: the overlap area, normal and contact line (geometry/convex_intersection).
// Reads the world polygons and the previous generation of the separation cache; writes slot k of
// every candidate k and this step's cache generation (in candidate order).
#include <vector>

#include "polycrack/contact/contact_list.hpp"
#include "polycrack/contact/separation_cache.hpp"
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

inline constexpr int kSeparatingVectorIterations = 6;

struct NarrowPhaseStatistics {
  std::size_t separatedByVector = 0;
  std::size_t separatedByAxis = 0;
  std::size_t clipped = 0;
};

void narrowPhase(const std::vector<ConvexPolygon>& worldPolygon, const std::vector<Vec2>& position,
                 const CandidatePairs& candidates, SeparationCache* cache, std::vector<ContactSlot>* slots,
                 std::vector<PairMemory>* memoryScratch, NarrowPhaseStatistics* statistics = nullptr);

}  // namespace polycrack

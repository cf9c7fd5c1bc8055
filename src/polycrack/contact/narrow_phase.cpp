#include "polycrack/contact/narrow_phase.hpp"

#include <cstdint>

#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/geometry/separating_vector.hpp"
#include "polycrack/core/parallel.hpp"

namespace polycrack {

void narrowPhase(const std::vector<ConvexPolygon>& worldPolygon, const std::vector<Vec2>& position,
                 const CandidatePairs& candidates, SeparationCache* cache, std::vector<ContactSlot>* slots,
                 std::vector<PairMemory>* memoryScratch, NarrowPhaseStatistics* statistics) {
  const std::size_t n = candidates.size();
  slots->resize(n);
  memoryScratch->resize(n);
  std::size_t byVector = 0, byAxis = 0, clipped = 0;
  const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count >= kParallelMinimumItems) reduction(+ : byVector, byAxis, clipped)
  for (std::int64_t kk = 0; kk < count; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    const std::uint32_t i = candidates.first[k], j = candidates.second[k];
    const ConvexPolygon& p = worldPolygon[i];
    const ConvexPolygon& q = worldPolygon[j];
    ContactSlot& slot = (*slots)[k];
    PairMemory& memory = (*memoryScratch)[k];
    memory.partner = j;
    slot.active = false;
    const PairMemory* previous = cache->find(i, j);
    if (previous == nullptr || !previous->overlapped) {
      Vec2 s = previous != nullptr ? previous->direction : position[j] - position[i];
      if (findSeparatingVector(p, q, &s, kSeparatingVectorIterations)) {
        memory.overlapped = false;
        memory.direction = s;
        ++byVector;
        continue;
      }
      Vec2 axis;
      if (separatedByEdgeAxis(p, q, &axis)) {
        memory.overlapped = false;
        memory.direction = axis;
        ++byAxis;
        continue;
      }
    }
    ++clipped;
    ContactGeometry g;
    if (intersectConvex(p, q, &g)) {
      slot.active = true;
      slot.area = g.area;
      slot.normal = g.normal;
      slot.point = g.point;
      memory.overlapped = true;
    } else {
      memory.overlapped = false;
      memory.direction = position[j] - position[i];
    }
  }
  // This step's cache generation, written in candidate order, becomes the previous one.
  for (std::size_t k = 0; k < n; ++k) cache->remember(candidates.first[k], (*memoryScratch)[k]);
  cache->advance();
  if (statistics != nullptr) *statistics = {byVector, byAxis, clipped};
}

}  // namespace polycrack

#include "polycrack/contact/narrow_phase.hpp"

#include <cstdint>

#include "polycrack/core/assert.hpp"
#include "polycrack/core/parallel.hpp"
#include "polycrack/geometry/separating_vector.hpp"

namespace polycrack {

PairOutcome detectPair(const PolygonArray& worldPolygon, const std::vector<Vec2>& position,
                       const std::vector<double>& boundingRadius, std::uint32_t i, std::uint32_t j, PairMemory* m,
                       ContactGeometry* g) {
  const Vec2 centres = position[j] - position[i];
  const double reach = boundingRadius[i] + boundingRadius[j];
  if (!(lengthSquared(centres) < reach * reach)) {
    *m = PairMemory{};
    return PairOutcome::SeparatedByCircle;
  }
  const PolygonView p = worldPolygon[i];
  const PolygonView q = worldPolygon[j];
  if (!m->overlapped()) {
    Vec2 s = m->direction == Vec2{} ? centres : m->direction;
    if (findSeparatingVector(p, q, &s, kSeparatingVectorIterations)) {
      m->direction = s;
      return PairOutcome::SeparatedByVector;
    }
    Vec2 axis;
    if (separatedByEdgeAxis(p, q, &axis)) {
      m->direction = axis;
      return PairOutcome::SeparatedByAxis;
    }
  }
  if (intersectConvex(p, q, g)) {
    m->markOverlapped();
    return PairOutcome::Contact;
  }
  m->direction = centres;
  return PairOutcome::ClippedApart;
}

void narrowPhase(const PolygonArray& worldPolygon, const std::vector<Vec2>& position,
                 const std::vector<double>& boundingRadius, const CandidatePairs& candidates,
                 std::vector<PairMemory>* memory, std::vector<ContactSlot>* slots,
                 NarrowPhaseStatistics* statistics) {
  const std::size_t n = candidates.size();
  POLYCRACK_ASSERT(memory->size() == n, "pair memory not aligned with the candidates");
  slots->resize(n);
  std::size_t byCircle = 0, byVector = 0, byAxis = 0, clipped = 0;
  const std::int64_t pairs = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (pairs >= kParallelMinimumItems) \
    reduction(+ : byCircle, byVector, byAxis, clipped)
  for (std::int64_t kk = 0; kk < pairs; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    ContactSlot& slot = (*slots)[k];
    ContactGeometry g;
    const PairOutcome outcome =
        detectPair(worldPolygon, position, boundingRadius, candidates.first[k], candidates.second[k], &(*memory)[k], &g);
    countOutcome(outcome, &byCircle, &byVector, &byAxis, &clipped);
    slot.active = outcome == PairOutcome::Contact;
    if (!slot.active) continue;
    slot.area = g.area;
    slot.normal = g.normal;
    slot.point = g.point;
  }
  if (statistics != nullptr) *statistics = {byCircle, byVector, byAxis, clipped};
}

}  // namespace polycrack

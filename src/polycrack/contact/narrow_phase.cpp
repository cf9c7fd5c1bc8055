#include "polycrack/contact/narrow_phase.hpp"

#include <cmath>
#include <cstdint>

#include "polycrack/geometry/separating_vector.hpp"

namespace polycrack {

PairOutcome detectPair(const PolygonArray& worldPolygon, const std::vector<Vec2>& position,
                       const std::vector<double>& boundingRadius, const std::vector<double>& travel,
                       std::uint32_t i, std::uint32_t j, PairMemory* m, ContactGeometry* g) {
  // Step 0: the clearance of a pair found separated before, or for a pair that overlapped the
  // depth of its chain vertices inside the other polygon (contact/pair_memory).
  const double travelled = travel[i] + travel[j];
  const double clearance = m->clearance;
  const bool clearanceHolds = travelled < clearance;
  if (clearanceHolds && !m->overlapped()) return PairOutcome::SeparatedByClearance;
  m->clearance = 0.0;  // every outcome below that separates or overlaps by a chain sets it anew
  const Vec2 centres = position[j] - position[i];
  const double reach = boundingRadius[i] + boundingRadius[j];
  const Vec2 xi = position[i], xj = position[j];
  const double margin = kClearanceMargin * reach + kClearanceCoordinateMargin * (std::abs(xi.x) + std::abs(xi.y) +
                                                                                  std::abs(xj.x) + std::abs(xj.y));
  if (!(lengthSquared(centres) < reach * reach)) {
    *m = PairMemory{};
    m->clearance = travelled + ((length(centres) - reach) - margin);
    return PairOutcome::SeparatedByCircle;
  }
  const PolygonView p = worldPolygon[i];
  const PolygonView q = worldPolygon[j];
  if (m->overlapped()) {
    // Temporal coherence: the edges where the outlines crossed in the previous step, and while
    // the chain's depth holds, without the chain vertices' inside checks.
    CrossingEdges e;
    if (m->crossings(&e)) {
      ChainDepth depth{clearanceHolds, 0.0};
      const ChainOutcome chain = overlapFromCrossings(p, q, e, g, nullptr, &depth);
      if (chain == ChainOutcome::Overlap) {
        m->clearance = clearanceHolds ? clearance : travelled + (depth.depth - margin);
        return PairOutcome::ContactByRememberedCrossings;
      }
      if (chain == ChainOutcome::NoArea) {
        m->direction = centres;
        return PairOutcome::ClippedApart;
      }
    }
  } else {
    Vec2 s = m->direction == Vec2{} ? centres : m->direction;
    double gap = 0.0;
    if (findSeparatingVector(p, q, &s, kSeparatingVectorIterations, &gap)) {
      m->direction = s;
      m->clearance = travelled + (gap - margin);
      return PairOutcome::SeparatedByVector;
    }
    Vec2 axis;
    if (separatedByEdgeAxis(p, q, &axis)) {
      m->direction = axis;
      m->clearance = travelled + (gapAlong(p, q, axis) - margin);
      return PairOutcome::SeparatedByAxis;
    }
  }
  // Search the crossing edges; the clip where the outlines do not cross exactly twice.
  CrossingEdges e;
  if (findCrossingEdges(p, q, &e)) {
    ChainDepth depth;
    const ChainOutcome chain = overlapFromCrossings(p, q, e, g, nullptr, &depth);
    if (chain == ChainOutcome::Overlap) {
      m->markOverlapped(e);
      m->clearance = travelled + (depth.depth - margin);
      return PairOutcome::Contact;
    }
    if (chain == ChainOutcome::NoArea) {
      m->direction = centres;
      return PairOutcome::ClippedApart;
    }
  }
  if (intersectConvex(p, q, g)) {
    m->markOverlapped();
    return PairOutcome::Contact;
  }
  m->direction = centres;
  return PairOutcome::ClippedApart;
}

}  // namespace polycrack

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
  if (travelled < m->clearance) {
    if (!m->overlapped()) return PairOutcome::SeparatedByClearance;
    // Its chain vertices are still inside the other polygon (so its bounding circles overlap):
    // the remembered crossings, without the inside checks; the clearance stays.
    CrossingEdges e;
    if (m->crossings(&e)) {
      ChainDepth held{true, 0.0};
      if (overlapFromCrossings(worldPolygon[i], worldPolygon[j], e, g, nullptr, &held) == ChainOutcome::Overlap) {
        return PairOutcome::ContactByRememberedCrossings;
      }
    }
    // Else the levels below in full (the remembered crossings once more, with their checks).
  }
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
    // Temporal coherence: the edges where the outlines crossed in the previous step.
    CrossingEdges e;
    if (m->crossings(&e)) {
      ChainDepth depth;
      const ChainOutcome chain = overlapFromCrossings(p, q, e, g, nullptr, &depth);
      if (chain == ChainOutcome::Overlap) {
        m->clearance = travelled + (depth.depth - margin);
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

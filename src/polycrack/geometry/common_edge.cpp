#include "polycrack/geometry/common_edge.hpp"

namespace polycrack {

double sharedEdgeLength(const ConvexPolygon& p, const ConvexPolygon& q, double lineTolerance, Vec2* midpoint) {
  double total = 0.0;
  Vec2 weighted{};
  forEachCommonEdgePiece(p, q, lineTolerance, [&](Vec2 e0, Vec2 u, double lo, double hi) {
    total += hi - lo;
    weighted += (hi - lo) * (e0 + (0.5 * (lo + hi)) * u);
  });
  if (midpoint != nullptr && total > 0.0) *midpoint = (1.0 / total) * weighted;
  return total;
}

bool commonEdge(PolygonView p, PolygonView q, double lineTolerance, Vec2* start, Vec2* end) {
  bool found = false;
  Vec2 origin{}, direction{};   // the line of the first piece: origin + s direction
  double sLo = 0.0, sHi = 0.0;  // extreme piece ends along it [m]
  forEachCommonEdgePiece(p, q, lineTolerance, [&](Vec2 e0, Vec2 u, double lo, double hi) {
    if (!found) {
      found = true;
      origin = e0;
      direction = u;
      sLo = lo;
      sHi = hi;
      return;
    }
    // A later piece on the same line (an edge of p split by a vertex of q, or the reverse).
    sLo = std::min(sLo, dot(e0 + lo * u - origin, direction));
    sHi = std::max(sHi, dot(e0 + hi * u - origin, direction));
  });
  if (!found) return false;
  *start = origin + sLo * direction;
  *end = origin + sHi * direction;
  return true;
}

}  // namespace polycrack

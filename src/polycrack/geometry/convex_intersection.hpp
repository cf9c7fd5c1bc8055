#pragma once
// Overlap of two convex polygons: the overlap polygon, its area and the contact line (the chord
// between the two points where the outlines cross), docs/model.md section 4 and paper eq. 4.
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// The overlap of two convex polygons has at most n + m vertices.
using OverlapPolygon = PolygonBuffer<2 * kMaxPolygonVertices>;

struct ContactGeometry {
  double area = 0.0;        // overlap area [m^2], >= 0
  Vec2 normal{1.0, 0.0};    // unit normal, pointing from p to q
  Vec2 point{};             // force point: midpoint of the contact line [m]
  Vec2 lineStart{};         // contact line end points (crossings of the outlines) [m]
  Vec2 lineEnd{};
  double lineLength = 0.0;  // |lineEnd - lineStart| [m]
};

// Computes the overlap of the convex CCW polygons p and q (Sutherland-Hodgman: p clipped by the
// half-planes of q's edges, O(n m)). Returns false, leaving `out` untouched, when the overlap has
// no area. Each vertex of the overlap remembers whether the edge leaving it lies on q's outline;
// those edges form the chain of q's outline inside p, which runs from one crossing point to the
// other. The chord of that chain is the contact line, and
//   S_q = sum over q-edges of the overlap of (outward normal * length) = rightPerp(c2 - c1)
// so that n = -S_q / |S_q| points from p to q. S_q is also the gradient of the overlap area
// with respect to a translation of q, so the elastic force k d A / l * n lowers the overlap.
// Degenerate cases (all finite; documented in the .cpp): collinear and shared edges, vertices on
// edges, one polygon inside the other, slivers.
bool intersectConvex(PolygonView p, PolygonView q, ContactGeometry* out,
                     OverlapPolygon* overlapOut = nullptr);

// Overlap area only (same clipping), 0 when disjoint.
double overlapArea(PolygonView p, PolygonView q);

}  // namespace polycrack

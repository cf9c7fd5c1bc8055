#pragma once
// Separation tests for convex polygons, docs/model.md section 5 level 3.
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// Separating-vector iteration of Chung & Wang (1996):
//   p* = argmax_{v in P} s.v,  q* = argmin_{v in Q} s.v
//   if s.p* < s.q*: s separates P from Q, done
//   else r = (q* - p*) / |q* - p*|,  s <- s - 2 (r.s) r      (reflect s)
// `direction` is the start value (a cached s of this pair, or the centre difference) and returns
// the last iterate, a separating direction when the result is true. At most `maxIterations`.
// Returns false when no separating direction was found (the polygons may still be disjoint).
// On success `gap`, when given, receives the gap along the returned direction (gapAlong below),
// from the supports the last iteration found.
bool findSeparatingVector(PolygonView p, PolygonView q, Vec2* direction,
                          int maxIterations, double* gap = nullptr);

// Exact separating-axis test over all edge normals of both polygons (2D, convex): returns true
// and the axis (an outward edge normal, pointing from P towards Q) when the polygons are
// strictly separated; touching polygons are not separated.
bool separatedByEdgeAxis(PolygonView p, PolygonView q, Vec2* axis);

// The gap between P and Q along a direction s (any length, not zero):
//   (min_{v in Q} s.v - max_{v in P} s.v) / |s|                                           [m]
// positive exactly when s separates P from Q; the distance between the polygons is at least it.
double gapAlong(PolygonView p, PolygonView q, Vec2 s);

}  // namespace polycrack

#include "polycrack/geometry/convex_polygon.hpp"

#include <algorithm>
#include <cmath>

namespace polycrack {

double signedArea(const Vec2* v, int n) {
  // Shoelace about v_0: A = 1/2 sum cross(v_i - v_0, v_i+1 - v_0); exact for any origin but
  // better conditioned when the polygon is far from the origin.
  double twiceArea = 0.0;
  for (int i = 1; i + 1 < n; ++i) twiceArea += cross(v[i] - v[0], v[i + 1] - v[0]);
  return 0.5 * twiceArea;
}

Vec2 centroid(const Vec2* v, int n) {
  // Fan of triangles (v_0, v_i, v_i+1): c = sum A_i c_i / sum A_i, c_i = (v_0 + v_i + v_i+1) / 3.
  double twiceArea = 0.0;
  Vec2 weighted{};
  for (int i = 1; i + 1 < n; ++i) {
    const Vec2 a = v[i] - v[0];
    const Vec2 b = v[i + 1] - v[0];
    const double w = cross(a, b);
    twiceArea += w;
    weighted += w * (a + b);
  }
  if (twiceArea == 0.0) {
    // Degenerate (zero area): the mean of the vertices keeps the answer finite.
    Vec2 mean{};
    for (int i = 0; i < n; ++i) mean += v[i];
    return (1.0 / n) * mean;
  }
  return v[0] + (1.0 / (3.0 * twiceArea)) * weighted;
}

double polarMomentAboutCentroid(const Vec2* v, int n) {
  const Vec2 c = centroid(v, n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = v[i] - c;
    const Vec2 b = v[(i + 1) % n] - c;
    sum += cross(a, b) * (dot(a, a) + dot(a, b) + dot(b, b));
  }
  return sum / 12.0;
}

double boundingRadius(const Vec2* v, int n, Vec2 c) {
  double r2 = 0.0;
  for (int i = 0; i < n; ++i) r2 = std::max(r2, lengthSquared(v[i] - c));
  return std::sqrt(r2);
}

bool isConvexCounterClockwise(const Vec2* v, int n, double relativeTolerance) {
  if (n < 3) return false;
  double scale2 = 0.0;
  for (int i = 0; i < n; ++i) scale2 = std::max(scale2, lengthSquared(v[i] - v[0]));
  if (scale2 == 0.0) return false;
  const double tolerance = relativeTolerance * scale2;
  double totalTurn = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = v[(i + 1) % n] - v[i];
    const Vec2 b = v[(i + 2) % n] - v[(i + 1) % n];
    if (cross(a, b) < -tolerance) return false;
    totalTurn += std::atan2(cross(a, b), dot(a, b));
  }
  // A convex CCW polygon turns once (2 pi); a star-shaped self-overlapping one turns more.
  return signedArea(v, n) > 0.0 && std::abs(totalTurn - 2.0 * M_PI) < 1e-6;
}

ParticleShape makeParticleShape(const ConvexPolygon& world, Vec2* centroidOut) {
  ParticleShape shape;
  const Vec2 c = centroid(world);
  shape.local.count = world.count;
  for (int i = 0; i < world.count; ++i) shape.local[i] = world[i] - c;
  shape.area = signedArea(shape.local);
  shape.polarMoment = polarMomentAboutCentroid(shape.local);
  shape.boundingRadius = boundingRadius(shape.local.data(), shape.local.count, Vec2{});
  if (centroidOut != nullptr) *centroidOut = c;
  return shape;
}

}  // namespace polycrack

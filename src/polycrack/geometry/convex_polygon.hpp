#pragma once
// Convex polygon value type with fixed capacity (no heap), and its closed-form properties.
//
// A particle's reference shape stores its vertices relative to its centroid, counter-clockwise;
// the world polygon of a particle (vertices in absolute coordinates) uses the same type.
#include <array>
#include <cstdint>

#include "polycrack/core/assert.hpp"
#include "polycrack/core/vec2.hpp"

namespace polycrack {

// Voronoi cells of the random lattice have up to about 12 vertices; a cell trimmed by the
// specimen outline can gain a few more.
inline constexpr int kMaxPolygonVertices = 16;

template <int Capacity>
struct PolygonBuffer {
  std::array<Vec2, Capacity> vertices{};
  int count = 0;

  void clear() { count = 0; }
  void push(Vec2 v) {
    POLYCRACK_ASSERT(count < Capacity, "polygon vertex capacity exceeded");
    vertices[static_cast<std::size_t>(count++)] = v;
  }
  Vec2 operator[](int i) const { return vertices[static_cast<std::size_t>(i)]; }
  Vec2& operator[](int i) { return vertices[static_cast<std::size_t>(i)]; }
  const Vec2* data() const { return vertices.data(); }
};

using ConvexPolygon = PolygonBuffer<kMaxPolygonVertices>;

// Read-only view of a polygon's vertices wherever they are stored: a PolygonBuffer, or one entry
// of a PolygonArray (geometry/polygon_array.hpp), whose flat storage keeps the step's world
// polygons at their real vertex count. The geometry kernels take views.
struct PolygonView {
  const Vec2* vertices = nullptr;
  int count = 0;

  constexpr PolygonView() = default;
  constexpr PolygonView(const Vec2* v, int n) : vertices(v), count(n) {}
  template <int C>
  constexpr PolygonView(const PolygonBuffer<C>& p) : vertices(p.data()), count(p.count) {}  // NOLINT: implicit by design
  Vec2 operator[](int i) const { return vertices[i]; }
  const Vec2* data() const { return vertices; }
};

// Signed area by the shoelace formula, A = 1/2 sum cross(v_i, v_i+1); positive when CCW.
double signedArea(const Vec2* v, int n);

// The axis-aligned rectangle [lo.x, hi.x] x [lo.y, hi.y], CCW from lo (the rig's platens, strips,
// jaws).
inline ConvexPolygon axisAlignedBox(Vec2 lo, Vec2 hi) {
  ConvexPolygon p;
  p.push(lo);
  p.push({hi.x, lo.y});
  p.push(hi);
  p.push({lo.x, hi.y});
  return p;
}
// Centroid c = 1/(6A) sum cross(v_i, v_i+1) (v_i + v_i+1), evaluated about v_0 for accuracy.
Vec2 centroid(const Vec2* v, int n);
// Polar second moment of area about the centroid, J = integral of |x - c|^2 dA [m^4].
// Triangle fan about the centroid: J = 1/12 sum cross(a, b) (a.a + a.b + b.b), a, b = v - c.
double polarMomentAboutCentroid(const Vec2* v, int n);
// Largest distance from the point c to a vertex.
double boundingRadius(const Vec2* v, int n, Vec2 c);
// True when the polygon is strictly convex or has collinear runs, counter-clockwise, and has at
// least three vertices and positive area. Relative tolerance on the turn test.
bool isConvexCounterClockwise(const Vec2* v, int n, double relativeTolerance = 1e-12);

template <int C>
double signedArea(const PolygonBuffer<C>& p) { return signedArea(p.data(), p.count); }
template <int C>
Vec2 centroid(const PolygonBuffer<C>& p) { return centroid(p.data(), p.count); }
template <int C>
double polarMomentAboutCentroid(const PolygonBuffer<C>& p) { return polarMomentAboutCentroid(p.data(), p.count); }

// Reference shape of a particle: the polygon relative to its centroid and its closed-form data.
struct ParticleShape {
  ConvexPolygon local;            // vertices relative to the centroid, CCW [m]
  double area = 0.0;              // [m^2]
  double polarMoment = 0.0;       // J_z about the centroid [m^4]
  double boundingRadius = 0.0;    // max |vertex| [m]
};

// Builds the shape of a convex CCW polygon given in world coordinates; returns its centroid
// through `centroidOut`.
ParticleShape makeParticleShape(const ConvexPolygon& world, Vec2* centroidOut);

// World polygon of a shape placed at `position` and rotated by `rotation`.
inline void placeShape(const ParticleShape& shape, Vec2 position, Rotation rotation, ConvexPolygon* out) {
  out->count = shape.local.count;
  for (int i = 0; i < shape.local.count; ++i) (*out)[i] = position + rotation.apply(shape.local[i]);
}

}  // namespace polycrack

#pragma once
// The working polygon of the specimen generator: a convex CCW polygon with a larger capacity than
// a particle (a Voronoi cell before trimming may reach far into a part of the bounding box that
// holds no lattice points), cut by half-planes in place and cleaned of round-off vertices.
// The capacity is checked in every build type: exceeding it aborts instead of writing past the
// buffer.
#include <array>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

inline constexpr int kMaxCellVertices = 128;

class CellPolygon {
 public:
  CellPolygon() = default;
  CellPolygon(const Vec2* vertices, int count) { assign(vertices, count); }

  void assign(const Vec2* vertices, int count);
  int size() const { return count_; }
  const Vec2* data() const { return buffers_[current_].data(); }
  Vec2 operator[](int i) const { return buffers_[current_][static_cast<std::size_t>(i)]; }

  // One Sutherland-Hodgman step: keeps the closed half-plane dot(normal, x - point) <= 0.
  // A vertex on the line stays; an edge that crosses it gets the crossing point
  //   v = v_k + t (v_k+1 - v_k),  t = s_k / (s_k - s_k+1),  s = dot(normal, v - point).
  // Returns true when some vertex lay strictly outside (the polygon changed).
  bool clip(Vec2 normal, Vec2 point);

  // Keeps the part inside the convex CCW polygon `piece` (n vertices): one clip per edge, by the
  // line through it (interior on the left).
  void clipToConvex(const Vec2* piece, int n);

  // Drops, until none is left, every vertex that lies within `tolerance` [m] of its predecessor
  // or of the chord between its two neighbours (duplicates, collinear vertices and round-off
  // reflex vertices). Fewer than 3 vertices remain when the polygon has no area.
  void removeDegenerateVertices(double tolerance);

 private:
  void setFromBuffer(int buffer, int count) { current_ = buffer; count_ = count; }

  std::array<std::array<Vec2, kMaxCellVertices>, 2> buffers_;
  int current_ = 0;
  int count_ = 0;
};

}  // namespace polycrack

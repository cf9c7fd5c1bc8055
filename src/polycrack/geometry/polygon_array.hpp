#pragma once
// Polygons of different vertex counts in one flat vertex array (compressed rows, like the CSR
// incidence of the neighbour list): entry i has the vertices vertex[start(i) .. start(i + 1)).
// 16 bytes per real vertex, against the 264 bytes of a ConvexPolygon (capacity 16) whatever its
// count; the particles of a VRL specimen have 6 vertices on average, so the step's per-particle
// polygon sweeps stream 2.6x fewer bytes (bench/README.md, "Memory per particle").
//
// Access: on a const array a[i] is a PolygonView; on a non-const one a[i] is the entry's
// PolygonSlot (a pointer and the count, kept per entry, rebound whenever the storage moves), which
// reads like a view and is written through placeShape like a ConvexPolygon. An entry's vertex
// count is fixed when it is appended. The step itself uses vertices() and start() directly.
#include <cstdint>
#include <vector>

#include "polycrack/core/assert.hpp"
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// Writable handle of one entry of a PolygonArray.
struct PolygonSlot {
  Vec2* vertices = nullptr;
  int count = 0;
  Vec2 operator[](int i) const { return vertices[i]; }
  Vec2& operator[](int i) { return vertices[i]; }
  operator PolygonView() const { return {vertices, count}; }  // NOLINT: implicit by design
};

class PolygonArray {
 public:
  PolygonArray() = default;
  PolygonArray(const PolygonArray& other) : start_(other.start_), vertex_(other.vertex_), slot_(other.slot_) { rebind(); }
  PolygonArray& operator=(const PolygonArray& other) {
    if (this != &other) {
      start_ = other.start_;
      vertex_ = other.vertex_;
      slot_ = other.slot_;
      rebind();
    }
    return *this;
  }
  PolygonArray(PolygonArray&&) noexcept = default;  // a moved vector keeps its storage: slots stay valid
  PolygonArray& operator=(PolygonArray&&) noexcept = default;

  std::size_t size() const { return slot_.size(); }
  bool empty() const { return slot_.empty(); }
  void clear() { start_.assign(1, 0); vertex_.clear(); slot_.clear(); }

  // Appends a polygon (at most kMaxPolygonVertices vertices, which the clipping relies on).
  void push_back(PolygonView p) {
    POLYCRACK_ASSERT(p.count >= 0 && p.count <= kMaxPolygonVertices, "polygon vertex capacity exceeded");
    const Vec2* before = vertex_.data();
    vertex_.insert(vertex_.end(), p.vertices, p.vertices + p.count);
    start_.push_back(static_cast<std::uint32_t>(vertex_.size()));
    slot_.push_back({nullptr, p.count});
    if (vertex_.data() != before) {
      rebind();
    } else {
      slot_.back().vertices = vertex_.data() + start_[start_.size() - 2];
    }
  }

  PolygonView operator[](std::size_t i) const {
    return {vertex_.data() + start_[i], static_cast<int>(start_[i + 1] - start_[i])};
  }
  PolygonSlot& operator[](std::size_t i) { return slot_[i]; }

  // Flat storage: entry i is vertices()[start()[i] .. start()[i + 1]).
  const std::uint32_t* start() const { return start_.data(); }
  const Vec2* vertices() const { return vertex_.data(); }
  Vec2* vertices() { return vertex_.data(); }
  std::size_t vertexCount() const { return vertex_.size(); }

 private:
  void rebind() {
    for (std::size_t i = 0; i < slot_.size(); ++i) slot_[i].vertices = vertex_.data() + start_[i];
  }

  std::vector<std::uint32_t> start_{0};  // size() + 1 entries
  std::vector<Vec2> vertex_;
  std::vector<PolygonSlot> slot_;
};

// placeShape into an entry of a PolygonArray (the same arithmetic as into a ConvexPolygon).
inline void placeShape(const ParticleShape& shape, Vec2 position, Rotation rotation, PolygonSlot* out) {
  POLYCRACK_ASSERT(out->count == shape.local.count, "polygon slot and shape differ in vertex count");
  for (int i = 0; i < shape.local.count; ++i) (*out)[i] = position + rotation.apply(shape.local[i]);
}

}  // namespace polycrack

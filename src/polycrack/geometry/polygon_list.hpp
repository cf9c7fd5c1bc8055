#pragma once
// Read-only list of polygons for the writers (formats/vtk_writer, reports/picture): either fixed-capacity
// polygons (a span of ConvexPolygon, e.g. those placed from a snapshot) or the flat entries of a
// PolygonArray (the System's world polygons), without copying the latter into ConvexPolygons
// (264 bytes each: 26 MB at 100k particles, on top of the writers' own buffers).
#include <cstddef>
#include <span>
#include <vector>

#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/geometry/polygon_array.hpp"

namespace polycrack {

class PolygonList {
 public:
  PolygonList() = default;
  PolygonList(std::span<const ConvexPolygon> polygons) : buffers_(polygons) {}            // NOLINT: implicit
  PolygonList(const std::vector<ConvexPolygon>& polygons) : buffers_(polygons) {}         // NOLINT: implicit
  PolygonList(const PolygonArray& polygons) : array_(&polygons) {}                        // NOLINT: implicit

  std::size_t size() const { return array_ != nullptr ? array_->size() : buffers_.size(); }
  bool empty() const { return size() == 0; }
  PolygonView operator[](std::size_t i) const {
    return array_ != nullptr ? (*array_)[i] : PolygonView(buffers_[i]);
  }

 private:
  std::span<const ConvexPolygon> buffers_;
  const PolygonArray* array_ = nullptr;
};

}  // namespace polycrack

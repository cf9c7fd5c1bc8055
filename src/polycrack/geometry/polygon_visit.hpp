#pragma once
// A convex polygon's fields for a visit (core/state_archive.hpp): its vertex count (uint32), then
// its vertices [m]. A load checks the count against the polygon's capacity, failing with
// `tooMany`.
#include <cstdint>

#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

template <class Archive, class Polygon>
void visitPolygon(Archive& a, Polygon& p, const char* tooMany) {
  std::uint32_t count = static_cast<std::uint32_t>(p.count);
  a.value("vertex count", count);
  if constexpr (Archive::kLoading) {
    if (count > static_cast<std::uint32_t>(kMaxPolygonVertices)) a.fail(tooMany);
    p = ConvexPolygon{};
  }
  for (std::uint32_t v = 0; v < count; ++v) {
    Vec2 vertex{};
    if constexpr (!Archive::kLoading) vertex = p[static_cast<int>(v)];
    a.value("vertex", vertex);
    if constexpr (Archive::kLoading) p.push(vertex);
  }
}

}  // namespace polycrack

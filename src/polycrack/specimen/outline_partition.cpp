#include "polycrack/specimen/outline_partition.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <iterator>
#include <list>

#include "polycrack/core/assert.hpp"
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PartitionTraits = CGAL::Partition_traits_2<Kernel>;

constexpr int kOptimalPartitionMaxVertices = 48;

OutlinePiece makePiece(std::vector<Vec2> vertices) {
  OutlinePiece piece;
  piece.boxMin = piece.boxMax = vertices.front();
  for (const Vec2& v : vertices) {
    piece.boxMin = {std::min(piece.boxMin.x, v.x), std::min(piece.boxMin.y, v.y)};
    piece.boxMax = {std::max(piece.boxMax.x, v.x), std::max(piece.boxMax.y, v.y)};
  }
  piece.vertices = std::move(vertices);
  return piece;
}

// Drops the vertices where the outline goes straight on (turn exactly zero; a fold-back is
// rejected by outlineProblem).
std::vector<Vec2> withoutStraightVertices(const std::vector<Vec2>& outline) {
  std::vector<Vec2> kept;
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 prev = outline[(i + n - 1) % n];
    const Vec2 next = outline[(i + 1) % n];
    if (cross(outline[i] - prev, next - outline[i]) != 0.0) kept.push_back(outline[i]);
  }
  return kept;
}

}  // namespace

std::vector<OutlinePiece> convexPartition(const std::vector<Vec2>& ccwOutline) {
  const std::vector<Vec2> outline = withoutStraightVertices(ccwOutline);
  POLYCRACK_ASSERT(outline.size() >= 3 && signedArea(outline.data(), static_cast<int>(outline.size())) > 0.0,
                   "outline must be simple and CCW");
  const std::size_t n = outline.size();
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) {
    convex = cross(outline[(i + 1) % n] - outline[i], outline[(i + 2) % n] - outline[(i + 1) % n]) > 0.0;
  }
  std::vector<OutlinePiece> pieces;
  if (convex) {
    pieces.push_back(makePiece(outline));
    return pieces;
  }
  std::vector<PartitionTraits::Point_2> points;
  points.reserve(n);
  for (const Vec2& v : outline) points.emplace_back(v.x, v.y);
  std::list<PartitionTraits::Polygon_2> parts;
  if (static_cast<int>(n) <= kOptimalPartitionMaxVertices) {
    CGAL::optimal_convex_partition_2(points.begin(), points.end(), std::back_inserter(parts));
  } else {
    CGAL::approx_convex_partition_2(points.begin(), points.end(), std::back_inserter(parts));
  }
  for (const auto& part : parts) {
    std::vector<Vec2> vertices;
    for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v) vertices.push_back({v->x(), v->y()});
    if (signedArea(vertices.data(), static_cast<int>(vertices.size())) < 0.0) std::reverse(vertices.begin(), vertices.end());
    pieces.push_back(makePiece(std::move(vertices)));
  }
  return pieces;
}

}  // namespace polycrack

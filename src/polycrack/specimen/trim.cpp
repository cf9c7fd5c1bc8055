#include "polycrack/specimen/trim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polycrack/core/assert.hpp"
#include "polycrack/geometry/convex_hull.hpp"
#include "polycrack/specimen/tolerances.hpp"

namespace polycrack {
namespace {

struct Part {
  CellPolygon polygon;
  double area = 0.0;
};

void cellBounds(const CellPolygon& cell, Vec2* lo, Vec2* hi) {
  *lo = *hi = cell[0];
  for (int i = 1; i < cell.size(); ++i) {
    *lo = {std::min(lo->x, cell[i].x), std::min(lo->y, cell[i].y)};
    *hi = {std::max(hi->x, cell[i].x), std::max(hi->y, cell[i].y)};
  }
}

void appendVertices(const CellPolygon& p, std::vector<Vec2>* points) {
  for (int i = 0; i < p.size(); ++i) points->push_back(p[i]);
}

// Replaces the parts at `indices` (ascending) by the convex hull of their union when that hull
// is their union, i.e. has their summed area (to kConvexUnion). Returns whether it merged.
bool mergeIfConvex(std::vector<Part>* parts, const std::vector<std::size_t>& indices, double tolerance) {
  std::vector<Vec2> points;
  double summedArea = 0.0;
  for (std::size_t k : indices) {
    appendVertices((*parts)[k].polygon, &points);
    summedArea += (*parts)[k].area;
  }
  const std::vector<Vec2> hull = convexHull(std::move(points));
  const double hullArea = signedArea(hull.data(), static_cast<int>(hull.size()));
  if (hullArea > summedArea * (1.0 + specimen_tolerance::kConvexUnion)) return false;
  Part merged;
  merged.polygon.assign(hull.data(), static_cast<int>(hull.size()));
  merged.polygon.removeDegenerateVertices(tolerance);
  merged.area = signedArea(merged.polygon.data(), merged.polygon.size());
  (*parts)[indices.front()] = merged;
  for (std::size_t k = indices.size(); k-- > 1;) parts->erase(parts->begin() + static_cast<std::ptrdiff_t>(indices[k]));
  return true;
}

void emit(const Vec2* v, int n, std::vector<ConvexPolygon>* out) {
  if (n > kMaxPolygonVertices) {
    // Cut along the chord v_0 - v_h into two convex polygons that share it.
    const int h = n / 2;
    emit(v, h + 1, out);
    Vec2 rest[kMaxCellVertices];
    for (int i = h; i < n; ++i) rest[i - h] = v[i];
    rest[n - h] = v[0];
    emit(rest, n - h + 1, out);
    return;
  }
  ConvexPolygon particle;
  for (int i = 0; i < n; ++i) particle.push(v[i]);
  POLYCRACK_ASSERT(isConvexCounterClockwise(particle.data(), particle.count), "trimmed particle not convex CCW");
  out->push_back(particle);
}

}  // namespace

double cutVertexTolerance(const CellPolygon& cell, double cellSize) {
  Vec2 lo, hi;
  cellBounds(cell, &lo, &hi);
  // kVertex * a, but never below the round-off of the coordinates (a specimen far from the
  // origin): 64 ulps of the largest coordinate.
  const double coordinateScale = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(hi.x), std::abs(hi.y)});
  return std::max(specimen_tolerance::kVertex * cellSize, 64.0 * std::numeric_limits<double>::epsilon() * coordinateScale);
}

int mergeAndEmit(const std::vector<CellPolygon>& pieces, double vertexTolerance, std::vector<ConvexPolygon>* out) {
  std::vector<Part> parts;
  parts.reserve(pieces.size());
  for (const CellPolygon& piece : pieces) parts.push_back({piece, signedArea(piece.data(), piece.size())});

  // Merge the parts back wherever their union is convex: all at once, else pair by pair.
  if (parts.size() > 1) {
    std::vector<std::size_t> all(parts.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    if (!mergeIfConvex(&parts, all, vertexTolerance)) {
      bool merged = true;
      while (merged) {
        merged = false;
        for (std::size_t i = 0; i < parts.size() && !merged; ++i) {
          for (std::size_t j = i + 1; j < parts.size() && !merged; ++j) merged = mergeIfConvex(&parts, {i, j}, vertexTolerance);
        }
      }
    }
  }

  const std::size_t before = out->size();
  for (const Part& part : parts) emit(part.polygon.data(), part.polygon.size(), out);
  return static_cast<int>(out->size() - before);
}

int trimCell(const CellPolygon& cell, const std::vector<OutlinePiece>& pieces, double cellSize,
             std::vector<ConvexPolygon>* out) {
  Vec2 lo, hi;
  cellBounds(cell, &lo, &hi);
  const double vertexTolerance = cutVertexTolerance(cell, cellSize);
  const double zeroArea = specimen_tolerance::kZeroArea * cellSize * cellSize;

  // Cut the cell against each convex piece of the outline near it.
  std::vector<CellPolygon> parts;
  for (const OutlinePiece& piece : pieces) {
    if (piece.boxMax.x < lo.x || piece.boxMin.x > hi.x || piece.boxMax.y < lo.y || piece.boxMin.y > hi.y) continue;
    CellPolygon part = cell;
    part.clipToConvex(piece.vertices.data(), static_cast<int>(piece.vertices.size()));
    part.removeDegenerateVertices(vertexTolerance);
    if (part.size() < 3) continue;
    if (signedArea(part.data(), part.size()) > zeroArea) parts.push_back(part);
  }
  return mergeAndEmit(parts, vertexTolerance, out);
}

}  // namespace polycrack

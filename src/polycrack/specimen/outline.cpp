#include "polycrack/specimen/outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {
namespace {

// Orientation of c relative to the line a->b: > 0 left, < 0 right, 0 collinear (exact for the
// inputs up to round-off of one cross product; tolerance relative to the outline size).
int orientation(Vec2 a, Vec2 b, Vec2 c, double tolerance) {
  const double v = cross(b - a, c - a);
  return v > tolerance ? 1 : (v < -tolerance ? -1 : 0);
}

bool onSegment(Vec2 a, Vec2 b, Vec2 c) {  // c collinear with a-b: is it within the segment?
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

bool segmentsTouch(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double tolerance) {
  const int o1 = orientation(a, b, c, tolerance), o2 = orientation(a, b, d, tolerance);
  const int o3 = orientation(c, d, a, tolerance), o4 = orientation(c, d, b, tolerance);
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0) return true;
  return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
         (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

std::string format(const char* fmt, double a, double b) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, fmt, a, b);
  return buffer;
}

}  // namespace

std::string outlineProblem(const std::vector<Vec2>& outline) {
  const int n = static_cast<int>(outline.size());
  if (n < 3) return "needs at least 3 vertices, got " + std::to_string(n);
  for (const Vec2& v : outline) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) return "vertices must be finite numbers";
  }
  double size = 0.0;
  for (const Vec2& v : outline) size = std::max({size, std::abs(v.x - outline[0].x), std::abs(v.y - outline[0].y)});
  const double tolerance = 1e-12 * size * size;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (length(outline[i] - outline[j]) <= 1e-12 * size) {
        return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " repeat the point" +
               format(" (%g, %g)", outline[i].x, outline[i].y);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    const Vec2 a = outline[i], b = outline[(i + 1) % n];
    for (int j = i + 1; j < n; ++j) {
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      const Vec2 c = outline[j], d = outline[(j + 1) % n];
      if (neighbours) {
        // Adjacent edges share a vertex; they must not fold back onto each other.
        const Vec2 shared = j == i + 1 ? b : a;
        const Vec2 other1 = j == i + 1 ? a : b;
        const Vec2 other2 = j == i + 1 ? d : c;
        if (orientation(other1, shared, other2, tolerance) == 0 &&
            dot(other1 - shared, other2 - shared) > 0.0) {
          return "edges " + std::to_string(i) + " and " + std::to_string(j) + " fold back onto each other";
        }
        continue;
      }
      if (segmentsTouch(a, b, c, d, tolerance)) {
        return "is not a simple polygon: edges " + std::to_string(i) + " and " + std::to_string(j) +
               " intersect";
      }
    }
  }
  // Checked after the crossings, so that a bow-tie is reported as such rather than by its
  // (possibly cancelling) signed area.
  const double area = signedArea(outline.data(), n);
  if (!(std::abs(area) > 1e-12 * size * size)) return "has zero area";
  return "";
}

std::vector<Vec2> counterClockwise(std::vector<Vec2> outline) {
  if (signedArea(outline.data(), static_cast<int>(outline.size())) < 0.0) std::reverse(outline.begin(), outline.end());
  return outline;
}

bool outlineContains(const std::vector<Vec2>& outline, Vec2 point) {
  bool inside = false;
  const std::size_t n = outline.size();
  for (std::size_t i = 0, k = n - 1; i < n; k = i++) {
    const Vec2 a = outline[k], b = outline[i];
    if ((a.y > point.y) != (b.y > point.y)) {
      // x of the edge at the point's height; the point is left of the edge when x > point.x.
      const double x = a.x + (point.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (x > point.x) inside = !inside;
    }
  }
  return inside;
}

void outlineBounds(const std::vector<Vec2>& outline, Vec2* boxMin, Vec2* boxMax) {
  Vec2 lo = outline.front(), hi = outline.front();
  for (const Vec2& v : outline) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  *boxMin = lo;
  *boxMax = hi;
}

std::vector<Vec2> rectangleOutline(double width, double height) {
  return {{0.0, 0.0}, {width, 0.0}, {width, height}, {0.0, height}};
}

std::vector<Vec2> discOutline(double diameter, double particleSize) {
  const double r = 0.5 * diameter;
  const double spacing = 0.25 * particleSize;
  const int sides = static_cast<int>(std::clamp(std::ceil(std::numbers::pi * diameter / spacing / 4.0) * 4.0, 32.0, 4096.0));
  std::vector<Vec2> outline(static_cast<std::size_t>(sides));
  for (int k = 0; k < sides; ++k) {
    // From the bottom (angle -pi/2) counter-clockwise; sides is a multiple of 4, so the top
    // vertex is one of them.
    const double angle = -0.5 * std::numbers::pi + 2.0 * std::numbers::pi * k / sides;
    outline[static_cast<std::size_t>(k)] = {r + r * std::cos(angle), r + r * std::sin(angle)};
  }
  return outline;
}

std::vector<Vec2> notchedBeamOutline(double width, double height, double notchDepth, double notchWidth) {
  if (!(notchDepth > 0.0)) return rectangleOutline(width, height);
  const double x0 = 0.5 * (width - notchWidth), x1 = 0.5 * (width + notchWidth);
  return {{0.0, 0.0}, {x0, 0.0}, {x0, notchDepth}, {x1, notchDepth}, {x1, 0.0}, {width, 0.0}, {width, height}, {0.0, height}};
}

double notchWidth(const SpecimenParameters& p) { return p.notchWidth > 0.0 ? p.notchWidth : p.particleSize; }

}  // namespace polycrack

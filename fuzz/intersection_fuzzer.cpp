// libFuzzer target: the overlap of two convex polygons (geometry/convex_intersection). The
// polygons are the convex hulls of up to 12 points each, taken from the fuzz bytes:
//   byte 0: length scale 10^-(b % 7) m (1 m down to 1 micrometre, particle sizes and below);
//   bytes 1-2: offset of the whole scene in units of the scale (up to 16 scales), so that the
//              coordinates are large against the polygons as in a specimen;
//   byte 3: number of points of p (3..12); then 4 bytes per point (two int16 coordinates), p's
//           points then q's (up to 12, from what remains).
// The hull is computed exactly on the integers (Andrew's monotone chain, collinear points
// dropped) and scaled; a hull that is no longer strictly convex after rounding is skipped (the
// precondition of intersectConvex). Checked: no crash, no sanitizer report; the overlap area is
// finite, >= 0, and at most the smaller polygon's area (relative 1e-9); the normal and the force
// point are finite, the normal a unit vector; overlapArea agrees; the area of q inside p is the
// area of p inside q (relative 1e-9 of the smaller area, plus rounding of the coordinates).
// The overlap from the crossing edges (geometry/crossing_chain) where the search finds them and
// the checks accept them: the clip's area to the same bound (no area where it reports none), a
// finite unit normal, and a wrong first edge either refused or (a degenerate placement with two
// descriptions of one polygon) giving the same area.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/geometry/crossing_chain.hpp"

namespace {
using polycrack::ConvexPolygon;
using polycrack::Vec2;

struct IntPoint {
  std::int64_t x, y;
  bool operator<(const IntPoint& o) const { return x != o.x ? x < o.x : y < o.y; }
  bool operator==(const IntPoint& o) const { return x == o.x && y == o.y; }
};

std::int64_t cross(IntPoint o, IntPoint a, IntPoint b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Counter-clockwise hull without collinear points (Andrew 1979).
std::vector<IntPoint> hull(std::vector<IntPoint> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  std::vector<IntPoint> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h.size() >= 3 ? h : std::vector<IntPoint>{};
}

bool toPolygon(const std::vector<IntPoint>& h, double scale, Vec2 offset, ConvexPolygon* out) {
  if (h.size() < 3) return false;
  out->clear();
  for (const IntPoint& v : h) out->push(offset + Vec2{scale * v.x / 32768.0, scale * v.y / 32768.0});
  return polycrack::isConvexCounterClockwise(out->data(), out->count);
}

std::int16_t int16At(const std::uint8_t* d) { return static_cast<std::int16_t>(d[0] | (d[1] << 8)); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4 + 2 * 3 * 4) return 0;
  const double scale = std::pow(10.0, -static_cast<double>(data[0] % 7));
  const Vec2 offset{scale * (static_cast<int>(data[1]) - 128) / 8.0, scale * (static_cast<int>(data[2]) - 128) / 8.0};
  const std::size_t countP = 3 + data[3] % 10;
  std::vector<IntPoint> pointsP, pointsQ;
  std::size_t at = 4;
  for (std::size_t i = 0; i < countP && at + 4 <= size; ++i, at += 4) pointsP.push_back({int16At(data + at), int16At(data + at + 2)});
  for (std::size_t i = 0; i < 12 && at + 4 <= size; ++i, at += 4) pointsQ.push_back({int16At(data + at), int16At(data + at + 2)});
  ConvexPolygon p, q;
  if (!toPolygon(hull(pointsP), scale, offset, &p) || !toPolygon(hull(pointsQ), scale, offset, &q)) return 0;

  const double areaP = polycrack::signedArea(p), areaQ = polycrack::signedArea(q);
  const double smaller = std::min(areaP, areaQ);
  // Rounding of the coordinates: a few ulps of the largest coordinate times the perimeter.
  const double extent = 17.0 * scale;  // offset up to 16 scales, points within one
  const double rounding = 64.0 * 2.2e-16 * extent * extent;
  polycrack::ContactGeometry g;
  const bool hit = polycrack::intersectConvex(p, q, &g);
  const double area = hit ? g.area : 0.0;
  if (!std::isfinite(area) || area < 0.0) std::abort();
  if (area > smaller * (1.0 + 1e-9) + rounding) std::abort();
  if (hit) {
    if (!std::isfinite(g.normal.x) || !std::isfinite(g.normal.y) || !std::isfinite(g.point.x) ||
        !std::isfinite(g.point.y)) {
      std::abort();
    }
    if (std::abs(std::hypot(g.normal.x, g.normal.y) - 1.0) > 1e-9) std::abort();
  }
  const double alone = polycrack::overlapArea(p, q);
  if (!(alone >= 0.0) || std::abs(alone - area) > 1e-9 * smaller + rounding) std::abort();
  polycrack::ContactGeometry h;
  const double swapped = polycrack::intersectConvex(q, p, &h) ? h.area : 0.0;
  if (!(swapped >= 0.0) || std::abs(swapped - area) > 1e-9 * smaller + rounding) std::abort();
  polycrack::CrossingEdges e;
  if (polycrack::findCrossingEdges(p, q, &e)) {
    polycrack::ContactGeometry c;
    const polycrack::ChainOutcome outcome = polycrack::overlapFromCrossings(p, q, e, &c);
    // NotTheCrossings (a degenerate placement, e.g. shared vertices, that the checks refuse) leaves
    // the pair to the clip, as the narrow phase does; otherwise the chain's area is the clip's.
    if (outcome == polycrack::ChainOutcome::NotTheCrossings) return 0;
    const double chain = outcome == polycrack::ChainOutcome::Overlap ? c.area : 0.0;
    if (!std::isfinite(chain) || std::abs(chain - area) > 1e-9 * smaller + rounding) std::abort();
    if (outcome == polycrack::ChainOutcome::Overlap &&
        (!std::isfinite(c.point.x) || !std::isfinite(c.point.y) || std::abs(std::hypot(c.normal.x, c.normal.y) - 1.0) > 1e-9)) {
      std::abort();
    }
    // Shifted indices are not the crossing edges.
    for (int k = 1; k < 4; ++k) {
      polycrack::CrossingEdges wrong = e;
      wrong.enterP = static_cast<std::uint8_t>((e.enterP + k) % p.count);
      polycrack::ContactGeometry w;
      if (polycrack::overlapFromCrossings(p, q, wrong, &w) == polycrack::ChainOutcome::Overlap &&
          std::abs(w.area - chain) > 1e-9 * smaller + rounding) {
        std::abort();
      }
    }
  }
  return 0;
}

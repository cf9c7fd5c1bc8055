#include "polycrack/specimen/aggregates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "polycrack/core/rng.hpp"
#include "polycrack/geometry/convex_hull.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {
namespace {

// A drawing ends after this many draws in a row that would exceed the target area.
constexpr int kDiscardsToEnd = 100;

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return length(p - (a + t * ab));
}

// Least distance between the segments ab and cd: 0 when they cross, else the least of the four
// end point - segment distances.
double segmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a);
  const double o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
  if (((o1 < 0.0 && o2 > 0.0) || (o1 > 0.0 && o2 < 0.0)) && ((o3 < 0.0 && o4 > 0.0) || (o3 > 0.0 && o4 < 0.0))) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

double edgesDistance(const std::vector<Vec2>& p, const std::vector<Vec2>& q, bool qClosed) {
  double least = std::numeric_limits<double>::infinity();
  const std::size_t qEdges = qClosed ? q.size() : q.size() - 1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    for (std::size_t j = 0; j < qEdges; ++j) least = std::min(least, segmentDistance(a, b, q[j], q[(j + 1) % q.size()]));
  }
  return least;
}

// Whether an edge of the CCW convex `p` has every vertex of `q` strictly on its outer side.
bool separatedByEdgeOf(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], e = p[(i + 1) % p.size()] - a;
    bool allOutside = true;
    for (const Vec2& v : q) allOutside = allOutside && cross(e, v - a) < 0.0;
    if (allOutside) return true;
  }
  return false;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// D by inversion of the number distribution p(D) ~ D^(n-3) (aggregates.hpp).
double drawSieveSize(const MesostructureParameters& p, Rng& rng) {
  const double m = p.fullerExponent - 2.0;
  const double lo = std::pow(p.minSize, m), hi = std::pow(p.maxSize, m);
  return std::pow(lo + rng.uniform01() * (hi - lo), 1.0 / m);
}

// A random convex polygon of least width D about the origin (its centroid):
//   axis ratio e uniform in [1, elongation]; vertex count N = round(16 - 11 angularity);
//   vertex i at angle phi0 + 2 pi (i + j (u_i - 1/2)) / N, jitter j = 0.9 angularity (so the
//   angles keep their order), on the ellipse (e cos, sin) scaled by 1 + r (2 v_i - 1), radial
//   scatter r = 0.35 angularity; rotated by a uniform angle; the convex hull of these points,
//   scaled to the least width D. (After Wang, Kwan and Chan 1999, who draw angles and radii of
//   a polygon's vertices at random; the ellipse adds the elongation.)
std::vector<Vec2> drawShape(double sieveSize, const MesostructureParameters& p, Rng& rng) {
  const double axisRatio = 1.0 + (p.elongation - 1.0) * rng.uniform01();
  const double startAngle = 2.0 * std::numbers::pi * rng.uniform01();
  const double orientation = 2.0 * std::numbers::pi * rng.uniform01();
  const int count = static_cast<int>(std::lround(16.0 - 11.0 * p.angularity));
  const double jitter = 0.9 * p.angularity, radialScatter = 0.35 * p.angularity;
  const Vec2 axis{std::cos(orientation), std::sin(orientation)};
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) {
    const double angle = startAngle + 2.0 * std::numbers::pi * (i + jitter * (rng.uniform01() - 0.5)) / count;
    const double radius = 1.0 + radialScatter * (2.0 * rng.uniform01() - 1.0);
    const Vec2 local{radius * axisRatio * std::cos(angle), radius * std::sin(angle)};
    points.push_back(local.x * axis + local.y * perp(axis));
  }
  std::vector<Vec2> hull = convexHull(std::move(points));
  const double scale = sieveSize / leastWidth(hull);
  for (Vec2& v : hull) v = scale * v;
  const Vec2 c = centroid(hull.data(), static_cast<int>(hull.size()));
  for (Vec2& v : hull) v = v - c;
  return hull;
}

struct Drawn {
  std::vector<Vec2> shape;  // about its centroid [m]
  double sieveSize = 0.0;
  double area = 0.0;
  double radius = 0.0;      // bounding radius about the centroid [m]
};

// Placed aggregates by centroid in a uniform grid of cells of side h >= 2 R_max + g, so that
// every aggregate within R_i + R_j + g of a centroid lies in the 3 x 3 cells around it.
struct PlacedGrid {
  Vec2 origin{};
  double cell = 0.0;
  int columns = 1, rows = 1;
  std::vector<std::vector<std::uint32_t>> members;

  void cellOf(Vec2 x, int* column, int* row) const {
    *column = std::clamp(static_cast<int>((x.x - origin.x) / cell), 0, columns - 1);
    *row = std::clamp(static_cast<int>((x.y - origin.y) / cell), 0, rows - 1);
  }
};

}  // namespace

double fullerAreaPassing(double d, const MesostructureParameters& p) {
  if (d <= p.minSize) return 0.0;
  if (d >= p.maxSize) return 1.0;
  const double n = p.fullerExponent;
  return (std::pow(d, n) - std::pow(p.minSize, n)) / (std::pow(p.maxSize, n) - std::pow(p.minSize, n));
}

double leastWidth(const std::vector<Vec2>& poly) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i];
    const Vec2 u = normalized(poly[(i + 1) % poly.size()] - a);
    double widest = 0.0;
    for (const Vec2& v : poly) widest = std::max(widest, cross(u, v - a));
    least = std::min(least, widest);
  }
  return least;
}

double convexDistance(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  if (!separatedByEdgeOf(p, q) && !separatedByEdgeOf(q, p)) return 0.0;
  return edgesDistance(p, q, true);
}

double distanceToBoundary(const std::vector<Vec2>& poly, const std::vector<Vec2>& outline) {
  return edgesDistance(poly, outline, true);
}

std::vector<Aggregate> placeAggregates(const std::vector<Vec2>& outline, const MesostructureParameters& p) {
  std::vector<Aggregate> placed;
  if (!(p.areaFraction > 0.0)) return placed;
  const double outlineArea = signedArea(outline.data(), static_cast<int>(outline.size()));
  const double gap = p.minGap;
  Rng rng(p.seed);

  // 1. Sizes and shapes, while the summed area stays within the target.
  std::vector<Drawn> drawn;
  double remaining = p.areaFraction * outlineArea;
  for (int discards = 0; discards < kDiscardsToEnd;) {
    Drawn d;
    d.sieveSize = drawSieveSize(p, rng);
    d.shape = drawShape(d.sieveSize, p, rng);
    d.area = signedArea(d.shape.data(), static_cast<int>(d.shape.size()));
    if (d.area > remaining) {
      ++discards;
      continue;
    }
    discards = 0;
    remaining -= d.area;
    for (const Vec2& v : d.shape) d.radius = std::max(d.radius, length(v));
    drawn.push_back(std::move(d));
  }
  std::stable_sort(drawn.begin(), drawn.end(), [](const Drawn& a, const Drawn& b) { return a.area > b.area; });

  // 2. Take and place, largest first.
  Vec2 boxMin, boxMax;
  outlineBounds(outline, &boxMin, &boxMax);
  PlacedGrid grid;
  double largestRadius = 0.0;
  for (const Drawn& d : drawn) largestRadius = std::max(largestRadius, d.radius);
  grid.origin = boxMin;
  grid.cell = 2.0 * largestRadius + gap;
  grid.columns = std::max(1, static_cast<int>(std::ceil((boxMax.x - boxMin.x) / grid.cell)));
  grid.rows = std::max(1, static_cast<int>(std::ceil((boxMax.y - boxMin.y) / grid.cell)));
  grid.members.resize(static_cast<std::size_t>(grid.columns) * static_cast<std::size_t>(grid.rows));
  std::vector<Vec2> centres;
  std::vector<double> radii;
  std::vector<Vec2> candidate;
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const Drawn& d = drawn[k];
    bool found = false;
    Vec2 centre{};
    if (boxMax.x - boxMin.x > 2.0 * gap && boxMax.y - boxMin.y > 2.0 * gap) {
      for (int attempt = 0; attempt < kAggregatePlacingTries && !found; ++attempt) {
        // Inside the box shrunk by the gap: a centroid closer to the box than the gap cannot be
        // far enough from the outline.
        centre = {boxMin.x + gap + rng.uniform01() * (boxMax.x - boxMin.x - 2.0 * gap),
                  boxMin.y + gap + rng.uniform01() * (boxMax.y - boxMin.y - 2.0 * gap)};
        if (!outlineContains(outline, centre)) continue;
        candidate.resize(d.shape.size());
        for (std::size_t v = 0; v < d.shape.size(); ++v) candidate[v] = centre + d.shape[v];
        int column, row;
        grid.cellOf(centre, &column, &row);
        bool clear = true;
        for (int r = std::max(0, row - 1); r <= std::min(grid.rows - 1, row + 1) && clear; ++r) {
          for (int c = std::max(0, column - 1); c <= std::min(grid.columns - 1, column + 1) && clear; ++c) {
            for (std::uint32_t j : grid.members[static_cast<std::size_t>(r) * grid.columns + c]) {
              if (length(centres[j] - centre) >= radii[j] + d.radius + gap) continue;
              if (convexDistance(candidate, placed[j].vertices) < gap) {
                clear = false;
                break;
              }
            }
          }
        }
        found = clear && distanceToBoundary(candidate, outline) >= gap;
      }
    }
    if (!found) {
      throw SpecimenError("mesostructure.area_fraction: " + number(p.areaFraction) + " cannot be placed: aggregate " +
                          std::to_string(k + 1) + " of " + std::to_string(drawn.size()) + " (sieve size " +
                          number(d.sieveSize) + " m) found no place at least " + number(gap) + " m from the others and " +
                          "the outline in " + std::to_string(kAggregatePlacingTries) +
                          " tries (its packing limit falls with min_gap / min_size: about 0.6 at 0.1, 0.5 at 0.2, 0.35 " +
                          "at 0.5, docs/model.md); lower the fraction or mesostructure.min_gap, or widen [min_size, max_size]");
    }
    Aggregate aggregate;
    aggregate.vertices = candidate;
    aggregate.sieveSize = d.sieveSize;
    aggregate.area = signedArea(candidate.data(), static_cast<int>(candidate.size()));
    int column, row;
    grid.cellOf(centre, &column, &row);
    grid.members[static_cast<std::size_t>(row) * grid.columns + column].push_back(static_cast<std::uint32_t>(placed.size()));
    centres.push_back(centre);
    radii.push_back(d.radius);
    placed.push_back(std::move(aggregate));
  }
  return placed;
}

}  // namespace polycrack

#include "polycrack/specimen/bond_topology.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "polycrack/geometry/common_edge.hpp"
#include "polycrack/specimen/tolerances.hpp"

namespace polycrack {
namespace {

struct Box {
  Vec2 lo;
  Vec2 hi;
};

Box boundingBox(const ConvexPolygon& p, double margin) {
  Box b{p[0], p[0]};
  for (int i = 1; i < p.count; ++i) {
    b.lo = {std::min(b.lo.x, p[i].x), std::min(b.lo.y, p[i].y)};
    b.hi = {std::max(b.hi.x, p[i].x), std::max(b.hi.y, p[i].y)};
  }
  b.lo -= Vec2{margin, margin};
  b.hi += Vec2{margin, margin};
  return b;
}

bool overlaps(const Box& a, const Box& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y;
}

int gridIndex(double value, double origin, double cellSize, int count) {
  const double cell = std::floor((value - origin) / cellSize);
  if (!(cell > 0.0)) return 0;
  return cell >= count - 1 ? count - 1 : static_cast<int>(cell);
}

}  // namespace

std::vector<BondSite> findBondSites(const std::vector<ConvexPolygon>& particles, Vec2 boxMin, Vec2 boxMax,
                                    double cellSize) {
  const double lineTolerance = specimen_tolerance::kCollinearEdge * cellSize;
  const double minLength = specimen_tolerance::kBondEdge * cellSize;
  const int columns = std::max(1, static_cast<int>(std::ceil((boxMax.x - boxMin.x) / cellSize)));
  const int rows = std::max(1, static_cast<int>(std::ceil((boxMax.y - boxMin.y) / cellSize)));
  const std::size_t n = particles.size();

  // Bin the particles by bounding box (counting sort: offsets, then members in particle order).
  std::vector<Box> boxes(n);
  std::vector<std::uint32_t> start(static_cast<std::size_t>(columns) * rows + 1, 0);
  struct Span {
    int c0, c1, r0, r1;
  };
  std::vector<Span> spans(n);
  for (std::size_t i = 0; i < n; ++i) {
    boxes[i] = boundingBox(particles[i], lineTolerance);
    Span& s = spans[i];
    s = {gridIndex(boxes[i].lo.x, boxMin.x, cellSize, columns), gridIndex(boxes[i].hi.x, boxMin.x, cellSize, columns),
         gridIndex(boxes[i].lo.y, boxMin.y, cellSize, rows), gridIndex(boxes[i].hi.y, boxMin.y, cellSize, rows)};
    for (int r = s.r0; r <= s.r1; ++r) {
      for (int c = s.c0; c <= s.c1; ++c) ++start[static_cast<std::size_t>(r) * columns + c + 1];
    }
  }
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<std::uint32_t> members(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Span& s = spans[i];
    for (int r = s.r0; r <= s.r1; ++r) {
      for (int c = s.c0; c <= s.c1; ++c) members[fill[static_cast<std::size_t>(r) * columns + c]++] = static_cast<std::uint32_t>(i);
    }
  }

  // Test each candidate pair once: `seen[j] == i` marks j as already tested for particle i.
  std::vector<BondSite> bonds;
  std::vector<std::uint32_t> seen(n, UINT32_MAX);
  std::vector<BondSite> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    const Span& s = spans[i];
    for (int r = s.r0; r <= s.r1; ++r) {
      for (int c = s.c0; c <= s.c1; ++c) {
        const std::size_t cell = static_cast<std::size_t>(r) * columns + c;
        for (std::uint32_t k = start[cell]; k < start[cell + 1]; ++k) {
          const std::uint32_t j = members[k];
          if (j <= i || seen[j] == i || !overlaps(boxes[i], boxes[j])) continue;
          seen[j] = static_cast<std::uint32_t>(i);
          BondSite site;
          site.sharedEdgeLength = sharedEdgeLength(particles[i], particles[j], lineTolerance, &site.edgeMidpoint);
          if (site.sharedEdgeLength > minLength) {
            site.i = static_cast<std::uint32_t>(i);
            site.j = j;
            row.push_back(site);
          }
        }
      }
    }
    std::sort(row.begin(), row.end(), [](const BondSite& x, const BondSite& y) { return x.j < y.j; });
    bonds.insert(bonds.end(), row.begin(), row.end());
  }
  return bonds;
}

}  // namespace polycrack

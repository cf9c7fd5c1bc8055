#include "polycrack/analysis/crack_pattern_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <utility>

namespace polycrack {
namespace {

// d(A -> B) of meanFaceDistance, with B's midpoints sorted by x.
double directedMeanDistance(const std::vector<CrackFace>& from, const std::vector<Vec2>& sortedTo) {
  double weighted = 0.0, total = 0.0;
  for (const CrackFace& f : from) {
    const Vec2 m = f.midpoint();
    const auto at = std::lower_bound(sortedTo.begin(), sortedTo.end(), m.x, [](Vec2 p, double x) { return p.x < x; });
    double best2 = INFINITY;
    // Outwards from m.x in both directions, until the x gap alone exceeds the best distance.
    for (auto it = at; it != sortedTo.end() && (it->x - m.x) * (it->x - m.x) < best2; ++it) {
      best2 = std::min(best2, lengthSquared(*it - m));
    }
    for (auto it = at; it != sortedTo.begin();) {
      --it;
      if ((m.x - it->x) * (m.x - it->x) >= best2) break;
      best2 = std::min(best2, lengthSquared(*it - m));
    }
    const double l = f.length();
    weighted += l * std::sqrt(best2);
    total += l;
  }
  return total > 0.0 ? weighted / total : std::numeric_limits<double>::quiet_NaN();
}

std::vector<Vec2> sortedMidpoints(const std::vector<CrackFace>& faces) {
  std::vector<Vec2> m;
  m.reserve(faces.size());
  for (const CrackFace& f : faces) m.push_back(f.midpoint());
  std::sort(m.begin(), m.end(), [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
  return m;
}

using Cell = std::pair<std::int64_t, std::int64_t>;

std::vector<Cell> crackedCells(const std::vector<CrackFace>& faces, Vec2 origin, double cellSize) {
  std::vector<Cell> cells;
  for (const CrackFace& f : faces) {
    const int samples = 1 + static_cast<int>(std::ceil(4.0 * f.length() / cellSize));
    for (int k = 0; k <= samples; ++k) {
      const Vec2 p = f.start + (static_cast<double>(k) / samples) * (f.end - f.start);
      cells.emplace_back(static_cast<std::int64_t>(std::floor((p.x - origin.x) / cellSize)),
                         static_cast<std::int64_t>(std::floor((p.y - origin.y) / cellSize)));
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

}  // namespace

double meanFaceDistance(const std::vector<CrackFace>& a, const std::vector<CrackFace>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::quiet_NaN();
  return 0.5 * (directedMeanDistance(a, sortedMidpoints(b)) + directedMeanDistance(b, sortedMidpoints(a)));
}

double crackedCellOverlap(const std::vector<CrackFace>& a, const std::vector<CrackFace>& b, Vec2 origin, double cellSize) {
  const std::vector<Cell> ca = crackedCells(a, origin, cellSize), cb = crackedCells(b, origin, cellSize);
  if (ca.empty() && cb.empty()) return 1.0;
  std::vector<Cell> common;
  std::set_intersection(ca.begin(), ca.end(), cb.begin(), cb.end(), std::back_inserter(common));
  const double unionSize = static_cast<double>(ca.size() + cb.size() - common.size());
  return static_cast<double>(common.size()) / unionSize;
}

}  // namespace polycrack

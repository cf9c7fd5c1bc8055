#pragma once
// Synthetic crack faces for the crack-analysis tests: polylines of faces with known geometry,
// reference = current configuration, openings and birth as given.
#include <cstdint>
#include <vector>

#include "polycrack/analysis/crack_faces.hpp"

namespace polycrack::test {

// A face from a to b [m], broken at `step` (time = step * 1e-6 s, load = `load` [N]).
inline CrackFace syntheticFace(Vec2 a, Vec2 b, std::uint32_t bond, std::int64_t step, double load = 0.0,
                               double opening = 0.0) {
  CrackFace f;
  f.bond = bond;
  f.referenceStart = f.start = a;
  f.referenceEnd = f.end = b;
  f.referenceLength = length(b - a);
  f.opening = opening;
  f.birthStep = step;
  f.birthTime = 1e-6 * static_cast<double>(step);
  f.birthLoad = load;
  return f;
}

// `count` faces along the polyline through `points` (each segment one face), appended to `faces`
// with bonds firstBond, firstBond + 1, ... and birth steps firstStep, firstStep + 1, ...
inline void addPolyline(std::vector<CrackFace>* faces, const std::vector<Vec2>& points, std::uint32_t firstBond,
                        std::int64_t firstStep, double opening = 0.0) {
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    faces->push_back(syntheticFace(points[k], points[k + 1], firstBond + static_cast<std::uint32_t>(k),
                                   firstStep + static_cast<std::int64_t>(k), 0.0, opening));
  }
}

// The points a + k (b - a) / n, k = 0..n.
inline std::vector<Vec2> straightPoints(Vec2 a, Vec2 b, int n) {
  std::vector<Vec2> p;
  for (int k = 0; k <= n; ++k) p.push_back(a + (static_cast<double>(k) / n) * (b - a));
  return p;
}

}  // namespace polycrack::test

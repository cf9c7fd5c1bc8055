#include "polycrack/analysis/ensemble_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "polycrack/analysis/crack_pattern_distance.hpp"

namespace polycrack {

SampleStatistics sampleStatistics(std::span<const double> values) {
  SampleStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.standardDeviation = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  s.coefficientOfVariation = s.mean != 0.0 ? s.standardDeviation / std::abs(s.mean) : kNotAvailable;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

CrackScatter crackScatter(std::span<const std::vector<CrackFace>> patterns, std::span<const std::string> names,
                          double originX, double originY, double cellSize) {
  CrackScatter scatter;
  std::vector<double> distances, overlaps;
  for (std::size_t a = 0; a < patterns.size(); ++a) {
    for (std::size_t b = a + 1; b < patterns.size(); ++b) {
      CrackPairDistance pair{names[a], names[b], meanFaceDistance(patterns[a], patterns[b]),
                             crackedCellOverlap(patterns[a], patterns[b], {originX, originY}, cellSize)};
      if (std::isfinite(pair.distance)) distances.push_back(pair.distance);
      overlaps.push_back(pair.overlap);
      scatter.pairs.push_back(std::move(pair));
    }
  }
  scatter.distance = sampleStatistics(distances);
  scatter.overlap = sampleStatistics(overlaps);
  return scatter;
}

CrackProbabilityMap crackProbability(std::span<const std::vector<Vec2>> breakMidpoints, double x0, double y0,
                                     double width, double height, double cellSize) {
  CrackProbabilityMap map;
  map.x0 = x0;
  map.y0 = y0;
  map.cellSize = cellSize;
  map.nx = static_cast<std::size_t>(std::max(1.0, std::ceil(width / cellSize - 1e-9)));
  map.ny = static_cast<std::size_t>(std::max(1.0, std::ceil(height / cellSize - 1e-9)));
  map.runs = breakMidpoints.size();
  std::vector<std::size_t> hits(map.nx * map.ny, 0);
  const auto cellIndex = [&](double coordinate, double origin, std::size_t cells) {
    // clamped while a double: NaN (a coordinate read as nan) to cell 0, never cast
    const double i = std::floor((coordinate - origin) / cellSize);
    if (!(i > 0.0)) return std::size_t{0};
    return static_cast<std::size_t>(std::min(i, static_cast<double>(cells - 1)));
  };
  for (const std::vector<Vec2>& points : breakMidpoints) {
    std::set<std::size_t> cells;  // each run counts once per cell
    for (const Vec2 p : points) cells.insert(cellIndex(p.y, y0, map.ny) * map.nx + cellIndex(p.x, x0, map.nx));
    for (const std::size_t c : cells) ++hits[c];
  }
  map.fraction.resize(hits.size());
  for (std::size_t c = 0; c < hits.size(); ++c) {
    map.fraction[c] = map.runs > 0 ? static_cast<double>(hits[c]) / static_cast<double>(map.runs) : kNotAvailable;
  }
  return map;
}

}  // namespace polycrack

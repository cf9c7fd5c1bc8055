#include "polycrack/experiments/loading_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polycrack/analysis/linear_fit.hpp"
#include "polycrack/experiments/channels.hpp"

namespace polycrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The rows of a series that lie on one path segment: [first, end).
struct RowRange {
  std::size_t first = 0, end = 0;
  bool empty() const { return first >= end; }
};

RowRange segmentRows(const Series& series, std::size_t segmentChannel, std::size_t segment) {
  RowRange range;
  const std::size_t rows = series.rowCount();
  const double wanted = static_cast<double>(segment);
  while (range.first < rows && series.at(range.first, segmentChannel) != wanted) ++range.first;
  range.end = range.first;
  while (range.end < rows && series.at(range.end, segmentChannel) == wanted) ++range.end;
  return range;
}

// The line of load over travel through the rows of `range` whose load lies in [kFitLowFraction,
// kFitHighFraction] x `reference`; `rising`: only the rows before the first one above the window.
LinearFit branchFit(const Series& series, RowRange range, double reference, bool rising) {
  const std::size_t travel = series.channel(channel::kDisplacement), load = series.channel(channel::kLoad);
  std::vector<double> x, y;
  for (std::size_t r = range.first; r < range.end; ++r) {
    const double f = series.at(r, load);
    if (f > kFitHighFraction * reference) {
      if (rising) break;
      continue;
    }
    if (f >= kFitLowFraction * reference) {
      x.push_back(series.at(r, travel));
      y.push_back(f);
    }
  }
  if (x.size() < kFitMinimumRows) return {};
  return fitLine(x, y);
}

double slopeOf(const LinearFit& fit) { return fit.valid() ? fit.slope : kNaN; }

}  // namespace

PathVelocity pathVelocity(std::span<const double> path, std::size_t segment, double travel, double velocity,
                          double timeStep) {
  const double reach = velocity * timeStep;
  while (segment < path.size()) {
    const double gap = path[segment] - travel;
    if (std::abs(gap) > reach) return {gap > 0.0 ? velocity : -velocity, segment};
    if (gap != 0.0) return {gap / timeStep, segment + 1};
    ++segment;
  }
  return {velocity, segment};
}

double pathDirection(std::span<const double> path, std::size_t segment) {
  if (segment == 0 || segment >= path.size()) return 1.0;
  return path[segment] >= path[segment - 1] ? 1.0 : -1.0;
}

std::vector<PathCycle> pathCycles(const Series& series, std::span<const double> path,
                                  std::span<const EmissionEvent> events) {
  std::vector<PathCycle> cycles;
  if (!series.hasChannel(channel::kPathSegment)) return cycles;
  const std::size_t segmentChannel = series.channel(channel::kPathSegment);
  const std::size_t travel = series.channel(channel::kDisplacement), load = series.channel(channel::kLoad);
  for (std::size_t k = 1; k < path.size(); ++k) {
    if (pathDirection(path, k) > 0.0) continue;
    const RowRange rows = segmentRows(series, segmentChannel, k);
    if (rows.empty() || rows.first == 0) continue;
    PathCycle cycle;
    cycle.segment = k;
    // The turn: the last row before the unloading.
    const std::size_t turn = rows.first - 1;
    cycle.peakLoad = series.at(turn, load);
    cycle.previousMaxLoad = series.at(0, load);
    for (std::size_t r = 1; r <= turn; ++r)
      cycle.previousMaxLoad = std::max(cycle.previousMaxLoad, series.at(r, load));
    const LinearFit unloading = branchFit(series, rows, cycle.peakLoad, false);
    cycle.unloadingStiffness = slopeOf(unloading);
    cycle.residualDisplacement =
        unloading.valid() && unloading.slope != 0.0 ? -unloading.intercept / unloading.slope : kNaN;
    for (std::size_t r = rows.first; r < rows.end; ++r) {
      const double f0 = series.at(r - 1, load), f1 = series.at(r, load);
      if (f1 <= 0.0) {
        const double u0 = series.at(r - 1, travel), u1 = series.at(r, travel);
        cycle.residualDisplacement = f0 > 0.0 ? u0 + (u1 - u0) * f0 / (f0 - f1) : u1;
        break;
      }
    }
    cycle.reloadingStiffness = kNaN;
    cycle.emissionOnsetLoad = kNaN;
    cycle.felicityRatio = kNaN;
    for (std::size_t j = k + 1; j <= path.size(); ++j) {
      if (pathDirection(path, j) < 0.0) continue;
      const RowRange reloading = segmentRows(series, segmentChannel, j);
      cycle.reloadingStiffness = slopeOf(branchFit(series, reloading, cycle.peakLoad, true));
      if (!reloading.empty()) {
        const std::size_t time = series.channel(channel::kTime);
        const double start = series.at(reloading.first - 1, time), end = series.at(reloading.end - 1, time);
        for (const EmissionEvent& e : events) {
          if (e.time > end) break;
          if (e.time <= start) continue;
          cycle.emissionOnsetLoad = e.load;
          cycle.felicityRatio = e.load / cycle.previousMaxLoad;
          break;
        }
      }
      break;
    }
    cycles.push_back(cycle);
  }
  return cycles;
}

double virginStiffness(const Series& series, std::span<const double> path) {
  if (!series.hasChannel(channel::kPathSegment) || path.empty()) return kNaN;
  const RowRange rows = segmentRows(series, series.channel(channel::kPathSegment), 0);
  if (rows.empty()) return kNaN;
  return slopeOf(branchFit(series, rows, series.at(rows.end - 1, series.channel(channel::kLoad)), true));
}

}  // namespace polycrack

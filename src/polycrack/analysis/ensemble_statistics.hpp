#pragma once
// The statistics of an ensemble's realisations (docs/ensembles.md): sample statistics of a
// quantity, the scatter of the crack patterns between realisations and the crack-probability map.
// Pure functions of what the realisations recorded; reading their run directories is
// reports/ensemble_results, the tables of the realisations run/realisation_record.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "polycrack/analysis/crack_faces.hpp"
#include "polycrack/core/vec2.hpp"

namespace polycrack {

inline constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

// Sample statistics of `values`: mean, standard deviation with Bessel's correction (n - 1; 0 for
// one value), coefficient of variation std / |mean|, min, max; all NaN for no value.
//   mean = sum(x) / n;  std = sqrt(sum((x - mean)^2) / (n - 1))   (two passes, in order)
struct SampleStatistics {
  std::size_t count = 0;
  double mean = kNotAvailable;
  double standardDeviation = kNotAvailable;
  double coefficientOfVariation = kNotAvailable;
  double min = kNotAvailable;
  double max = kNotAvailable;
};
SampleStatistics sampleStatistics(std::span<const double> values);

// How the crack patterns of the completed realisations of one swept value scatter (the paper's
// first question; docs/ensembles.md "Crack scatter"): for every pair of them, the
// symmetric mean face distance [m] (analysis/crack_pattern_distance meanFaceDistance: from each
// face midpoint to the nearest of the other pattern, length-weighted, both ways averaged; NaN when
// a pattern has no face) and the overlap of their cracked cells (crackedCellOverlap: Jaccard index
// on the grid of the crack-probability map), from each run's crack faces at the end.
struct CrackPairDistance {
  std::string runA, runB;  // run names (directories under runs/), A before B in plan order
  double distance = kNotAvailable;  // [m]
  double overlap = kNotAvailable;   // [-], [0, 1]
};
struct CrackScatter {
  std::vector<CrackPairDistance> pairs;
  SampleStatistics distance;  // over the pairs with a finite distance
  SampleStatistics overlap;   // over every pair
};
// `patterns[r]` the crack faces of the run named `runNames[r]`, in plan order. The grid: square
// cells of `cellSize` [m] anchored at `origin` [m].
CrackScatter crackScatter(std::span<const std::vector<CrackFace>> patterns, std::span<const std::string> runNames,
                          double originX, double originY, double cellSize);

// The crack-probability map of a set of runs on a grid of square cells of `cellSize` [m] over the
// box [x0, x0 + width] x [y0, y0 + height]: fraction[iy * nx + ix] = (number of runs with a broken
// bar's midpoint in cell (ix, iy)) / runs. Points outside the box go to the nearest cell.
struct CrackProbabilityMap {
  double x0 = 0.0, y0 = 0.0, cellSize = 0.0;  // [m]
  std::size_t nx = 0, ny = 0;
  std::size_t runs = 0;
  std::vector<double> fraction;  // nx * ny, row-major in y
};
// `breakMidpoints[r]` the midpoints [m] of the bars run r broke.
CrackProbabilityMap crackProbability(std::span<const std::vector<Vec2>> breakMidpoints, double x0, double y0,
                                     double width, double height, double cellSize);

}  // namespace polycrack

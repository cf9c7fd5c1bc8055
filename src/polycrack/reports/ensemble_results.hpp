#pragma once
// The aggregates of an ensemble (`polycrack ensemble`, docs/ensembles.md), computed from the run
// directories of its realisations: realisations.csv (one row per realisation), statistics.csv
// (per swept value: mean, standard deviation, coefficient of variation, min, max) and
// crack_probability.csv (per swept value and cell of a grid over the specimen: the fraction of the
// completed realisations with at least one broken bar in the cell at the end of the run).
// Pure functions of the files; nothing here knows about MPI.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace polycrack {

inline constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

// One realisation: a seed and (with a sweep) one value of the swept key, its own run directory.
struct RealisationRecord {
  std::int64_t seed = 0;
  std::string sweepValue;  // the value's text as given on the command line; empty without a sweep
  std::string runName;     // directory under DIR/runs/
  int status = -1;         // exit status of the run (0 done, 1 output error, 2 bad input, 3 unstable, 130 interrupted)
  // From summary.json; NaN when the run wrote none (bad input).
  double particles = kNotAvailable;
  double peakLoad = kNotAvailable;        // [N]
  double peakStress = kNotAvailable;      // [Pa], positive in compression (channel stress_Pa)
  double strainAtPeak = kNotAvailable;    // [-], negative in compression
  double brokenBarsFinal = kNotAvailable;
};

// The run directory's name for a realisation: "<value>_seed<k>" (characters other than
// [A-Za-z0-9.+-] of the value replaced by '_'), or "seed<k>" without a sweep.
std::string realisationRunName(std::string_view sweepValue, std::int64_t seed);

// Reads DIR/summary.json into the record's numbers. Returns false (record unchanged) when there is
// no readable summary; *endReason gets its end_reason.
bool readRealisationSummary(const std::filesystem::path& runDir, RealisationRecord* record, std::string* endReason);

// realisations.csv: seed,[<sweep key>,]particles,peak_load_N,peak_stress_Pa,strain_at_peak,
// broken_bars_final,status,run. Numbers round-trip exact, "nan" where not available.
std::string realisationsCsv(std::span<const RealisationRecord> records, std::string_view sweepKey);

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
// on the grid of the crack-probability map), from each run's crack_faces.csv at the end.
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
// `runDirs` and `runNames` in plan order; a run without a readable crack_faces.csv (a run
// directory written without the crack analysis) is left out of every pair. The grid: square
// cells of `cellSize` [m] anchored at `origin` [m].
CrackScatter crackScatter(std::span<const std::filesystem::path> runDirs, std::span<const std::string> runNames,
                          double originX, double originY, double cellSize);
// crack_distances.csv: one row per pair: [<sweep key>,]run_a,run_b,crack_distance_m,crack_overlap.
std::string crackDistancesCsv(std::span<const CrackScatter> scatter, std::string_view sweepKey,
                              std::span<const std::string> sweepValues);

// statistics.csv, one row per swept value (in the order given; one row "" without a sweep), over
// the realisations with status 0: [<sweep key>,]realisations,failed,particles_mean, then for
// peak_stress_Pa, strain_at_peak, broken_bars_final each _mean,_std,_cv,_min,_max, then
// crack_pairs and crack_distance_m_mean,_std,_min,_max, crack_overlap_mean,_std,_min,_max from
// `scatter` (one per swept value, in the same order; NaN and 0 pairs where it is shorter).
std::string statisticsCsv(std::span<const RealisationRecord> records, std::string_view sweepKey,
                          std::span<const std::string> sweepValues, std::span<const CrackScatter> scatter = {});

// The crack-probability map of a set of runs on a grid of square cells of `cellSize` [m] over the
// box [x0, x0 + width] x [y0, y0 + height]: fraction[iy * nx + ix] = (number of runs whose
// breaks.csv has a bar with its midpoint in cell (ix, iy)) / runs. Points outside the box go to the
// nearest cell.
struct CrackProbabilityMap {
  double x0 = 0.0, y0 = 0.0, cellSize = 0.0;  // [m]
  std::size_t nx = 0, ny = 0;
  std::size_t runs = 0;
  std::vector<double> fraction;  // nx * ny, row-major in y
};
CrackProbabilityMap crackProbability(std::span<const std::filesystem::path> runDirs, double x0, double y0,
                                     double width, double height, double cellSize);

// crack_probability.csv rows: [<sweep key>,]ix,iy,x_m,y_m,runs,fraction (x_m, y_m the cell centre).
// `maps` holds one map per swept value, in the order of `sweepValues`.
std::string crackProbabilityCsv(std::span<const CrackProbabilityMap> maps, std::string_view sweepKey,
                                std::span<const std::string> sweepValues);

// Runs plot_ensemble.py DIR with /usr/bin/python3 (reports/plot_process: no shell); false with a
// warning on stderr that gives the script's own reason if it fails.
bool drawEnsemblePlots(const std::filesystem::path& dir);

}  // namespace polycrack

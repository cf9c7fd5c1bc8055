#pragma once
// The crack aggregates of an ensemble (`polycrack ensemble`, docs/ensembles.md), computed from the
// run directories of its realisations: the crack scatter (crack_distances.csv) and the
// crack-probability map (crack_probability.csv: per swept value and cell of a grid over the
// specimen, the fraction of the completed realisations with at least one broken bar in the cell at
// the end of the run), and the ensemble's plots. The statistics themselves are
// analysis/ensemble_statistics; realisations.csv and statistics.csv are run/realisation_record.
// Pure functions of the files; nothing here knows about MPI.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "polycrack/analysis/ensemble_statistics.hpp"

namespace polycrack {

// The crack scatter (analysis/ensemble_statistics crackScatter) of the runs in `runDirs`, from
// each run's crack_faces.csv at the end. `runDirs` and `runNames` in plan order; a run without a
// readable crack_faces.csv (a run directory written without the crack analysis) is left out of
// every pair. The grid: square cells of `cellSize` [m] anchored at `origin` [m].
CrackScatter crackScatter(std::span<const std::filesystem::path> runDirs, std::span<const std::string> runNames,
                          double originX, double originY, double cellSize);
// crack_distances.csv: one row per pair: [<sweep key>,]run_a,run_b,crack_distance_m,crack_overlap.
std::string crackDistancesCsv(std::span<const CrackScatter> scatter, std::string_view sweepKey,
                              std::span<const std::string> sweepValues);

// The crack-probability map (analysis/ensemble_statistics crackProbability) of the runs in
// `runDirs`, from the midpoints (x_m, y_m) in each run's breaks.csv.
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

#pragma once
// The output directory of a run and its tables (names are a contract, docs/reliability.md):
//   DIR/summary.json  DIR/series.csv  DIR/breaks.csv  DIR/cracks.csv  DIR/crack_faces.csv
//   DIR/config.toml  DIR/vtk/  DIR/pictures/
// Every file is written whole to a temporary name and renamed (formats/atomic_file).
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/reports/crack_report.hpp"

namespace polycrack {

// The output directory cannot be used (exists from another run without --force, or cannot be
// created). The message names the directory and what to do.
class OutputDirectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates `dir` (and vtk/, pictures/). A directory that already holds a run (summary.json,
// series.csv or vtk/) is refused unless `force`, in which case the old run files are removed.
void prepareOutputDirectory(const std::filesystem::path& dir, bool force);

// series.csv: one row per output interval, one column per channel of the test's series, in the
// series' order, headed by the channel names (the compression test's: experiments/lab_test.hpp,
// compressionChannels(); docs/config.md lists them).
void writeSeries(const std::filesystem::path& file, const Series& series);

// breaks.csv: every broken bar: time_s, x_m, y_m, angle_rad, load_N, then step, bond, strain,
// and, with a mesostructure (`bondPhasePair` not empty: BondArrays::phasePair), a last column
// phase_pair: 0 mortar-mortar, 1 interface, 2 aggregate-aggregate (specimen.hpp PhasePair).
void writeBreaks(const std::filesystem::path& file, const std::vector<BondBreak>& breaks,
                 std::span<const std::uint8_t> bondPhasePair = {});

// summary.json of a finished (or stopped) run, with the crack keys of `cracks` (addCrackSummary;
// the overload without it analyses the test's cracks itself).
struct RunFigures {
  double wallSeconds = 0.0;
  int threads = 1;
  double peakMemoryMib = 0.0;  // peak resident memory of this process [MiB] (getrusage ru_maxrss)
  std::string endReason;
  std::string message;  // instability or interruption message, empty otherwise
};
// The keys every test has, whatever its dimension (reports/run_directory.cpp makeRunSummary):
// the model's counts, the run's figures, `test`, `dimensions`, the peak (or, with no peak by the
// strain limit, the state at the end) read by channel name, the breaks, `end_reason`, `config`.
nlohmann::json makeRunSummary(const TestRun& test, const RunFigures& figures, const nlohmann::json& config);
// The plane test's: makeRunSummary's keys, then sub_particles, the acoustic emission, the cracks,
// the loading path's cycles and the experiment's own figures.
nlohmann::json makeSummary(const LabTest& test, const RunFigures& figures, const nlohmann::json& config,
                           std::size_t subParticles, const CrackAnalysis& cracks);
nlohmann::json makeSummary(const LabTest& test, const RunFigures& figures, const nlohmann::json& config,
                           std::size_t subParticles);
void writeJson(const std::filesystem::path& file, const nlohmann::json& json);

}  // namespace polycrack

#pragma once
// Reading a run directory's outputs in tests.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "polycrack/run/run_request.hpp"

namespace polycrack::testing {

inline nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// A config for `polycrack calibrate` that runs in seconds: 5 mm particles, a strain rate of
// 20 /s (the platen speed over the config's 0.1 m height), too fast to be quasi-static (calibrate
// warns; the values are not calibration values, only the same for the same input).
inline constexpr const char* kFastCalibrationConfig = R"(
[specimen]
particle_size = 0.005
seed = 2
[loading]
velocity = 2.0
)";

// DIR/summary.json without the figures of the process that ran it (wall time, speed, memory,
// thread count, also in the resolved config): what must be equal between runs of one config.
inline nlohmann::json summaryWithoutRunFigures(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"wall_s", "particle_steps_per_s", "peak_memory_mib", "threads"}) j.erase(key);
  j["config"]["run"].erase("threads");
  return j;
}

// A file's bytes, and its lines.
inline std::string readFileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::vector<std::string> readFileLines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The run of a config text into `out` through the run layer (runConfig, as `polycrack run`),
// without plots.
inline RunReport runConfigText(const char* name, const char* text, const std::filesystem::path& out, int threads,
                               std::vector<std::string> overrides = {}, RunHooks hooks = {}) {
  RunRequest request;
  request.config = name;
  request.configText = text;
  request.out = out;
  request.threads = threads;
  request.overrides = std::move(overrides);
  hooks.control.plots = false;
  return runConfig(request, hooks);
}

// Hooks that stop a run after its series row `row`, as SIGINT stops the command line: the stop
// flag raised, the run ends after that row with a checkpoint (one stopping run at a time).
inline RunHooks stopAfterRow(std::size_t row) {
  static volatile std::sig_atomic_t stop = 0;
  stop = 0;
  RunHooks hooks;
  hooks.control.stop = &stop;
  hooks.control.onRow = [row](const TestRun& test) {
    if (test.series().rowCount() == row) stop = 1;
  };
  return hooks;
}

// Resumes the interrupted run in `cut` on `threads` threads, without plots, to its end: it must end
// as done, and write the series.csv and breaks.csv of the uninterrupted run in `whole` byte for
// byte. The cut must have fallen after the first break of `whole` and before its last.
inline RunReport expectResumesAsTheWholeRun(const std::filesystem::path& cut, const std::filesystem::path& whole,
                                            int threads = 1) {
  const std::size_t cutBreaks = readFileLines(cut / "breaks.csv").size();
  EXPECT_GT(cutBreaks, 1u) << "the cut falls after the first breaks";
  EXPECT_LT(cutBreaks, readFileLines(whole / "breaks.csv").size()) << "and before the last";
  RunHooks quiet;
  quiet.control.plots = false;
  const RunReport resumed = resumeRun(cut, threads, quiet);
  EXPECT_EQ(resumed.status, kRunDone) << resumed.error;
  for (const char* file : {"series.csv", "breaks.csv"}) {
    EXPECT_EQ(readFileText(cut / file), readFileText(whole / file)) << file;
  }
  return resumed;
}

// A CSV of numbers with a header line (series.csv, breaks.csv), its columns by name.
struct CsvColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] != name) continue;
      std::vector<double> values;
      for (const auto& row : rows) values.push_back(row[k]);
      return values;
    }
    ADD_FAILURE() << "no column " << name;
    return std::vector<double>(rows.size(), 0.0);
  }
};

inline CsvColumns readCsvColumns(const std::filesystem::path& file) {
  std::ifstream in(file);
  CsvColumns t;
  std::string line;
  if (!std::getline(in, line)) return t;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.names.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<double> row;
    for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace polycrack::testing

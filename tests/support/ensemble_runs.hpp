#pragma once
// The tests of `polycrack ensemble` (regression/ensemble_test, regression/ensemble3d_slow_test):
// realisations.csv read as text cells, a realisation's run directory against a single run of the
// same seed, and mpirun (Debian's openmpi-bin) with the environment the ranks need.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/process.hpp"

namespace polycrack::testing {

// Rows of a CSV as text cells (realisations.csv holds a text column).
inline std::vector<std::vector<std::string>> readCells(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream text(readTextFile(file));
  for (std::string line; std::getline(text, line);) {
    std::vector<std::string> cells;
    std::stringstream cellStream(line);
    for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The summary without what depends on the machine (wall time, speed, thread count).
inline nlohmann::json reproducibleSummary(const std::filesystem::path& runDir) {
  nlohmann::json j = nlohmann::json::parse(readTextFile(runDir / "summary.json"));
  for (const char* key : {"wall_s", "particle_steps_per_s", "peak_memory_mib", "threads"}) j.erase(key);
  return j;
}

inline void expectSameRun(const std::filesystem::path& a, const std::filesystem::path& b) {
  EXPECT_EQ(reproducibleSummary(a), reproducibleSummary(b)) << a << " vs " << b;
  for (const char* file : {"series.csv", "breaks.csv", "config.toml"}) {
    EXPECT_EQ(readTextFile(a / file), readTextFile(b / file)) << file << ": " << a << " vs " << b;
  }
}

inline constexpr const char* kMpirun = "/usr/bin/mpirun";  // Debian's openmpi-bin
inline bool mpirunAvailable() { return std::filesystem::exists(kMpirun); }

// Root in CI; two ranks on a machine of fewer cores; OpenMPI's own leaks are no concern here.
// The environment reaches mpirun and, by -x, the ranks (this process read its own ASAN_OPTIONS
// at start-up already).
inline void setMpirunEnvironment() {
  for (const char* name : {"OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "OMPI_MCA_rmaps_base_oversubscribe"}) {
    ::setenv(name, "1", 1);
  }
  ::setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
}

}  // namespace polycrack::testing

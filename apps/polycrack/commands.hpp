#pragma once
// The subcommands of the polycrack command line.
#include <string>
#include <vector>

namespace polycrack {
struct SimulationParameters;
struct Specimen;
}  // namespace polycrack

namespace polycrack::app {

inline constexpr int kExitDone = 0;
inline constexpr int kExitFailure = 1;      // an output could not be written (disk full, permissions)
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitUnstable = 3;
inline constexpr int kExitInterrupted = 130;

struct RunOptions {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
  bool force = false;
  bool noPlots = false;  // skip the matplotlib plots (draw them later with /usr/bin/python3 plot_run.py DIR, from scripts/ or an install's share/polycrack/)
};

// Reads and validates the config (and generates the specimen unless `specimen` is null); prints
// the one-line error and returns false on bad input.
bool loadInput(const RunOptions& options, SimulationParameters* parameters, Specimen* specimen);
// Applies --threads (over run.threads) to OpenMP; returns the thread count used.
int applyThreads(SimulationParameters& parameters, int threadsOption);

int runCompressionTest(const RunOptions& options);
int generateSpecimenFiles(const RunOptions& options);
int checkConfig(const RunOptions& options);
// `polycrack resume DIR`: options.out is DIR; threads and quiet as for run.
int resumeCompressionTest(const RunOptions& options);
// `polycrack calibrate CONFIG`: the virtual laboratory tests (calibrate.cpp, docs/calibration.md).
int calibrateMaterial(const RunOptions& options);

}  // namespace polycrack::app

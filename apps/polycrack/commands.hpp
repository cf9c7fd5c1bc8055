#pragma once
// The subcommands of the polycrack command line.
#include <filesystem>
#include <string>
#include <vector>

#include "polycrack/run/run_status.hpp"

namespace polycrack {
struct RunHooks;
struct SimulationParameters;
struct Specimen;
}  // namespace polycrack

namespace polycrack::app {

// The exit status is the run's status (run/run_status.hpp), shared with the ensemble and Python.
inline constexpr int kExitDone = kRunDone;
inline constexpr int kExitFailure = kRunOutputError;
inline constexpr int kExitBadInput = kRunBadInput;
inline constexpr int kExitUnstable = kRunUnstable;
inline constexpr int kExitInterrupted = kRunInterrupted;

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
// Puts --threads into the parameters (over run.threads); returns the run's thread count.
int applyThreads(SimulationParameters& parameters, int threadsOption);

int runLabTest(const RunOptions& options);
// The hooks of a run into `dir` as `polycrack run --quiet` has them (an ensemble's realisation):
// the signal handlers (installed here) as the stop flag, `plots`, and on stderr the message of an
// unstable run.
RunHooks quietRunHooks(const std::filesystem::path& dir, bool plots);
int generateSpecimenFiles(const RunOptions& options);
int checkConfig(const RunOptions& options);
// `polycrack resume DIR`: options.out is DIR; threads and quiet as for run.
int resumeLabTest(const RunOptions& options);
// The options of `polycrack calibrate` that turn the measurement into a search for a target.
struct CalibrationTargetOptions {
  std::string targets;        // --target name=value,... (SI units); empty: none
  std::string concreteClass;  // --class C30/37; empty: none
  double tolerance = 0.05;    // --tolerance: relative miss allowed on every target [-]
  int maxEvaluations = 40;    // --max-evaluations
  int seeds = 3;              // --seeds: lattices per evaluation
  int testSize = 0;           // --test-size: the compression square's (cube's) side / a, the disc 1.5 times it;
                              // 0: the dimension's default (studies/calibration calibrationTestSizes: 20, 3D 8)
  bool search() const { return !targets.empty() || !concreteClass.empty(); }
};
// `polycrack calibrate CONFIG`: the virtual laboratory tests (calibrate.cpp, docs/calibration.md),
// or with a target or class the search for the micro parameters that meet it.
int calibrateMaterial(const RunOptions& options, const CalibrationTargetOptions& target);

}  // namespace polycrack::app

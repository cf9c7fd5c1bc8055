#pragma once
// The subcommands of the polycrack command line.
#include <string>
#include <vector>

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
  bool noPlots = false;  // skip the matplotlib plots (scripts/plot_run.py DIR draws them later)
};

int runCompressionTest(const RunOptions& options);
int generateSpecimenFiles(const RunOptions& options);
int checkConfig(const RunOptions& options);
// `polycrack resume DIR`: options.out is DIR; threads and quiet as for run.
int resumeCompressionTest(const RunOptions& options);

}  // namespace polycrack::app

#pragma once
// The subcommands of the polycrack command line.
#include <string>
#include <vector>

namespace polycrack::app {

inline constexpr int kExitDone = 0;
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
};

int runCompressionTest(const RunOptions& options);
int generateSpecimenFiles(const RunOptions& options);
int checkConfig(const RunOptions& options);

}  // namespace polycrack::app

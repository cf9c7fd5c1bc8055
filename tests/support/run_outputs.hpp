#pragma once
// Reading a run directory's outputs in tests.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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

}  // namespace polycrack::testing

#pragma once
// Reading a run directory's outputs in tests.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace polycrack::testing {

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

#pragma once
// Reading and writing the simulation config (TOML, docs/config.md). Table-driven over
// configKeys() (config_keys.hpp). User input is validated here, completely, before anything runs:
// the caller writes nothing before loadConfig returns.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/model/parameters.hpp"

namespace polycrack {

// Bad user input (config file or --set). what() is one line that names the file (or the --set
// argument), the key, the bad value, the unit and what is allowed, e.g.
//   "cube.toml:3: specimen.width = -0.1 m: must be > 0"
//   "cube.toml:3: unknown key 'specimen.widht' (did you mean 'specimen.width'?)"
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads `file`, applies `overrides` ("section.key=value" from --set, later ones win, all win over
// the file), fills in defaults and validates every key and the rules between keys. The value of an
// override is a TOML value (7, 0.1, [0, -9.81], "beam"); a bare word (beam) is taken as a string.
// An empty file (no keys and no sections) is an error; a file with an empty section such as
// "[specimen]" gives all defaults. With an outline, specimen.width and specimen.height are set to
// the outline's bounding box (given explicitly, they must equal it). Throws ConfigError.
SimulationParameters loadConfig(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// The same from TOML text; `sourceName` stands for the file in messages.
SimulationParameters parseConfig(std::string_view tomlText, std::string_view sourceName,
                                 const std::vector<std::string>& overrides);

// Every parameter, one per line, "section.key = value unit  # meaning" (for `polycrack check`).
std::string describeParameters(const SimulationParameters& parameters);

// The parameters as {"specimen": {"width": 0.1, ...}, ...}, keys as in TOML (summary.json). An
// empty outline (the width x height rectangle) is left out.
nlohmann::json parametersToJson(const SimulationParameters& parameters);

// The parameters as a TOML config that loadConfig reads back to the same values (run directories,
// resume). An empty outline is left out.
std::string parametersToToml(const SimulationParameters& parameters);

}  // namespace polycrack

// The resolved parameters as text: `polycrack check`, summary.json, and a TOML config that reads
// back to the same values (config.hpp). Table-driven over configKeys().
#include <algorithm>
#include <type_traits>

#include "polycrack/config/config.hpp"
#include "polycrack/config/config_keys.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

nlohmann::json pointJson(Vec2 v) { return nlohmann::json::array({v.x, v.y}); }

// The outline is written only when one was given (empty = the width x height rectangle), and
// so is the loading path (empty = none).
// A key is written when it applies to the test and the dimension (a key of another test or
// dimension would be refused on reading) and, for the outline and the path, when one was given.
bool written(const ConfigKey& key, const SimulationParameters& p) {
  if (!key.appliesTo(p)) return false;
  const ConfigField field = readField(key, p);
  if (const auto* outline = std::get_if<std::vector<Vec2>*>(&field)) return !(*outline)->empty();
  if (const auto* list = std::get_if<std::vector<double>*>(&field)) return !(*list)->empty();
  return true;
}

// Long outlines are shortened for the terminal: the first vertices and the count.
std::string describedValue(const ConfigKey& key, const SimulationParameters& p) {
  const ConfigField field = readField(key, p);
  const auto* outlineField = std::get_if<std::vector<Vec2>*>(&field);
  if (outlineField == nullptr) return formatKeyValue(key, p);
  SimulationParameters shown = p;
  if (shown.specimen.outline.empty())
    shown.specimen.outline = rectangleOutline(p.specimen.width, p.specimen.height);
  constexpr std::size_t kShown = 8;
  const std::size_t count = shown.specimen.outline.size();
  if (count <= kShown) return formatKeyValue(key, shown);
  shown.specimen.outline.resize(kShown);
  std::string text = formatKeyValue(key, shown);
  text.pop_back();
  return text + ", ... (" + std::to_string(count) + " vertices)]";
}

}  // namespace

std::string describeParameters(const SimulationParameters& parameters) {
  std::vector<std::string> settings;
  std::size_t width = 0;
  for (const ConfigKey& key : configKeys()) {
    if (!key.appliesTo(parameters)) continue;
    std::string line = std::string(key.name) + " = " + describedValue(key, parameters);
    if (key.unit != "-") line.append(" ").append(key.unit);
    width = std::max(width, std::min<std::size_t>(line.size(), 48));
    settings.push_back(std::move(line));
  }
  std::string out;
  std::size_t k = 0;
  for (const ConfigKey& key : configKeys()) {
    if (!key.appliesTo(parameters)) continue;
    const std::string& line = settings[k++];
    out += line + std::string(width > line.size() ? width - line.size() : 0, ' ') + "  # " +
           std::string(key.meaning);
    if (key.name == "specimen.outline" && parameters.specimen.outline.empty())
      out += " (none given: the width x height rectangle)";
    out += '\n';
  }
  return out;
}

nlohmann::json parametersToJson(const SimulationParameters& parameters) {
  nlohmann::json json = nlohmann::json::object();
  for (const ConfigKey& key : configKeys()) {
    if (!written(key, parameters)) continue;
    nlohmann::json& slot = json[std::string(key.section())][std::string(key.leaf())];
    std::visit(Overloaded{
                   [&](const double* v) { slot = *v; },
                   [&](const std::int64_t* v) { slot = *v; },
                   [&](const std::uint64_t* v) { slot = *v; },
                   [&](const int* v) { slot = *v; },
                   [&]<class Enum>(const Enum* v) requires std::is_enum_v<Enum> { slot = std::string(valueName(*v)); },
                   [&](const Vec2* v) { slot = pointJson(*v); },
                   [&](const std::vector<Vec2>* v) {
                     slot = nlohmann::json::array();
                     for (Vec2 point : *v) slot.push_back(pointJson(point));
                   },
                   [&](const std::vector<double>* v) { slot = *v; },
               },
               readField(key, parameters));
  }
  return json;
}

std::string parametersToToml(const SimulationParameters& parameters) {
  std::string out = "# polycrack config: every parameter as resolved (docs/config.md)\n";
  std::string_view section;
  for (const ConfigKey& key : configKeys()) {
    if (key.section() != section) {
      section = key.section();
      out += "\n[" + std::string(section) + "]\n";
    }
    if (!written(key, parameters)) continue;
    out += std::string(key.leaf()) + " = " + formatKeyValue(key, parameters) + "\n";
  }
  return out;
}

}  // namespace polycrack

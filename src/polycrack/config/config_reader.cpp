// loadConfig / parseConfig: TOML text -> validated SimulationParameters (config.hpp).
//
// Order of the checks, so that the first error a user sees is the first one in the file:
//   1. the file: exists, readable, a text file (no NUL byte), at most 4 MiB, not empty;
//   2. TOML syntax (line:column from toml++), then the syntax of each --set;
//   3. every key of the file in file order: known (else the nearest key), type, finite, range;
//      keys that a --set overrides are skipped;
//   4. every --set in command-line order, the same checks;
//   5. the rules between keys (outline, particle size against the specimen, RVE radius).
#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <type_traits>

#include "polycrack/core/vec3.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/config/config_keys.hpp"
#include "polycrack/config/nearest_name.hpp"
#include "polycrack/formats/number_format.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {
namespace {

constexpr std::size_t kMaxConfigBytes = 4u << 20;
// Floats with an integral value are accepted for integer keys up to 2^53 (exact in a double).
constexpr double kMaxExactInteger = 9007199254740992.0;

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

[[noreturn]] void fail(const std::string& message) { throw ConfigError(message); }

// One line, at most `limit` characters, control characters shown as '?'.
std::string shorten(std::string_view text, std::size_t limit = 60) {
  std::string out;
  for (char c : text.substr(0, limit)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  if (text.size() > limit) out += "...";
  return out;
}

std::string quotedText(std::string_view text) { return std::string("\"") + shorten(text, 40) + "\""; }

// One-line TOML-like text of a value, for messages.
std::string nodeText(const toml::node& node, int depth = 0) {
  if (const auto* s = node.as_string()) return quotedText(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return formatTomlFloat(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    if (depth > 3) return "[...]";
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (text.size() > 60) return text + "...]";
      text += (i ? ", " : "") + nodeText(*a->get(i), depth + 1);
    }
    return text + "]";
  }
  if (node.is_table()) return "{...}";
  std::string text;  // dates and times
  if (const auto* d = node.as_date())
    text = std::to_string(d->get().year) + "-" + std::to_string(d->get().month) + "-" +
           std::to_string(d->get().day);
  return text.empty() ? std::string("a date/time") : text;
}

std::string typeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return node.as_array()->empty() ? "an empty array" : "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

std::string unitSuffix(const ConfigKey& key) {
  std::string suffix;
  if (key.unit != "-") suffix.append(" ").append(key.unit);
  return suffix;
}

// "<origin>: <key> = <value> <unit>: <allowed>"
// `note` follows the unit, e.g. " (default)".
[[noreturn]] void failValue(const std::string& origin, const ConfigKey& key, const std::string& valueText,
                            const std::string& allowed, const std::string& note = "") {
  fail(origin + ": " + std::string(key.name) + " = " + valueText + unitSuffix(key) + note + ": " + allowed);
}

[[noreturn]] void failType(const std::string& origin, const ConfigKey& key, const toml::node& node) {
  std::string got = typeName(node);
  if (!node.is_table() && !(node.is_array() && node.as_array()->empty())) got += " " + nodeText(node);
  fail(origin + ": " + std::string(key.name) + ": expected " + expectedText(key) + ", got " + got);
}

std::string suggestKey(std::string_view name) {
  name = name.substr(0, 200);
  std::vector<std::string_view> names, leaves;
  for (const ConfigKey& key : configKeys()) {
    names.push_back(key.name);
    leaves.push_back(key.leaf());
  }
  std::string_view best = nearestName(name, names);
  if (best.empty()) {  // right key in the wrong section ("material.seed", or "width" at the top)
    const std::size_t dot = name.rfind('.');
    const std::string_view leaf = dot == std::string_view::npos ? name : name.substr(dot + 1);
    const std::string_view nearestLeaf = nearestName(leaf, leaves);
    for (std::size_t k = 0; k < leaves.size() && !nearestLeaf.empty(); ++k) {
      if (leaves[k] == nearestLeaf) {
        best = names[k];
        break;
      }
    }
  }
  if (best.empty())
    return " (no similar key; every key is listed in docs/config.md and by `polycrack check`)";
  return " (did you mean '" + std::string(best) + "'?)";
}

std::string suggestSection(std::string_view section) {
  const std::vector<std::string_view> sections = configSections();
  const std::string_view best = nearestName(section.substr(0, 200), sections);
  if (!best.empty()) return " (did you mean [" + std::string(best) + "]?)";
  std::string all;
  for (std::string_view s : sections) all += (all.empty() ? "[" : ", [") + std::string(s) + "]";
  return " (the sections are " + all + ")";
}

// --- one value --------------------------------------------------------------------------------

std::optional<double> numberOf(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

// Empty when `value` is allowed by `range`, else what is allowed ("must be > 0").
std::string rangeViolation(const ConfigRange& range, double value) {
  if (!std::isfinite(value)) return "must be a finite number";
  if (value < range.lower || (value == range.lower && !range.lowerIncluded)) {
    return std::string(range.lowerIncluded ? "must be >= " : "must be > ") + formatBound(range.lower);
  }
  if (value > range.upper || (value == range.upper && !range.upperIncluded)) {
    return std::string(range.upperIncluded ? "must be <= " : "must be < ") + formatBound(range.upper);
  }
  return {};
}

double readNumber(const ConfigKey& key, const toml::node& node, const std::string& origin) {
  const std::optional<double> value = numberOf(node);
  if (!value) failType(origin, key, node);
  if (std::string problem = rangeViolation(key.range, *value); !problem.empty())
    failValue(origin, key, nodeText(node), problem);
  return *value;
}

std::int64_t readInteger(const ConfigKey& key, const toml::node& node, const std::string& origin) {
  std::int64_t value = 0;
  if (const auto* i = node.as_integer()) {
    value = i->get();
  } else if (const auto* f = node.as_floating_point()) {
    const double x = f->get();
    if (!std::isfinite(x)) failValue(origin, key, nodeText(node), "must be a finite integer");
    if (x != std::floor(x)) {
      fail(origin + ": " + std::string(key.name) + ": expected " + expectedText(key) + ", got a float " +
           nodeText(node));
    }
    if (std::abs(x) > kMaxExactInteger) {
      failValue(
          origin, key, nodeText(node),
          "too large for an integer written as a float (at most 2^53); write the digits, e.g. 1_000_000");
    }
    value = static_cast<std::int64_t>(x);
  } else {
    failType(origin, key, node);
  }
  // Compare as doubles: exact for the bounds used (0, 1, 1024, infinity).
  if (std::string problem = rangeViolation(key.range, static_cast<double>(value)); !problem.empty()) {
    failValue(origin, key, nodeText(node), problem);
  }
  return value;
}

// An array [x, y]. `what` describes it for the type error; `label` names it in range errors
// ("world.gravity", "specimen.outline: vertex 3"), `part` names x and y ("each component").
Vec2 readPoint(const ConfigKey& key, const toml::node& node, const std::string& origin,
               const std::string& what, const std::string& label, const char* part) {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->size() != 2 || !numberOf(*array->get(0)) || !numberOf(*array->get(1))) {
    fail(origin + ": " + std::string(key.name) + ": expected " + what + ", got " + typeName(node) +
         (node.is_table() ? "" : " " + nodeText(node)));
  }
  const Vec2 point{*numberOf(*array->get(0)), *numberOf(*array->get(1))};
  for (double component : {point.x, point.y}) {
    if (std::string problem = rangeViolation(key.range, component); !problem.empty()) {
      fail(origin + ": " + label + " = " + nodeText(node) + unitSuffix(key) + ": " + part + " " + problem);
    }
  }
  return point;
}

void readValue(const ConfigKey& key, const toml::node& node, const std::string& origin,
               SimulationParameters& p) {
  std::visit(
      Overloaded{
          [&](double* field) { *field = readNumber(key, node, origin); },
          [&](std::int64_t* field) { *field = readInteger(key, node, origin); },
          [&](std::uint64_t* field) { *field = static_cast<std::uint64_t>(readInteger(key, node, origin)); },
          [&](int* field) { *field = static_cast<int>(readInteger(key, node, origin)); },
          [&]<class Enum>(Enum* field) requires std::is_enum_v<Enum> {
            const auto* text = node.as_string();
            if (text == nullptr) failType(origin, key, node);
            const std::string& name = text->get();
            for (const NamedValue<Enum>& named : namedValues(field)) {
              if (named.name == name) {
                *field = named.value;
                return;
              }
            }
            failValue(origin, key, quotedText(name), "must be one of " + rangeText(key));
          },
          [&](Vec2* field) {
            const std::string what = "an array [x, y] of two numbers (" + std::string(key.unit) + ")";
            *field = readPoint(key, node, origin, what, std::string(key.name), "each component");
          },
          [&](std::vector<Vec2>* field) {
            const toml::array* array = node.as_array();
            if (array == nullptr) failType(origin, key, node);
            if (array->size() < 3 || array->size() > kMaxOutlineVertices) {
              failValue(origin, key, nodeText(node),
                        "needs 3 to " + std::to_string(kMaxOutlineVertices) + " vertices [x, y], got " +
                            std::to_string(array->size()));
            }
            std::vector<Vec2> outline;
            outline.reserve(array->size());
            for (std::size_t i = 0; i < array->size(); ++i) {
              outline.push_back(readPoint(
                  key, *array->get(i), origin, "every vertex to be an array [x, y] of two numbers (m)",
                  std::string(key.name) + ": vertex " + std::to_string(i), "each coordinate"));
            }
            *field = std::move(outline);
          },
          [&](std::vector<double>* field) {
            const toml::array* array = node.as_array();
            if (array == nullptr) failType(origin, key, node);
            std::vector<double> values;
            values.reserve(array->size());
            for (std::size_t i = 0; i < array->size(); ++i) {
              const toml::node& item = *array->get(i);
              const std::optional<double> value = numberOf(item);
              if (!value) {
                fail(origin + ": " + std::string(key.name) + ": expected " + expectedText(key) + ", got " +
                     typeName(item) + (item.is_table() ? "" : " " + nodeText(item)) + " at index " +
                     std::to_string(i));
              }
              if (std::string problem = rangeViolation(key.range, *value); !problem.empty()) {
                fail(origin + ": " + std::string(key.name) + "[" + std::to_string(i) + "] = " + nodeText(item) +
                     unitSuffix(key) + ": " + problem);
              }
              values.push_back(*value);
            }
            *field = std::move(values);
          },
      },
      key.field(p));
}

// --- the file and the overrides --------------------------------------------------------------

std::string readFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code error;
  if (std::filesystem::is_directory(file, error))
    fail(name + ": is a directory, expected a TOML config file");
  std::FILE* stream = std::fopen(file.c_str(), "rb");
  if (stream == nullptr) fail(name + ": cannot open the config file: " + std::strerror(errno));
  std::string content;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, stream)) > 0) {
    content.append(buffer, got);
    if (content.size() > kMaxConfigBytes) {
      std::fclose(stream);
      fail(name + ": larger than 4 MiB, not a config file");
    }
  }
  const bool readError = std::ferror(stream) != 0;
  std::fclose(stream);
  if (readError) fail(name + ": cannot read the config file");
  return content;
}

struct Override {
  const ConfigKey* key = nullptr;
  const toml::node* value = nullptr;  // in `documents`
  std::string origin;                 // "--set specimen.seed=7"
};

std::string trim(std::string_view text) {
  const std::size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const std::size_t end = text.find_last_not_of(" \t");
  return std::string(text.substr(begin, end - begin + 1));
}

// Parses "section.key=value"; the value document is kept alive in `documents`.
Override parseOverride(const std::string& argument, std::vector<toml::table>& documents) {
  Override result;
  result.origin = "--set " + shorten(argument, 80);
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos)
    fail(result.origin + ": expected section.key=value, e.g. --set specimen.seed=7");
  const std::string name = trim(std::string_view(argument).substr(0, equals));
  const std::string text = trim(std::string_view(argument).substr(equals + 1));
  result.key = findConfigKey(name);
  if (result.key == nullptr) {
    if (name.find('.') == std::string::npos)
      fail(result.origin + ": expected section.key=value, got the key '" + shorten(name) + "'" +
           suggestKey(name));
    fail(result.origin + ": unknown key '" + shorten(name) + "'" + suggestKey(name));
  }
  if (text.empty())
    fail(result.origin + ": " + name + ": missing value, expected " + expectedText(*result.key));
  if (text.find_first_of("\r\n") != std::string::npos)
    fail(result.origin + ": the value must be on one line");
  toml::table document;
  try {
    document = toml::parse("value = " + text, result.origin);
  } catch (const toml::parse_error& error) {
    // A bare word is a string (--set bonds.model=beam); anything else that starts like a TOML
    // value (quote, bracket, brace) is reported as the syntax error it is.
    if (std::string_view("\"'[{").find(text.front()) != std::string_view::npos) {
      fail(result.origin + ": not a TOML value: " + std::string(error.description()));
    }
    document = toml::table{};
    document.insert("value", text);
  }
  if (document.size() != 1 || document.get("value") == nullptr)
    fail(result.origin + ": not a single TOML value");
  documents.push_back(std::move(document));
  result.value = documents.back().get("value");
  return result;
}

// One key = value of the file, or a problem at a position.
struct FileEntry {
  toml::source_position position;
  std::string name;  // "specimen.width"
  const toml::node* value = nullptr;
  std::string problem;  // non-empty: the error message (without the position)
};

std::vector<FileEntry> fileEntries(const toml::table& document) {
  std::vector<FileEntry> entries;
  const std::vector<std::string_view> sections = configSections();
  for (auto&& [sectionKey, sectionNode] : document) {
    const std::string section(sectionKey.str());
    const bool knownSection = std::find(sections.begin(), sections.end(), section) != sections.end();
    FileEntry entry{sectionKey.source().begin, section, &sectionNode, {}};
    if (!knownSection) {
      entry.problem = sectionNode.is_table()
                          ? "unknown section [" + shorten(section) + "]" + suggestSection(section)
                          : "unknown key '" + shorten(section) + "'" + suggestKey(section);
      entries.push_back(std::move(entry));
      continue;
    }
    const toml::table* table = sectionNode.as_table();
    if (table == nullptr) {
      entry.problem = section + ": expected a section [" + section + "], got " + typeName(sectionNode);
      entries.push_back(std::move(entry));
      continue;
    }
    for (auto&& [key, value] : *table) {
      FileEntry item{key.source().begin, section + "." + std::string(key.str()), &value, {}};
      if (findConfigKey(item.name) == nullptr)
        item.problem = "unknown key '" + shorten(item.name) + "'" + suggestKey(item.name);
      entries.push_back(std::move(item));
    }
  }
  std::stable_sort(entries.begin(), entries.end(), [](const FileEntry& a, const FileEntry& b) {
    return a.position.line != b.position.line ? a.position.line < b.position.line
                                              : a.position.column < b.position.column;
  });
  return entries;
}

// --- rules between keys ----------------------------------------------------------------------

struct Provenance {
  std::string source;                                // the file name, for defaults
  std::map<const ConfigKey*, std::string> originOf;  // keys that were given
  std::string origin(const ConfigKey* key) const {
    const auto it = originOf.find(key);
    return it == originOf.end() ? source : it->second;
  }
  // " (default)" after the value of a key that was not given.
  std::string defaultNote(const ConfigKey* key) const { return originOf.count(key) ? "" : " (default)"; }
  bool given(const ConfigKey* key) const { return originOf.count(key) != 0; }
};

const ConfigKey& keyNamed(std::string_view name) {
  const ConfigKey* key = findConfigKey(name);
  if (key == nullptr) std::abort();  // the rules below name keys of the table
  return *key;
}

// The confinement of the biaxial and triaxial tests: a constant pressure or proportional
// stresses, not both; the triaxial test's sigma_z / sigma_y is sigma_x / sigma_y unless given.
void checkConfinement(SimulationParameters& p, const Provenance& from) {
  const ConfigKey& ratioKey = keyNamed("loading.stress_ratio");
  const ConfigKey& ratioZKey = keyNamed("loading.stress_ratio_z");
  const ConfigKey& pressureKey = keyNamed("loading.lateral_pressure");
  LoadingParameters& l = p.loading;
  if (!from.given(&ratioZKey)) l.stressRatioZ = p.test.kind == TestKind::Triaxial ? l.stressRatio : 0.0;
  if ((l.stressRatio > 0.0 || l.stressRatioZ > 0.0) && l.lateralPressure > 0.0) {
    const ConfigKey& ratio = l.stressRatio > 0.0 ? ratioKey : ratioZKey;
    const ConfigKey& blamed = from.given(&pressureKey) ? pressureKey : ratio;
    failValue(from.origin(&blamed), blamed, shorten(formatKeyValue(blamed, p)),
              std::string(ratio.name) + " and loading.lateral_pressure are exclusive: give one of them",
              from.defaultNote(&blamed));
  }
}

// The bending beam of either dimension: the supports inside it, the notch between them and at
// least two particles of ligament above the notch; in 3D a notch at least one particle size wide
// (specimen3d/notch3d: a narrower slot holds almost no cell centroid, and the crack mouth gauge's
// two groups would be one column of cells).
void checkBendingBeam(const SimulationParameters& p, const Provenance& from) {
  auto failKey = [&](const ConfigKey& key, const std::string& allowed) {
    failValue(from.origin(&key), key, shorten(formatKeyValue(key, p)), allowed, from.defaultNote(&key));
  };
  const double a = p.specimen.particleSize;
  const double span = p.loading.span > 0.0 ? p.loading.span : 0.8 * p.specimen.width;
  if (!(p.loading.span <= p.specimen.width)) {
    failKey(keyNamed("loading.span"), "must be <= " + formatRoundTrip(p.specimen.width) + " m, the beam's length (specimen.width)");
  }
  if (!(p.specimen.notchDepth <= p.specimen.height - 2.0 * a)) {
    failKey(keyNamed("specimen.notch_depth"),
            "must be <= " + formatRoundTrip(p.specimen.height - 2.0 * a) +
                " m, the beam's depth less two particle sizes (a ligament the lattice resolves)");
  }
  if (!(p.specimen.notchWidth < span)) {
    failKey(keyNamed("specimen.notch_width"), "must be < " + formatRoundTrip(span) + " m, the span between the supports");
  }
  if (p.specimen.dimensions == 3 && p.specimen.notchWidth > 0.0 && p.specimen.notchWidth < a) {
    failKey(keyNamed("specimen.notch_width"), "must be >= " + formatRoundTrip(a) +
                          " m, the particle size, in 3D (the notch's slot removes the cells whose centroid lies in it)");
  }
}

// The 3D specimen: the box width x height x depth or the cylinder diameter x height; the keys of
// the other shape refused; the particle size against the smallest extent and the cell count.
void checkRules3D(SimulationParameters& p, const Provenance& from) {
  auto failKey = [&](const ConfigKey& key, const std::string& allowed) {
    failValue(from.origin(&key), key, shorten(formatKeyValue(key, p)), allowed, from.defaultNote(&key));
  };
  const TestKind kind = p.test.kind;
  const std::string shape(valueName(p.specimen.shape));
  // The Brazilian test's cylinder lies between its strips with its axis along z (specimen3d/outline
  // CylinderAxis::Z); specimen.height is its length.
  p.specimen.disc = kind == TestKind::Brazilian;
  if (kind == TestKind::Brazilian && p.specimen.shape != SpecimenShape::Cylinder) {
    failKey(keyNamed("specimen.shape"), "must be \"cylinder\" for test.kind = \"brazilian\" (its strips load the "
                                        "cylinder along its generatrix)");
  }
  if (kind == TestKind::Brazilian && !(p.loading.stripWidth < p.specimen.diameter)) {
    failKey(keyNamed("loading.strip_width"),
            "must be < " + formatRoundTrip(p.specimen.diameter) + " m, the cylinder's diameter");
  }
  if (kind == TestKind::Tension && !(p.loading.gripLength < 0.5 * p.specimen.height)) {
    failKey(keyNamed("loading.grip_length"),
            "must be < " + formatRoundTrip(0.5 * p.specimen.height) + " m, half the specimen height");
  }
  if ((kind == TestKind::Biaxial || kind == TestKind::Triaxial) && p.specimen.shape != SpecimenShape::Box) {
    failKey(keyNamed("specimen.shape"), "must be \"box\" for test.kind = \"" + std::string(testKindName(kind)) +
                                            "\" (its lateral platens press on the box's faces)");
  }
  if (kind == TestKind::Bending && p.specimen.shape != SpecimenShape::Box) {
    failKey(keyNamed("specimen.shape"), "must be \"box\" for test.kind = \"bending\" (the notched prism on its "
                                        "supports)");
  }
  for (const ConfigKey& key : configKeys()) {
    if (from.given(&key) && key.section() == "specimen" && !key.appliesToShape(p.specimen.shape)) {
      fail(from.origin(&key) + ": " + std::string(key.name) + " has no meaning for specimen.shape = \"" + shape +
           "\" (docs/config.md lists the keys of each shape)");
    }
  }
  for (const ConfigKey& key : configKeys()) {
    const bool kindKey = key.section() != "specimen" || key.bendingOnly();
    if (from.given(&key) && kindKey && !key.appliesTo(p.test.kind)) {
      fail(from.origin(&key) + ": " + std::string(key.name) + " does not apply to test.kind = \"" +
           std::string(testKindName(kind)) + "\" (docs/config.md lists the keys of each test)");
    }
  }
  checkConfinement(p, from);
  // What the 3D compression does not run yet (docs/config.md, "The dimension"): refused with one
  // line that names the key, by run and check alike.
  const auto notYet = [&](const char* name, bool refused, const char* what) {
    const ConfigKey& key = keyNamed(name);
    if (from.given(&key) && refused) {
      fail(from.origin(&key) + ": " + std::string(key.name) + " is not supported for specimen.dimensions = 3 yet (" +
           what + ")");
    }
  };
  // Its 3D default is off, so that the config.toml a 3D run writes runs again.
  if (!from.given(&keyNamed("run.mass_scaling"))) p.run.massScaling = 0.0;
  // The contact's dampers default to a tenth of the plane's rates in 3D (docs/model.md section 12,
  // "The time step in 3D"): a damper at the contact point acts on the particle's spin through its
  // lever arm, so its row in the bound is gamma (m_red / I) |s x t|^2 summed over the faces, up to
  // about 130 gamma on a cell of small inertia, and the plane's 1e5 / s would cap dt near
  // 2 / (130 gamma) whatever the cell size.
  if (!from.given(&keyNamed("material.normal_damping"))) p.material.normalDamping = kContactDamping3D;
  if (!from.given(&keyNamed("material.tangential_damping"))) p.material.tangentialDamping = kContactDamping3D;
  notYet("run.mass_scaling", p.run.massScaling > 0.0, "the 3D time step scales no mass: set 0 or leave it out");
  // The failure surface on the faces of either bond form (docs/model.md section 12).
  if (p.bonds.failure == BondFailure::Surface) {
    if (const std::optional<BondFailureParameterError> error = checkBondFailureParameters(p.bonds.surface)) {
      failKey(keyNamed("bonds." + error->name), error->allowed);
    }
  }
  // A strength scatter scales each bond's failure surface; the paper's rule in 3D has one set of
  // break limits for every bond.
  if (p.bonds.failure != BondFailure::Surface && p.specimen.mesostructure.strengthSpread > 0.0) {
    failKey(keyNamed("mesostructure.strength_spread"),
            "must be 0 under bonds.failure = \"paper\" for specimen.dimensions = 3 (the spread scales each bond's "
            "failure surface: set bonds.failure = \"surface\")");
  }
  const SpecimenParameters& s = p.specimen;
  const bool cylinder = s.shape == SpecimenShape::Cylinder;
  const Vec3 lying{s.diameter, s.diameter, s.height}, standing{s.diameter, s.height, s.diameter};
  const Vec3 box = !cylinder ? Vec3{s.width, s.height, s.depth} : (s.disc ? lying : standing);
  const double smallest = std::min({box.x, box.y, box.z});
  const double a = s.particleSize;
  const ConfigKey& sizeKey = keyNamed("specimen.particle_size");
  if (a > smallest) {
    failKey(sizeKey, "must be <= " + formatRoundTrip(smallest) + " m, the smallest extent of the specimen");
  }
  const double cells = std::ceil(box.x / a) * std::ceil(box.y / a) * std::ceil(box.z / a);
  if (cells > kMaxLatticeCells3D) {
    char text[160];
    std::snprintf(text, sizeof text, "gives %.3g lattice cells (particles), at most %.3g allowed in 3D: use >= %.3g m",
                  cells, kMaxLatticeCells3D, std::cbrt(box.x * box.y * box.z / kMaxLatticeCells3D) * 1.001);
    failKey(sizeKey, text);
  }
  if (kind == TestKind::Bending) checkBendingBeam(p, from);
}

void checkRules(SimulationParameters& p, const Provenance& from) {
  const ConfigKey& outlineKey = keyNamed("specimen.outline");
  const ConfigKey& widthKey = keyNamed("specimen.width");
  const ConfigKey& heightKey = keyNamed("specimen.height");
  const ConfigKey& sizeKey = keyNamed("specimen.particle_size");
  const ConfigKey& rveKey = keyNamed("analysis.rve_radius");
  // Fails with the current value of `key`, blaming where it came from.
  auto failKey = [&](const ConfigKey& key, const std::string& allowed) {
    failValue(from.origin(&key), key, shorten(formatKeyValue(key, p)), allowed, from.defaultNote(&key));
  };

  // Keys of the other dimension: an error that names the key and the dimension.
  const int dimensions = p.specimen.dimensions;
  for (const ConfigKey& key : configKeys()) {
    if (from.given(&key) && !key.appliesToDimensions(dimensions)) {
      fail(from.origin(&key) + ": " + std::string(key.name) + " has no meaning for specimen.dimensions = " +
           std::to_string(dimensions) + " (docs/config.md lists the keys of each dimension)");
    }
  }
  if (dimensions == 3) {
    checkRules3D(p, from);
    return;
  }

  // The tests of the 3D rig alone.
  if (p.test.kind == TestKind::Triaxial) {
    failKey(keyNamed("test.kind"), "needs specimen.dimensions = 3 (the true-triaxial rig presses the box's six faces; "
                                   "the plane model has the biaxial test)");
  }
  // Keys of another test: an error that names the key and the kind (in the order of the table).
  const std::string kind(testKindName(p.test.kind));
  for (const ConfigKey& key : configKeys()) {
    if (from.given(&key) && !key.appliesTo(p.test.kind)) {
      fail(from.origin(&key) + ": " + std::string(key.name) + " does not apply to test.kind = \"" + kind +
           "\" (docs/config.md lists the keys of each test)");
    }
  }
  // The Brazilian test's disc: its bounding box is D x D.
  p.specimen.disc = p.test.kind == TestKind::Brazilian;
  if (p.specimen.disc) p.specimen.width = p.specimen.height = p.specimen.diameter;

  // Outline: a simple polygon; it sets width and height to its bounding box.
  if (!p.specimen.outline.empty()) {
    const std::string problem = outlineProblem(p.specimen.outline);
    if (!problem.empty()) failKey(outlineKey, problem);
    Vec2 lo = p.specimen.outline.front(), hi = lo;
    for (const Vec2& v : p.specimen.outline) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    }
    const double boxSide[2] = {hi.x - lo.x, hi.y - lo.y};
    const ConfigKey* sideKey[2] = {&widthKey, &heightKey};
    double* side[2] = {&p.specimen.width, &p.specimen.height};
    for (int k = 0; k < 2; ++k) {
      if (std::string problem = rangeViolation(sideKey[k]->range, boxSide[k]); !problem.empty()) {
        failKey(outlineKey, std::string("its bounding box is ") + formatRoundTrip(boxSide[k]) + " m " +
                                (k == 0 ? "wide" : "high") + ", the " + std::string(sideKey[k]->leaf()) +
                                " " + problem);
      }
      const bool agrees = std::abs(*side[k] - boxSide[k]) <= 1e-9 * std::max(std::abs(*side[k]), boxSide[k]);
      if (from.given(sideKey[k]) && !agrees) {
        failKey(*sideKey[k], "must equal the " + std::string(k == 0 ? "width" : "height") +
                                 " of the bounding box of specimen.outline (" + formatRoundTrip(boxSide[k]) +
                                 " m), or be left out");
      }
      *side[k] = boxSide[k];
    }
  }

  // Particle size against the specimen, and the number of lattice cells it gives.
  const double smallerSide = std::min(p.specimen.width, p.specimen.height);
  const double a = p.specimen.particleSize;
  if (a > smallerSide) {
    failKey(sizeKey, "must be <= " + formatRoundTrip(smallerSide) + " m, the smaller side of the specimen");
  }
  const double cells = std::ceil(p.specimen.width / a) * std::ceil(p.specimen.height / a);
  if (cells > kMaxLatticeCells) {
    const double smallest = std::sqrt(p.specimen.width * p.specimen.height / kMaxLatticeCells);
    char text[160];
    std::snprintf(text, sizeof text,
                  "gives %.3g lattice cells (particles), at most %.3g allowed: use >= %.3g m", cells,
                  kMaxLatticeCells, smallest * 1.001);
    failKey(sizeKey, text);
  }

  // The tests' own lengths.
  if (p.test.kind == TestKind::Brazilian && !(p.loading.stripWidth < p.specimen.diameter)) {
    failKey(keyNamed("loading.strip_width"), "must be < " + formatRoundTrip(p.specimen.diameter) + " m, the disc's diameter");
  }
  if (p.test.kind == TestKind::Tension && !(p.loading.gripLength < 0.5 * p.specimen.height)) {
    failKey(keyNamed("loading.grip_length"),
            "must be < " + formatRoundTrip(0.5 * p.specimen.height) + " m, half the specimen height");
  }

  if (p.test.kind == TestKind::Bending) checkBendingBeam(p, from);

  // The tension test's grips glue their particles to the grip bodies (infinite mass, the grip's
  // velocity): a body force on a particle of no mass has no meaning, so it runs without gravity.
  if (p.test.kind == TestKind::Tension && (p.world.gravity.x != 0.0 || p.world.gravity.y != 0.0)) {
    failKey(keyNamed("world.gravity"),
            "must be [0, 0] for test.kind = \"tension\" (its grips glue the particles they hold to the grip bodies)");
  }

  // A loading path stays within the run's travel.
  for (std::size_t i = 0; i < p.loading.displacementPath.size(); ++i) {
    if (!(p.loading.displacementPath[i] <= p.run.maxDisplacement)) {
      failKey(keyNamed("loading.displacement_path"),
              "target " + std::to_string(i) + " (" + formatRoundTrip(p.loading.displacementPath[i]) +
                  " m) must be <= " + formatRoundTrip(p.run.maxDisplacement) + " m, run.max_displacement");
    }
  }

  checkConfinement(p, from);

  // The aggregates: D_min resolved by the lattice (a cell or more), D_min <= D_max.
  const MesostructureParameters& meso = p.specimen.mesostructure;
  if (meso.areaFraction > 0.0) {
    if (!(meso.minSize >= a)) {
      failKey(keyNamed("mesostructure.min_size"),
              "must be >= " + formatRoundTrip(a) + " m, the particle size (an aggregate must span a lattice cell)");
    }
    if (!(meso.maxSize >= meso.minSize)) {
      failKey(keyNamed("mesostructure.max_size"), "must be >= " + formatRoundTrip(meso.minSize) + " m, mesostructure.min_size");
    }
  }

  // The failure surface: a law of the beams' end rotations, on parameters its law accepts.
  if (p.bonds.failure == BondFailure::Surface) {
    if (p.bonds.model != BondModel::Beam) {
      failKey(keyNamed("bonds.failure"), "needs bonds.model = \"beam\" (the surface reads a beam's end rotations)");
    }
    if (const std::optional<BondFailureParameterError> error = checkBondFailureParameters(p.bonds.surface)) {
      failKey(keyNamed("bonds." + error->name), error->allowed);
    }
  }

  // A representative volume element must fit inside the specimen.
  if (p.analysis.rveRadius > 0.0 && !(p.analysis.rveRadius < 0.5 * smallerSide)) {
    failKey(rveKey,
            "must be < " + formatRoundTrip(0.5 * smallerSide) + " m, half the smaller side of the specimen");
  }
}

}  // namespace

SimulationParameters parseConfig(std::string_view tomlText, std::string_view sourceName,
                                 const std::vector<std::string>& overrides) {
  const std::string source(sourceName);
  if (const std::size_t nul = tomlText.find('\0'); nul != std::string_view::npos) {
    fail(source + ": not a text file (a zero byte at offset " + std::to_string(nul) +
         "), expected a TOML config");
  }
  toml::table document;
  try {
    document = toml::parse(tomlText, source);
  } catch (const toml::parse_error& error) {
    const toml::source_position at = error.source().begin;
    fail(source + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
         ": TOML syntax error: " + shorten(error.description(), 160));
  }
  if (document.empty()) {
    fail(source +
         ": the file has no settings; to run with every default, write a section header such as [specimen]");
  }

  std::vector<toml::table> overrideDocuments;
  overrideDocuments.reserve(overrides.size());
  std::vector<Override> parsedOverrides;
  for (const std::string& argument : overrides)
    parsedOverrides.push_back(parseOverride(argument, overrideDocuments));

  SimulationParameters parameters;
  Provenance provenance{source, {}};
  for (const FileEntry& entry : fileEntries(document)) {
    const std::string origin =
        entry.position.line ? source + ":" + std::to_string(entry.position.line) : source;
    if (!entry.problem.empty()) fail(origin + ": " + entry.problem);
    const ConfigKey* key = findConfigKey(entry.name);
    const bool overridden = std::any_of(parsedOverrides.begin(), parsedOverrides.end(),
                                        [&](const Override& o) { return o.key == key; });
    if (overridden) continue;
    readValue(*key, *entry.value, origin, parameters);
    provenance.originOf[key] = origin;
  }
  for (const Override& override : parsedOverrides) {
    readValue(*override.key, *override.value, override.origin, parameters);
    provenance.originOf[override.key] = override.origin;
  }
  checkRules(parameters, provenance);
  return parameters;
}

SimulationParameters loadConfig(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
  const std::string content = readFile(file);
  return parseConfig(content, file.string(), overrides);
}

}  // namespace polycrack

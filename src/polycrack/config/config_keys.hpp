#pragma once
// The table of config keys (docs/config.md): one descriptor per TOML key, used for reading,
// validation, `polycrack check`, the resolved config in summary.json, the documentation test and
// the nearest-key suggestion. The default of a key is the default of its SimulationParameters
// field (model/parameters.hpp), so the two cannot disagree.
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "polycrack/model/parameters.hpp"

namespace polycrack {

// The field of SimulationParameters a key reads and writes; its type fixes the TOML type:
// double* a number (integer or float), the integer types an integer, an enum (BondModel*,
// BeamTheory*, BondFailure*, TestKind*, StrengthDistribution*, SpecimenShape*) one of its names (kBondModelNames, ...), Vec2* an
// array [x, y], std::vector<Vec2>* an array of [x, y] arrays, std::vector<double>* an array of numbers.
using ConfigField = std::variant<double*, std::int64_t*, std::uint64_t*, int*, BondModel*, BondModel3D*, BeamTheory*, BondFailure*, TestKind*,
                                 StrengthDistribution*, SpecimenShape*, Vec2*, std::vector<Vec2>*,
                                 std::vector<double>*>;

// The test kinds a key applies to, as a bit set of TestKind (kindBit); a key given for another
// kind is an error that names the key and the kind.
using TestKindSet = std::uint8_t;
constexpr TestKindSet kindBit(TestKind kind) { return static_cast<TestKindSet>(1u << static_cast<unsigned>(kind)); }
inline constexpr TestKindSet kEveryKind = 0xff;

// The specimen dimensions (specimen.dimensions) a key has a meaning in, as a bit set; a key given
// in another dimension is an error that names the key and the dimension.
using DimensionSet = std::uint8_t;
inline constexpr DimensionSet kPlane = 1, kSpace = 2, kBothDimensions = kPlane | kSpace;
constexpr DimensionSet dimensionBit(int dimensions) { return dimensions == 3 ? kSpace : kPlane; }

// Allowed interval of a number, of an integer, or of each component of a vector or point.
struct ConfigRange {
  double lower = -std::numeric_limits<double>::infinity();
  bool lowerIncluded = true;
  double upper = std::numeric_limits<double>::infinity();  // infinity: no upper bound
  bool upperIncluded = true;
};

struct ConfigKey {
  std::string_view name;     // "section.key" as in TOML
  std::string_view unit;     // SI unit, "-" when dimensionless
  ConfigRange range;         // checked for every number of the value
  std::string_view rule;     // an extra rule that involves other keys ("" when none)
  std::string_view meaning;  // one line
  ConfigField (*field)(SimulationParameters&);
  TestKindSet kinds = kEveryKind;  // the tests the key applies to
  DimensionSet dimensions = kBothDimensions;  // the specimen dimensions it has a meaning in

  bool appliesTo(TestKind kind) const { return (kinds & kindBit(kind)) != 0; }
  bool appliesToDimensions(int specimenDimensions) const { return (dimensions & dimensionBit(specimenDimensions)) != 0; }
  // In 3D a [specimen] key applies to the outline's shape (width and depth to the box, diameter
  // to the cylinder) and not to a test kind (but for bendingOnly() keys).
  bool appliesToShape(SpecimenShape shape) const;
  // A [specimen] key of the bending beam alone (its notch): in 3D it applies to the bending test's
  // box, and to no other test.
  bool bendingOnly() const { return kinds == kindBit(TestKind::Bending); }
  // Applies to the dimension of `p`, and to its test kind or (3D [specimen] keys) its shape: the
  // keys written and described.
  bool appliesTo(const SimulationParameters& p) const;
  std::string_view section() const { return name.substr(0, name.find('.')); }
  std::string_view leaf() const { return name.substr(name.find('.') + 1); }
};

// Every key, grouped by section in the order of docs/config.md.
std::span<const ConfigKey> configKeys();
// The key named `name` ("specimen.width"), or nullptr.
const ConfigKey* findConfigKey(std::string_view name);
// The section names in table order ("specimen", "material", ...).
std::vector<std::string_view> configSections();

// What is allowed, as text: "> 0", "(0, 1]", ">= 0 (integer)", "\"bar\" | \"beam\" | \"none\"",
// followed by "; " and the rule when there is one.
std::string rangeText(const ConfigKey& key);
// A short name of the expected TOML type with the unit: "a number (m)", "an integer (-)".
std::string expectedText(const ConfigKey& key);

// The value of the key in `parameters`, as TOML text ("0.1", "2400.0", "\"bar\"", "[0.0, -9.81]",
// "[[0.0, 0.0], [0.1, 0.0], ...]"; an empty outline gives "[]").
std::string formatKeyValue(const ConfigKey& key, const SimulationParameters& parameters);
// The default of the key as documented: formatKeyValue of SimulationParameters{}, except the
// outline, whose default is "none" (the width x height rectangle).
std::string defaultText(const ConfigKey& key);
// The field of the key in a read-only parameter set (for getters).
ConfigField readField(const ConfigKey& key, const SimulationParameters& parameters);

// The values of an enumerated key as written in TOML, in the order rangeText lists them.
template <class Enum>
struct NamedValue {
  Enum value;
  std::string_view name;
};
inline constexpr NamedValue<BondModel> kBondModelNames[] = {
    {BondModel::Bar, "bar"}, {BondModel::Beam, "beam"}, {BondModel::None, "none"}};
inline constexpr NamedValue<BeamTheory> kBeamTheoryNames[] = {
    {BeamTheory::Timoshenko, "timoshenko"}, {BeamTheory::EulerBernoulli, "euler_bernoulli"}};
inline constexpr NamedValue<TestKind> kTestKindNames[] = {
    {TestKind::Compression, "compression"},
    {TestKind::Brazilian, "brazilian"},
    {TestKind::Bending, "bending"},
    {TestKind::Tension, "tension"},
    {TestKind::Biaxial, "biaxial"},
    {TestKind::Triaxial, "triaxial"}};
inline std::span<const NamedValue<BondModel>> namedValues(const BondModel*) { return kBondModelNames; }
inline constexpr NamedValue<BondModel3D> kBondModel3DNames[] = {{BondModel3D::RigidBodySpring, "rigid_body_spring"},
                                                                {BondModel3D::Timoshenko, "timoshenko"}};
inline std::span<const NamedValue<BondModel3D>> namedValues(const BondModel3D*) { return kBondModel3DNames; }
inline std::span<const NamedValue<TestKind>> namedValues(const TestKind*) { return kTestKindNames; }
inline std::span<const NamedValue<BeamTheory>> namedValues(const BeamTheory*) { return kBeamTheoryNames; }
inline constexpr NamedValue<BondFailure> kBondFailureNames[] = {
    {BondFailure::Paper, "paper"}, {BondFailure::Surface, "surface"}};
inline std::span<const NamedValue<BondFailure>> namedValues(const BondFailure*) { return kBondFailureNames; }
inline constexpr NamedValue<StrengthDistribution> kStrengthDistributionNames[] = {
    {StrengthDistribution::Weibull, "weibull"}, {StrengthDistribution::Gaussian, "gaussian"}};
inline std::span<const NamedValue<StrengthDistribution>> namedValues(const StrengthDistribution*) {
  return kStrengthDistributionNames;
}

inline constexpr NamedValue<SpecimenShape> kSpecimenShapeNames[] = {
    {SpecimenShape::Box, "box"}, {SpecimenShape::Cylinder, "cylinder"}};
inline std::span<const NamedValue<SpecimenShape>> namedValues(const SpecimenShape*) { return kSpecimenShapeNames; }

// The TOML name of an enum value ("beam", "timoshenko").
template <class Enum>
std::string_view valueName(Enum value) {
  for (const NamedValue<Enum>& named : namedValues(static_cast<const Enum*>(nullptr))) {
    if (named.value == value) return named.name;
  }
  return {};
}
inline std::string_view bondModelName(BondModel model) { return valueName(model); }
inline std::string_view testKindName(TestKind kind) { return valueName(kind); }

// A bound of a range as text: integers below 1e7 in full ("100000"), otherwise round-trip exact.
std::string formatBound(double bound);

// TOML float text of a double: round-trip exact, always with a '.' or an exponent ("2400.0").
std::string formatTomlFloat(double value);

// Outline limits checked by the reader.
inline constexpr std::size_t kMaxOutlineVertices = 10000;
// Upper limit on the lattice cells (bounding box / particle_size^2), i.e. on the particle count.
inline constexpr double kMaxLatticeCells = 1.0e7;
// The same in 3D (bounding box / particle_size^3): about 2 kB per cell (docs/model.md section 11).
inline constexpr double kMaxLatticeCells3D = 4.0e6;
// The 3D default of material.normal_damping and material.tangential_damping [1/s], a tenth of the
// plane's (docs/config.md, "The dimension").
inline constexpr double kContactDamping3D = 1.0e4;

}  // namespace polycrack

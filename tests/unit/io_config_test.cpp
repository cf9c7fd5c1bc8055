// Config reading (config/config): every key read, defaults, --set, validation messages, the text
// and JSON forms, and the documentation of every key in docs/config.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "polycrack/config/config.hpp"
#include "polycrack/config/config_keys.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test under the system temp dir, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("polycrack_io_config_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  fs::path write(const std::string& name, const std::string& content) const {
    const fs::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// All keys compared through their round-trip exact TOML text.
void expectSameParameters(const SimulationParameters& a, const SimulationParameters& b) {
  for (const ConfigKey& key : configKeys()) {
    EXPECT_EQ(formatKeyValue(key, a), formatKeyValue(key, b)) << key.name;
  }
}

std::string messageOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parseConfig(text, "cube.toml", overrides);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "(no error)";
}

// --- bad inputs ---------------------------------------------------------------------------------

struct BadInput {
  const char* name;
  std::string toml;
  std::vector<std::string> overrides;
  std::string expected;  // fragment of the message
};

std::vector<BadInput> badInputs() {
  using namespace std::string_literals;
  return {
      {"UnclosedHeader", "[specimen\nwidth = 0.1\n", {}, "cube.toml:1:"},
      {"MissingValue", "[specimen]\nwidth = \n", {}, "cube.toml:2:"},
      {"DuplicateKey", "[specimen]\nwidth = 0.1\nwidth = 0.2\n", {}, "TOML syntax error"},
      {"UnterminatedString", "[bonds]\nmodel = \"bar\n", {}, "TOML syntax error"},
      {"IntegerOverflow", "[specimen]\nseed = 99999999999999999999\n", {}, "cube.toml:2:"},
      {"StringForNumber",
       "[specimen]\nwidth = \"abc\"\n",
       {},
       "cube.toml:2: specimen.width: expected a number (m), got a string \"abc\""},
      {"BooleanForNumber",
       "[material]\ndensity = true\n",
       {},
       "material.density: expected a number (kg/m^3), got a boolean"},
      {"ArrayForNumber",
       "[specimen]\nheight = [0.1]\n",
       {},
       "specimen.height: expected a number (m), got an array"},
      {"DateForNumber",
       "[specimen]\nthickness = 1979-05-27\n",
       {},
       "specimen.thickness: expected a number (m), got a date"},
      {"TableForNumber",
       "[specimen]\nwidth = { x = 1 }\n",
       {},
       "specimen.width: expected a number (m), got a table"},
      {"NegativeWidth",
       "[specimen]\nwidth = -0.1\n",
       {},
       "cube.toml:2: specimen.width = -0.1 m: must be > 0"},
      {"LineNumber",
       "[specimen]\n\n# a comment\nheight = -1\n",
       {},
       "cube.toml:4: specimen.height = -1 m: must be > 0"},
      {"ZeroDensity", "[material]\ndensity = 0\n", {}, "material.density = 0 kg/m^3: must be > 0"},
      {"ZeroContactStiffness",
       "[material]\ncontact_stiffness = 0.0\n",
       {},
       "material.contact_stiffness = 0.0 Pa: must be > 0"},
      {"NegativeBondStiffness",
       "[bonds]\nstiffness = -3e10\n",
       {},
       "bonds.stiffness = -3e+10 Pa: must be > 0"},
      {"ZeroThickness", "[specimen]\nthickness = 0\n", {}, "specimen.thickness = 0 m: must be > 0"},
      {"NegativeDamping",
       "[material]\nnormal_damping = -1.0\n",
       {},
       "material.normal_damping = -1.0 1/s: must be >= 0"},
      {"NanWidth", "[specimen]\nwidth = nan\n", {}, "specimen.width = nan m: must be a finite number"},
      {"InfStiffness",
       "[material]\ncontact_stiffness = inf\n",
       {},
       "material.contact_stiffness = inf Pa: must be a finite number"},
      {"MinusInfFriction",
       "[material]\nfriction = -inf\n",
       {},
       "material.friction = -inf: must be a finite number"},
      {"HugeDensity",
       "[material]\ndensity = 1e300\n",
       {},
       "material.density = 1e+300 kg/m^3: must be <= 100000"},
      {"HugeVelocity", "[loading]\nvelocity = 1e9\n", {}, "loading.velocity = 1e+09 m/s: must be <= 1000"},
      {"DisorderAboveOne", "[specimen]\ndisorder = 1.5\n", {}, "specimen.disorder = 1.5: must be <= 1"},
      {"DisorderZero", "[specimen]\ndisorder = 0\n", {}, "specimen.disorder = 0: must be > 0"},
      {"EndLoadFractionOne", "[run]\nend_load_fraction = 1\n", {}, "run.end_load_fraction = 1: must be < 1"},
      {"MaxRotationAbovePi",
       "[bonds]\nmax_rotation = 4\n",
       {},
       "bonds.max_rotation = 4 rad: must be <= 3.14159"},
      {"NegativeSeed", "[specimen]\nseed = -1\n", {}, "specimen.seed = -1: must be >= 0"},
      {"FractionalSeed",
       "[specimen]\nseed = 1.5\n",
       {},
       "specimen.seed: expected an integer (-), got a float 1.5"},
      {"ZeroMaxSteps", "[run]\nmax_steps = 0\n", {}, "run.max_steps = 0: must be >= 1"},
      {"NanMaxSteps", "[run]\nmax_steps = nan\n", {}, "run.max_steps = nan: must be a finite integer"},
      {"HugeFloatMaxSteps",
       "[run]\nmax_steps = 1e20\n",
       {},
       "run.max_steps = 1e+20: too large for an integer written as a float"},
      {"StringEvery",
       "[output]\nevery = \"ten\"\n",
       {},
       "output.every: expected an integer (time steps), got a string \"ten\""},
      {"NegativeVtkEvery",
       "[output]\nvtk_every = -1\n",
       {},
       "output.vtk_every = -1 output rows: must be >= 0"},
      {"TooManyThreads", "[run]\nthreads = 5000\n", {}, "run.threads = 5000: must be <= 1024"},
      {"MisspeltKey",
       "[specimen]\nwidht = 0.1\n",
       {},
       "cube.toml:2: unknown key 'specimen.widht' (did you mean 'specimen.width'?)"},
      {"KeyInWrongSection",
       "[material]\nseed = 3\n",
       {},
       "unknown key 'material.seed' (did you mean 'specimen.seed'?)"},
      {"UnrelatedKey", "[run]\nzzzzzzzz = 3\n", {}, "unknown key 'run.zzzzzzzz' (no similar key"},
      {"UnknownSection",
       "[specimn]\nwidth = 0.1\n",
       {},
       "cube.toml:1: unknown section [specimn] (did you mean [specimen]?)"},
      {"KeyOutsideSection", "width = 0.1\n", {}, "unknown key 'width' (did you mean 'specimen.width'?)"},
      {"SectionNotTable", "specimen = 3\n", {}, "specimen: expected a section [specimen], got an integer"},
      {"ArrayOfSections",
       "[[specimen]]\nwidth = 0.1\n",
       {},
       "specimen: expected a section [specimen], got an array"},
      {"SpringModel",
       "[bonds]\nmodel = \"spring\"\n",
       {},
       "bonds.model = \"spring\": must be one of \"bar\" | \"beam\" | \"none\""},
      {"NumberModel",
       "[bonds]\nmodel = 3\n",
       {},
       "bonds.model: expected a string, one of \"bar\", \"beam\", \"none\", got an integer 3"},
      {"UnknownBeamTheory",
       "[bonds]\nbeam_theory = \"reissner\"\n",
       {},
       "bonds.beam_theory = \"reissner\": must be one of \"timoshenko\" | \"euler_bernoulli\""},
      {"UnknownTestKind",
       "[test]\nkind = \"shear\"\n",
       {},
       "test.kind = \"shear\": must be one of \"compression\" | \"brazilian\" | \"bending\" | \"tension\""},
      {"DiameterInCompression",
       "[specimen]\ndiameter = 0.1\n",
       {},
       "cube.toml:2: specimen.diameter does not apply to test.kind = \"compression\""},
      {"WidthInBrazilian",
       "[test]\nkind = \"brazilian\"\n[specimen]\nwidth = 0.1\n",
       {},
       "cube.toml:4: specimen.width does not apply to test.kind = \"brazilian\""},
      {"StripWidthInTension",
       "[test]\nkind = \"tension\"\n",
       {"loading.strip_width=0.01"},
       "--set loading.strip_width=0.01: loading.strip_width does not apply to test.kind = \"tension\""},
      {"PlatenFrictionInTension",
       "[test]\nkind = \"tension\"\n[loading]\nplaten_friction = 0.2\n",
       {},
       "loading.platen_friction does not apply to test.kind = \"tension\""},
      {"GripLengthInBrazilian",
       "[loading]\ngrip_length = 0.01\n",
       {"test.kind=\"brazilian\""},
       "loading.grip_length does not apply to test.kind = \"brazilian\""},
      {"StripAsWideAsTheDisc",
       "[test]\nkind = \"brazilian\"\n[specimen]\ndiameter = 0.05\n[loading]\nstrip_width = 0.05\n",
       {},
       "loading.strip_width = 0.05 m: must be < 0.05 m, the disc's diameter"},
      {"GripsOverlap",
       "[test]\nkind = \"tension\"\n[specimen]\nheight = 0.04\nwidth = 0.02\nparticle_size = 0.005\n"
       "[loading]\ngrip_length = 0.02\n",
       {},
       "loading.grip_length = 0.02 m: must be < 0.02 m, half the specimen height"},
      {"ParticleLargerThanTheDisc",
       "[test]\nkind = \"brazilian\"\n[specimen]\ndiameter = 0.01\nparticle_size = 0.02\n",
       {},
       "specimen.particle_size = 0.02 m: must be <= 0.01 m, the smaller side of the specimen"},
      {"OutlineInBiaxial",
       "[test]\nkind = \"biaxial\"\n[specimen]\noutline = [[0, 0], [0.1, 0], [0, 0.1]]\n",
       {},
       "specimen.outline does not apply to test.kind = \"biaxial\""},
      {"RatioAndPressureTogether",
       "[test]\nkind = \"biaxial\"\n[loading]\nstress_ratio = 0.5\nlateral_pressure = 1e6\n",
       {},
       "cube.toml:5: loading.lateral_pressure = 1e+06 Pa: loading.stress_ratio and loading.lateral_pressure are exclusive"},
      {"StressRatioAboveOne",
       "[test]\nkind = \"biaxial\"\n[loading]\nstress_ratio = 1.5\n",
       {},
       "loading.stress_ratio = 1.5: must be <= 1"},
      {"NotchInCompression",
       "[specimen]\nnotch_depth = 0.01\n",
       {},
       "specimen.notch_depth does not apply to test.kind = \"compression\""},
      {"SpanInTension",
       "[test]\nkind = \"tension\"\n",
       {"loading.span=0.1"},
       "--set loading.span=0.1: loading.span does not apply to test.kind = \"tension\""},
      {"OutlineInBending",
       "[test]\nkind = \"bending\"\n[specimen]\noutline = [[0, 0], [0.1, 0], [0, 0.1]]\n",
       {},
       "specimen.outline does not apply to test.kind = \"bending\""},
      {"NotchThroughTheBeam",
       "[test]\nkind = \"bending\"\n[specimen]\nwidth = 0.2\nheight = 0.05\nparticle_size = 0.005\nnotch_depth = 0.045\n",
       {},
       "specimen.notch_depth = 0.045 m: must be <= 0.04 m, the beam's depth less two particle sizes"},
      {"NotchWiderThanTheSpan",
       "[test]\nkind = \"bending\"\n[specimen]\nwidth = 0.2\nheight = 0.05\nnotch_depth = 0.01\nnotch_width = 0.1\n"
       "[loading]\nspan = 0.1\n",
       {},
       "specimen.notch_width = 0.1 m: must be < 0.1 m, the span between the supports"},
      {"SpanLongerThanTheBeam",
       "[test]\nkind = \"bending\"\n[specimen]\nwidth = 0.2\nheight = 0.05\n[loading]\nspan = 0.25\n",
       {},
       "loading.span = 0.25 m: must be <= 0.2 m, the beam's length (specimen.width)"},
      {"NegativeRollerRadius",
       "[test]\nkind = \"bending\"\n[loading]\nroller_radius = -0.01\n",
       {},
       "loading.roller_radius = -0.01 m: must be >= 0"},
      {"StressRatioInCompression",
       "[loading]\nstress_ratio = 0.5\n",
       {},
       "loading.stress_ratio does not apply to test.kind = \"compression\""},
      {"PoissonRatioAboveHalf",
       "[bonds]\npoisson_ratio = 0.6\n",
       {},
       "bonds.poisson_ratio = 0.6"},
      {"EmptyGravity",
       "[world]\ngravity = []\n",
       {},
       "world.gravity: expected an array [x, y] of two numbers (m/s^2), got an empty array"},
      {"ThreeComponentGravity",
       "[world]\ngravity = [0, -9.81, 0]\n",
       {},
       "world.gravity: expected an array [x, y] of two numbers (m/s^2)"},
      {"NanGravity",
       "[world]\ngravity = [0, nan]\n",
       {},
       "world.gravity = [0, nan] m/s^2: each component must be a finite number"},
      // The reason comes from specimen/outlineProblem; the fragment stops at the value.
      {"SelfIntersectingOutline",
       "[specimen]\noutline = [[0, 0], [0.1, 0], [0, 0.1], [0.1, 0.15]]\n",
       {},
       "cube.toml:2: specimen.outline = [[0.0, 0.0], [0.1, 0.0], [0.0, 0.1], [0.1, 0.15]] m: "},
      {"BowTieOutline",
       "[specimen]\noutline = [[0, 0], [0.1, 0.1], [0.1, 0], [0, 0.1]]\n",
       {},
       "specimen.outline = [[0.0, 0.0], [0.1, 0.1], [0.1, 0.0], [0.0, 0.1]] m: "},
      {"RepeatedVertex",
       "[specimen]\noutline = [[0, 0], [0.1, 0], [0.1, 0.1], [0.1, 0], [0, 0.1]]\n",
       {},
       "specimen.outline = [[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.1, 0.0], [0.0, 0.1]] m: "},
      {"CollinearOutline",
       "[specimen]\noutline = [[0, 0], [0.05, 0], [0.1, 0]]\n",
       {},
       "specimen.outline = [[0.0, 0.0], [0.05, 0.0], [0.1, 0.0]] m: "},
      {"TwoPointOutline",
       "[specimen]\noutline = [[0, 0], [0.1, 0]]\n",
       {},
       "specimen.outline = [[0, 0], [0.1, 0]] m: needs 3 to 10000 vertices"},
      {"EmptyOutline",
       "[specimen]\noutline = []\n",
       {},
       "specimen.outline = [] m: needs 3 to 10000 vertices [x, y], got 0"},
      {"HugeCoordinate",
       "[specimen]\noutline = [[0, 0], [1e6, 0], [0, 1]]\n",
       {},
       "cube.toml:2: specimen.outline: vertex 1 = [1e+06, 0] m: each coordinate must be <= 1000"},
      {"ShortVertex",
       "[specimen]\noutline = [[0, 0], [0.1], [0.1, 0.1]]\n",
       {},
       "specimen.outline: expected every vertex to be an array [x, y] of two numbers (m), got an array "
       "[0.1]"},
      // A loading path: a list of finite travels in [0, run.max_displacement] (m).
      {"PathNegative",
       "[loading]\ndisplacement_path = [1e-4, -1e-5]\n",
       {},
       "cube.toml:2: loading.displacement_path[1] = -1e-05 m: must be >= 0"},
      {"PathNotFinite",
       "[loading]\ndisplacement_path = [1e-4, nan]\n",
       {},
       "cube.toml:2: loading.displacement_path[1] = nan m: must be a finite number"},
      {"PathInfinite",
       "[loading]\ndisplacement_path = [inf]\n",
       {},
       "cube.toml:2: loading.displacement_path[0] = inf m: must be a finite number"},
      {"PathBeyondMaxDisplacement",
       "[loading]\ndisplacement_path = [1e-4, 0.006]\n",
       {},
       "cube.toml:2: loading.displacement_path = [1e-04, 0.006] m: target 1 (0.006 m) must be <= 0.005 m, "
       "run.max_displacement"},
      {"PathBeyondMaxDisplacementSet",
       "[loading]\ndisplacement_path = [1e-4, 3e-4]\n",
       {"run.max_displacement=2e-4"},
       "target 1 (3e-04 m) must be <= 2e-04 m, run.max_displacement"},
      {"PathNotAList",
       "[loading]\ndisplacement_path = 1e-4\n",
       {},
       "cube.toml:2: loading.displacement_path: expected an array of numbers [a, b, ...] (m), got a float 1e-04"},
      {"PathOfStrings",
       "[loading]\ndisplacement_path = [1e-4, \"2e-4\"]\n",
       {},
       "loading.displacement_path: expected an array of numbers [a, b, ...] (m), got a string \"2e-4\" at index 1"},
      {"PathNested",
       "[loading]\ndisplacement_path = [[1e-4, 2e-4]]\n",
       {},
       "loading.displacement_path: expected an array of numbers [a, b, ...] (m), got an array"},
      {"MaxStrainAboveOne",
       "[run]\nmax_strain = 1.5\n",
       {},
       "cube.toml:2: run.max_strain = 1.5: must be <= 1"},
      {"OutlineConflictsWithWidth",
       "[specimen]\nwidth = 0.2\noutline = [[0, 0], [0.1, 0], [0.1, 0.1], [0, 0.1]]\n",
       {},
       "cube.toml:2: specimen.width = 0.2 m: must equal the width of the bounding box of specimen.outline "
       "(0.1 m)"},
      {"ParticleLargerThanSpecimen",
       "[specimen]\nwidth = 0.01\nheight = 0.02\nparticle_size = 0.015\n",
       {},
       "cube.toml:4: specimen.particle_size = 0.015 m: must be <= 0.01 m, the smaller side of the specimen"},
      {"DefaultParticleLargerThanSpecimen",
       "[specimen]\nwidth = 0.001\n",
       {},
       "cube.toml: specimen.particle_size = 0.0014 m (default): must be <= 0.001 m"},
      {"TooManyParticles",
       "[specimen]\nparticle_size = 1e-6\n",
       {},
       "specimen.particle_size = 1e-06 m: gives 1e+10 lattice cells (particles), at most 1e+07 allowed"},
      {"RveTooLarge",
       "[analysis]\nrve_radius = 0.06\n",
       {},
       "analysis.rve_radius = 0.06 m: must be < 0.05 m, half the smaller side of the specimen"},
      {"DeeplyNestedArray",
       "[world]\ngravity = " + std::string(400, '[') + std::string(400, ']') + "\n",
       {},
       "cube.toml:2:"},
      {"VeryLongKey",
       "[run]\n" + std::string(100000, 'k') + " = 1\n",
       {},
       "cube.toml:2: unknown key 'run.kkkkk"},
      {"VeryLongString",
       "[bonds]\nmodel = \"" + std::string(100000, 'b') + "\"\n",
       {},
       "bonds.model = \"bbbbbbbb"},
      {"EmptyFile", "", {}, "cube.toml: the file has no settings"},
      {"OnlyComments", "# nothing here\n\n", {}, "cube.toml: the file has no settings"},
      {"BinaryGarbage",
       "\x89PNG\r\n\x1a\n\0\0\0\rIHDR"s,
       {},
       "cube.toml: not a text file (a zero byte at offset 8)"},
      {"InvalidUtf8", "\xff\xfe\x80\x81 garbage = 1\n", {}, "cube.toml:1:1: TOML syntax error"},
      {"SetMisspeltKey",
       "[specimen]\n",
       {"specimen.widht=0.1"},
       "--set specimen.widht=0.1: unknown key 'specimen.widht' (did you mean 'specimen.width'?)"},
      {"SetWithoutEquals",
       "[specimen]\n",
       {"specimen.seed"},
       "--set specimen.seed: expected section.key=value"},
      {"SetWithoutSection",
       "[specimen]\n",
       {"seed=4"},
       "--set seed=4: expected section.key=value, got the key 'seed' (did you mean 'specimen.seed'?)"},
      {"SetNotANumber",
       "[specimen]\n",
       {"specimen.width=abc"},
       "--set specimen.width=abc: specimen.width: expected a number (m), got a string \"abc\""},
      {"SetNegativeSeed",
       "[specimen]\n",
       {"specimen.seed=-3"},
       "--set specimen.seed=-3: specimen.seed = -3: must be >= 0"},
      {"SetBrokenArray", "[specimen]\n", {"world.gravity=[0,"}, "--set world.gravity=[0,: not a TOML value"},
      {"SetEmptyValue",
       "[specimen]\n",
       {"run.threads="},
       "--set run.threads=: run.threads: missing value, expected an integer (-)"},
      {"SetSpringModel",
       "[specimen]\n",
       {"bonds.model=spring"},
       "--set bonds.model=spring: bonds.model = \"spring\": must be one of"},
      {"SetTwoValues", "[specimen]\n", {"specimen.seed=7\nwidth = 3"}, "the value must be on one line"},
      {"SetBlamedForRule",
       "[specimen]\n",
       {"specimen.particle_size=0.5"},
       "--set specimen.particle_size=0.5: specimen.particle_size = 0.5 m: must be <= 0.1 m"},
  };
}

class ConfigBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ConfigBadInput, ThrowsOneLineNamingTheKey) {
  const BadInput& input = GetParam();
  const std::string message = messageOf(input.toml, input.overrides);
  EXPECT_NE(message.find(input.expected), std::string::npos)
      << "message:  " << message << "\nexpected: " << input.expected;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(io, ConfigBadInput, ::testing::ValuesIn(badInputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           return std::string(info.param.name);
                         });

TEST(ioConfig, BadInputTableIsLarge) { EXPECT_GE(badInputs().size(), 30u); }

// A loading path reads as its list of targets, is left out of the resolved config when empty,
// and its TOML text reads back to the same values.
TEST(ioConfig, DisplacementPathReadsAndRoundTrips) {
  const SimulationParameters p =
      parseConfig("[loading]\ndisplacement_path = [1e-4, 5e-5, 0, 2.5e-4]\n", "path.toml", {});
  EXPECT_EQ(p.loading.displacementPath, (std::vector<double>{1e-4, 5e-5, 0.0, 2.5e-4}));
  const std::string toml = parametersToToml(p);
  EXPECT_NE(toml.find("displacement_path = [1e-04, 5e-05, 0.0, 0.00025]"), std::string::npos) << toml;
  expectSameParameters(parseConfig(toml, "resolved.toml", {}), p);
  EXPECT_EQ(parametersToJson(p)["loading"]["displacement_path"], nlohmann::json::array({1e-4, 5e-5, 0.0, 2.5e-4}));
  const SimulationParameters none = parseConfig("[loading]\nvelocity = 0.1\n", "plain.toml", {});
  EXPECT_TRUE(none.loading.displacementPath.empty());
  EXPECT_EQ(parametersToToml(none).find("displacement_path"), std::string::npos);
  EXPECT_FALSE(parametersToJson(none)["loading"].contains("displacement_path"));
  const SimulationParameters set = parseConfig("[loading]\n", "set.toml", {"loading.displacement_path=[2e-4, 1e-4]"});
  EXPECT_EQ(set.loading.displacementPath, (std::vector<double>{2e-4, 1e-4}));
}

TEST(ioConfig, FileProblemsNameTheFile) {
  TempDir dir;
  auto messageOfFile = [](const fs::path& file) {
    try {
      loadConfig(file, {});
    } catch (const ConfigError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  const fs::path missing = dir.path() / "missing.toml";
  EXPECT_EQ(messageOfFile(missing),
            missing.string() + ": cannot open the config file: No such file or directory");
  EXPECT_EQ(messageOfFile(dir.path()), dir.path().string() + ": is a directory, expected a TOML config file");

  std::string garbage;
  std::mt19937 random(12345);
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>(random() & 0xff);
  const fs::path binary = dir.write("garbage.toml", garbage);
  EXPECT_NE(messageOfFile(binary).find(binary.string() + ": not a text file"), std::string::npos)
      << messageOfFile(binary);

  const fs::path empty = dir.write("empty.toml", "");
  EXPECT_EQ(
      messageOfFile(empty),
      empty.string() +
          ": the file has no settings; to run with every default, write a section header such as [specimen]");
}

// Random corruptions of a valid config: each is either read or refused with a ConfigError.
TEST(ioConfig, CorruptedConfigsNeverCrash) {
  const std::string valid =
      "[specimen]\nwidth = 0.1\nheight = 0.1\noutline = [[0, 0], [0.1, 0], [0.1, 0.1], [0, 0.1]]\n"
      "particle_size = 0.005\nseed = 3\n[bonds]\nmodel = \"beam\"\n[world]\ngravity = [0, -9.81]\n";
  std::mt19937 random(7);
  int refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % text.size();
      switch (random() % 3) {
        case 0:
          text[at] = static_cast<char>(random() & 0xff);
          break;
        case 1:
          text.erase(at, 1 + random() % 8);
          break;
        default:
          text.insert(at, 1, "[]{}=\".,0e-#\n"[random() % 13]);
          break;
      }
      if (text.empty()) text.assign(1, 'x');
    }
    try {
      parseConfig(text, "fuzz.toml", {});
    } catch (const ConfigError& error) {
      ++refused;
      EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
    }
  }
  EXPECT_GT(refused, 100);
}

// --- reading ----------------------------------------------------------------------------------

// Every key set to a value that is not its default.
const char* kEveryKey = R"(
[specimen]
width = 0.08
height = 0.12
thickness = 0.05
outline = [[0, 0], [0.08, 0], [0.08, 0.04], [0.04, 0.04], [0.04, 0.12], [0, 0.12]]
particle_size = 0.002
disorder = 0.5
seed = 42

[material]
density = 2500.0
contact_stiffness = 2e10
normal_damping = 1000.0
tangential_damping = 500
friction = 0.6

[bonds]
model = "bar"
stiffness = 4.5e10
max_strain = 0.002
max_rotation = 0.02
damping = 10.0
beam_theory = "euler_bernoulli"
poisson_ratio = 0.3
shear_factor = 0.9

[loading]
velocity = 0.05
platen_friction = 0.25
platen_shear_stiffness = 2.5e9
displacement_path = [1e-4, 5e-5, 1.5e-3]

[world]
gravity = [0.5, -9.81]

[run]
time_step_safety = 0.1
mass_scaling = 0.3
end_load_fraction = 0.3
max_displacement = 0.002
max_strain = 0.02
max_steps = 1e6
threads = 3

[output]
every = 250
vtk_every = 0
checkpoint_every = 7

[analysis]
rve_radius = 0.01

[emission]
cluster_distance = 2.5
crack_speed_fraction = 0.4
shear_wave_speed = 2200.0
b_window = 40
[mesostructure]
area_fraction = 0.35
min_size = 0.003
max_size = 0.012
fuller_exponent = 0.45
elongation = 2.0
angularity = 0.8
min_gap = 0.0004
seed = 9
sliver_area = 0.05
aggregate_stiffness = 2.8
aggregate_strength = 0.7
aggregate_shear_flexibility = 0.9
mortar_stiffness = 1.1
mortar_strength = 1.2
mortar_shear_flexibility = 1.3
interface_stiffness = 0.8
interface_strength = 0.25
interface_shear_flexibility = 1.5
strength_spread = 0.2
strength_distribution = "gaussian"
strength_seed = 4
)";

// The keys of the Brazilian and the tension tests, set to values that are not their defaults
// (test.kind = "compression", the default, in kEveryKey).
const char* kBrazilianKeys = R"(
[test]
kind = "brazilian"
[specimen]
diameter = 0.06
particle_size = 0.003
[loading]
strip_width = 0.005
)";
const char* kBiaxialKeys = R"(
[test]
kind = "biaxial"
[loading]
stress_ratio = 0.5
)";
const char* kBendingKeys = R"(
[test]
kind = "bending"
[specimen]
width = 0.2
height = 0.05
particle_size = 0.004
notch_depth = 0.01
notch_width = 0.003
[loading]
span = 0.15
roller_radius = 0.006
)";
const char* kConfinedKeys = R"(
[test]
kind = "biaxial"
[loading]
lateral_pressure = 2e6
)";
const char* kTensionKeys = R"(
[test]
kind = "tension"
[specimen]
width = 0.04
height = 0.08
particle_size = 0.004
[bonds]
failure = "surface"
tensile_strength = 4e6
shear_strength = 1.1e7
friction_slope = 0.3
compressive_strength = 2e8
fracture_energy = 120.0
stiffness_ratio = 0.3
broken_residual = 0.02
[loading]
grip_length = 0.01
)";

TEST(ioConfig, ReadsEveryKey) {
  const SimulationParameters p = parseConfig(kEveryKey, "every.toml", {});
  EXPECT_EQ(p.specimen.width, 0.08);
  EXPECT_EQ(p.specimen.height, 0.12);
  EXPECT_EQ(p.specimen.thickness, 0.05);
  const std::vector<Vec2> outline{{0, 0}, {0.08, 0}, {0.08, 0.04}, {0.04, 0.04}, {0.04, 0.12}, {0, 0.12}};
  EXPECT_EQ(p.specimen.outline, outline);
  EXPECT_EQ(p.specimen.particleSize, 0.002);
  EXPECT_EQ(p.specimen.disorder, 0.5);
  EXPECT_EQ(p.specimen.seed, 42u);
  EXPECT_EQ(p.material.density, 2500.0);
  EXPECT_EQ(p.material.contactStiffness, 2e10);
  EXPECT_EQ(p.material.normalDamping, 1000.0);
  EXPECT_EQ(p.material.tangentialDamping, 500.0);
  EXPECT_EQ(p.material.friction, 0.6);
  EXPECT_EQ(p.bonds.model, BondModel::Bar);  // the default is "beam"
  EXPECT_EQ(p.bonds.stiffness, 4.5e10);
  EXPECT_EQ(p.bonds.maxStrain, 0.002);
  EXPECT_EQ(p.bonds.maxRotation, 0.02);
  EXPECT_EQ(p.bonds.damping, 10.0);
  EXPECT_EQ(p.bonds.beamTheory, BeamTheory::EulerBernoulli);  // the default is "timoshenko"
  EXPECT_EQ(p.bonds.poissonRatio, 0.3);
  EXPECT_EQ(p.bonds.shearFactor, 0.9);
  EXPECT_EQ(p.loading.velocity, 0.05);
  EXPECT_EQ(p.loading.platenFriction, 0.25);
  EXPECT_EQ(p.world.gravity, (Vec2{0.5, -9.81}));
  EXPECT_EQ(p.run.timeStepSafety, 0.1);
  EXPECT_EQ(p.run.massScaling, 0.3);
  EXPECT_EQ(p.run.endLoadFraction, 0.3);
  EXPECT_EQ(p.run.maxDisplacement, 0.002);
  EXPECT_EQ(p.run.maxStrain, 0.02);
  EXPECT_EQ(p.loading.displacementPath, (std::vector<double>{1e-4, 5e-5, 1.5e-3}));
  EXPECT_EQ(p.run.maxSteps, 1000000);
  EXPECT_EQ(p.run.threads, 3);
  EXPECT_EQ(p.output.every, 250);
  EXPECT_EQ(p.output.vtkEvery, 0);
  EXPECT_EQ(p.output.checkpointEvery, 7);
  EXPECT_EQ(p.analysis.rveRadius, 0.01);
  EXPECT_EQ(p.emission.clusterDistance, 2.5);
  EXPECT_EQ(p.emission.crackSpeedFraction, 0.4);
  EXPECT_EQ(p.emission.shearWaveSpeed, 2200.0);
  EXPECT_EQ(p.emission.bWindow, 40);
  const MesostructureParameters& m = p.specimen.mesostructure;
  EXPECT_EQ(m.areaFraction, 0.35);
  EXPECT_EQ(m.minSize, 0.003);
  EXPECT_EQ(m.maxSize, 0.012);
  EXPECT_EQ(m.fullerExponent, 0.45);
  EXPECT_EQ(m.elongation, 2.0);
  EXPECT_EQ(m.angularity, 0.8);
  EXPECT_EQ(m.minGap, 0.0004);
  EXPECT_EQ(m.seed, 9u);
  EXPECT_EQ(m.sliverArea, 0.05);
  EXPECT_EQ(m.aggregate.stiffness, 2.8);
  EXPECT_EQ(m.aggregate.strength, 0.7);
  EXPECT_EQ(m.aggregate.shearFlexibility, 0.9);
  EXPECT_EQ(m.mortar.stiffness, 1.1);
  EXPECT_EQ(m.mortar.strength, 1.2);
  EXPECT_EQ(m.mortar.shearFlexibility, 1.3);
  EXPECT_EQ(m.interface.stiffness, 0.8);
  EXPECT_EQ(m.interface.strength, 0.25);
  EXPECT_EQ(m.interface.shearFlexibility, 1.5);
  EXPECT_EQ(m.strengthSpread, 0.2);
  EXPECT_EQ(m.strengthDistribution, StrengthDistribution::Gaussian);
  EXPECT_EQ(m.strengthSeed, 4u);
  // The keys of the other tests.
  const SimulationParameters brazilian = parseConfig(kBrazilianKeys, "brazilian.toml", {});
  EXPECT_EQ(brazilian.test.kind, TestKind::Brazilian);
  EXPECT_EQ(brazilian.specimen.diameter, 0.06);
  EXPECT_TRUE(brazilian.specimen.disc);
  EXPECT_EQ(brazilian.specimen.width, 0.06);  // the disc's bounding box
  EXPECT_EQ(brazilian.specimen.height, 0.06);
  EXPECT_EQ(brazilian.loading.stripWidth, 0.005);
  const SimulationParameters tension = parseConfig(kTensionKeys, "tension.toml", {});
  EXPECT_EQ(tension.test.kind, TestKind::Tension);
  EXPECT_EQ(tension.loading.gripLength, 0.01);
  EXPECT_EQ(tension.bonds.failure, BondFailure::Surface);
  const BondFailureParameters& surface = tension.bonds.surface;
  EXPECT_EQ(surface.tensileStrength, 4e6);
  EXPECT_EQ(surface.shearStrength, 1.1e7);
  EXPECT_EQ(surface.frictionSlope, 0.3);
  EXPECT_EQ(surface.compressiveStrength, 2e8);
  EXPECT_EQ(surface.fractureEnergy, 120.0);
  EXPECT_EQ(surface.stiffnessRatio, 0.3);
  EXPECT_EQ(surface.brokenResidual, 0.02);
  EXPECT_FALSE(tension.specimen.disc);
  const SimulationParameters biaxial = parseConfig(kBiaxialKeys, "biaxial.toml", {});
  EXPECT_EQ(biaxial.test.kind, TestKind::Biaxial);
  EXPECT_EQ(biaxial.loading.stressRatio, 0.5);
  const SimulationParameters bending = parseConfig(kBendingKeys, "bending.toml", {});
  EXPECT_EQ(bending.test.kind, TestKind::Bending);
  EXPECT_EQ(bending.specimen.notchDepth, 0.01);
  EXPECT_EQ(bending.specimen.notchWidth, 0.003);
  EXPECT_EQ(bending.loading.span, 0.15);
  EXPECT_EQ(bending.loading.rollerRadius, 0.006);
  const SimulationParameters confined = parseConfig(kConfinedKeys, "confined.toml", {});
  EXPECT_EQ(confined.loading.lateralPressure, 2e6);
  const SimulationParameters box3d =
      parseConfig("[specimen]\ndimensions = 3\nwidth = 0.04\nheight = 0.05\ndepth = 0.03\n[bonds]\nmodel_3d = \"timoshenko\"\n",
                  "box3d.toml", {});
  EXPECT_EQ(box3d.specimen.dimensions, 3);
  EXPECT_EQ(box3d.specimen.shape, SpecimenShape::Box);
  EXPECT_EQ(box3d.specimen.depth, 0.03);
  EXPECT_EQ(box3d.bonds.model3d, BondModel3D::Timoshenko);
  const SimulationParameters cylinder3d = parseConfig(
      "[specimen]\ndimensions = 3\nshape = \"cylinder\"\ndiameter = 0.05\nheight = 0.1\n", "cylinder3d.toml", {});
  EXPECT_EQ(cylinder3d.specimen.shape, SpecimenShape::Cylinder);
  EXPECT_EQ(cylinder3d.specimen.diameter, 0.05);
  EXPECT_FALSE(cylinder3d.specimen.disc) << "the compression cylinder stands along y";
  // The 3D Brazilian test: the cylinder lies along z (specimen.disc), its height the length.
  const SimulationParameters brazilian3d = parseConfig(
      "[test]\nkind = \"brazilian\"\n[specimen]\ndimensions = 3\nshape = \"cylinder\"\ndiameter = 0.1\nheight = "
      "0.05\n[loading]\nstrip_width = 0.01\n",
      "brazilian3d.toml", {});
  EXPECT_EQ(brazilian3d.test.kind, TestKind::Brazilian);
  EXPECT_TRUE(brazilian3d.specimen.disc);
  EXPECT_EQ(brazilian3d.specimen.height, 0.05);
  EXPECT_EQ(brazilian3d.loading.stripWidth, 0.01);
  // The 3D triaxial test: two ratios, or one for x and z alike (stress_ratio_z not given).
  const char* kTriaxialBox = "[test]\nkind = \"triaxial\"\n[specimen]\ndimensions = 3\nwidth = 0.04\nheight = 0.04\ndepth = 0.04\n";
  const SimulationParameters triaxial =
      parseConfig(std::string(kTriaxialBox) + "[loading]\nstress_ratio = 0.5\nstress_ratio_z = 0.25\n", "triaxial.toml", {});
  EXPECT_EQ(triaxial.test.kind, TestKind::Triaxial);
  EXPECT_EQ(triaxial.loading.stressRatio, 0.5);
  EXPECT_EQ(triaxial.loading.stressRatioZ, 0.25);
  const SimulationParameters alike =
      parseConfig(std::string(kTriaxialBox) + "[loading]\nstress_ratio = 0.4\n", "alike.toml", {});
  EXPECT_EQ(alike.loading.stressRatioZ, 0.4) << "sigma_z / sigma_y is sigma_x / sigma_y unless given";
  // The configs cover the whole table: every key differs from its default in the config of a
  // test it applies to.
  const SimulationParameters defaults;
  for (const ConfigKey& key : configKeys()) {
    bool covered = false;
    for (const SimulationParameters* q :
         {&p, &brazilian, &tension, &biaxial, &confined, &bending, &box3d, &cylinder3d, &triaxial}) {
      covered = covered || (key.appliesTo(*q) && formatKeyValue(key, *q) != formatKeyValue(key, defaults));
    }
    EXPECT_TRUE(covered) << key.name << " is not covered by the test configs";
  }
}

TEST(ioConfig, DefaultsWhenKeysAreAbsent) {
  expectSameParameters(parseConfig("[specimen]\n", "defaults.toml", {}), SimulationParameters{});
  const SimulationParameters p = parseConfig("[material]\nfriction = 0.5\n", "one.toml", {});
  SimulationParameters expected;
  expected.material.friction = 0.5;
  expectSameParameters(p, expected);
}

// The contact's dampers of a 3D config default to a tenth of the plane's rates (docs/config.md,
// "The dimension"); given keys keep their values, the plane's defaults are unchanged.
TEST(ioConfig, ThreeDimensionalContactDampersDefaultToATenthOfThePlanes) {
  const SimulationParameters plane = parseConfig("[specimen]\n", "plane.toml", {});
  EXPECT_EQ(plane.material.normalDamping, 1e5);
  EXPECT_EQ(plane.material.tangentialDamping, 1e5);
  const SimulationParameters box = parseConfig("[specimen]\ndimensions = 3\n", "box3d.toml", {});
  EXPECT_EQ(box.material.normalDamping, kContactDamping3D);
  EXPECT_EQ(box.material.tangentialDamping, kContactDamping3D);
  EXPECT_EQ(kContactDamping3D, 0.1 * plane.material.normalDamping);
  const SimulationParameters given = parseConfig(
      "[specimen]\ndimensions = 3\n[material]\nnormal_damping = 1e5\ntangential_damping = 0.0\n", "given3d.toml", {});
  EXPECT_EQ(given.material.normalDamping, 1e5);
  EXPECT_EQ(given.material.tangentialDamping, 0.0);
  // the resolved config a run writes reads back to the same dampers
  expectSameParameters(parseConfig(parametersToToml(given), "resolved.toml", {}), given);
}

// The failure surface in 3D: bonds.failure and the surface's strengths read as in 2D, for either
// bond form; the system's parameters carry them to the 3D engine.
TEST(ioConfig, ThreeDimensionalBondsTakeTheFailureSurface) {
  for (const char* form : {"rigid_body_spring", "timoshenko"}) {
    const SimulationParameters p = parseConfig(
        std::string("[specimen]\ndimensions = 3\n[bonds]\nmodel_3d = \"") + form +
            "\"\nfailure = \"surface\"\ntensile_strength = 2.5e6\nshear_strength = 7e6\nfriction_slope = 0.4\n"
            "compressive_strength = 9e7\nfracture_energy = 80\nbroken_residual = 0.02\n",
        "surface3d.toml", {});
    EXPECT_EQ(p.bonds.failure, BondFailure::Surface);
    EXPECT_EQ(p.bonds.surface.tensileStrength, 2.5e6);
    EXPECT_EQ(p.bonds.surface.shearStrength, 7e6);
    EXPECT_EQ(p.bonds.surface.frictionSlope, 0.4);
    EXPECT_EQ(p.bonds.surface.compressiveStrength, 9e7);
    EXPECT_EQ(p.bonds.surface.fractureEnergy, 80.0);
    EXPECT_EQ(p.bonds.surface.brokenResidual, 0.02);
    expectSameParameters(parseConfig(parametersToToml(p), "resolved.toml", {}), p);
  }
}

TEST(ioConfig, OutlineSetsWidthAndHeightToItsBoundingBox) {
  const SimulationParameters p =
      parseConfig("[specimen]\noutline = [[0.01, 0.02], [0.07, 0.02], [0.04, 0.1]]\n", "tri.toml", {});
  EXPECT_DOUBLE_EQ(p.specimen.width, 0.06);
  EXPECT_DOUBLE_EQ(p.specimen.height, 0.08);
}

TEST(ioConfig, SetOverridesWinOverTheFile) {
  TempDir dir;
  const fs::path file =
      dir.write("cube.toml", "[specimen]\nseed = 3\nwidth = -1\n[bonds]\nmodel = \"bar\"\n");
  // The bad file value of specimen.width is replaced by the --set value before validation.
  const SimulationParameters p = loadConfig(
      file, {"specimen.seed=7", "specimen.width=0.05", "bonds.model=beam", "world.gravity=[0,-9.81]",
             "specimen.seed = 9", "run.max_steps=1_000", "material.friction=0.4", "bonds.model=\"none\""});
  EXPECT_EQ(p.specimen.seed, 9u);  // the last --set wins
  EXPECT_EQ(p.specimen.width, 0.05);
  EXPECT_EQ(p.bonds.model, BondModel::None);
  EXPECT_EQ(p.world.gravity, (Vec2{0.0, -9.81}));
  EXPECT_EQ(p.run.maxSteps, 1000);
  EXPECT_EQ(p.material.friction, 0.4);
  EXPECT_EQ(loadConfig(file, {"specimen.width=0.1", "bonds.model=beam"}).bonds.model, BondModel::Beam);
  EXPECT_EQ(loadConfig(file, {"specimen.width=0.1", "bonds.beam_theory=timoshenko"}).bonds.beamTheory,
            BeamTheory::Timoshenko);
  EXPECT_EQ(loadConfig(file, {"specimen.width=0.1", "bonds.beam_theory=euler_bernoulli"}).bonds.beamTheory,
            BeamTheory::EulerBernoulli);
}

// --- text forms ---------------------------------------------------------------------------------

TEST(ioConfig, DescribeListsEveryKeyWithUnitAndMeaning) {
  const SimulationParameters p = parseConfig(kEveryKey, "every.toml", {});
  const std::string text = describeParameters(p);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // The keys of the plane compression test (kEveryKey's), in table order.
  std::vector<const ConfigKey*> keys;
  for (const ConfigKey& key : configKeys()) {
    if (key.appliesTo(p)) keys.push_back(&key);
  }
  ASSERT_EQ(lines.size(), keys.size());
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const ConfigKey& key = *keys[k];
    const std::string& line = lines[k];
    EXPECT_EQ(line.rfind(std::string(key.name) + " = ", 0), 0u) << line;
    const std::size_t comment = line.find("  # ");
    ASSERT_NE(comment, std::string::npos) << line;
    EXPECT_NE(line.find(std::string(key.meaning), comment), std::string::npos) << line;
    std::string setting = line.substr(0, comment);
    setting.erase(setting.find_last_not_of(' ') + 1);
    if (key.unit != "-") {
      std::string unit = " ";  // (not " " + unit: GCC 12 -O3 warns falsely, -Wrestrict)
      unit += key.unit;
      EXPECT_TRUE(setting.ends_with(unit)) << line;
    }
  }
  EXPECT_NE(text.find("specimen.width = 0.08 m "), std::string::npos) << text;
  EXPECT_NE(text.find("bonds.model = \"bar\" "), std::string::npos) << text;
  EXPECT_NE(text.find("world.gravity = [0.5, -9.81] m/s^2 "), std::string::npos) << text;
  // Without an outline the resolved rectangle is shown.
  EXPECT_NE(describeParameters(SimulationParameters{})
                .find("specimen.outline = [[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.0, 0.1]] m"),
            std::string::npos);
}

// TOML text of a JSON document of sections: JSON numbers, strings and arrays are TOML values.
std::string jsonToToml(const nlohmann::json& json) {
  std::string text;
  for (const auto& [section, keys] : json.items()) {
    text += "[" + section + "]\n";
    for (const auto& [key, value] : keys.items()) text += key + " = " + value.dump() + "\n";
  }
  return text;
}

// A 3D config written back (summary.json, config.toml of a run directory) holds no key of the
// other dimension or shape, and reads back to the same parameters.
TEST(ioConfig, ThreeDimensionalConfigsRoundTripWithoutTheOtherDimensionsKeys) {
  for (const char* config : {"[specimen]\ndimensions = 3\nwidth = 0.04\ndepth = 0.03\nparticle_size = 0.005\n",
                             "[specimen]\ndimensions = 3\nshape = \"cylinder\"\ndiameter = 0.05\nheight = 0.1\n"}) {
    const SimulationParameters p = parseConfig(config, "a.toml", {});
    const nlohmann::json json = parametersToJson(p);
    EXPECT_EQ(json["specimen"]["dimensions"], 3);
    for (const char* absent : {"thickness", "outline", "notch_depth", "notch_width"}) {
      EXPECT_FALSE(json["specimen"].contains(absent)) << absent;
    }
    // of [mesostructure] the bonds' strength scatter alone (no aggregates in 3D)
    ASSERT_TRUE(json.contains("mesostructure"));
    for (const auto& [key, value] : json["mesostructure"].items()) {
      EXPECT_TRUE(key == "strength_spread" || key == "strength_distribution" || key == "strength_seed") << key;
    }
    EXPECT_FALSE(json.contains("world"));
    const bool cylinder = p.specimen.shape == SpecimenShape::Cylinder;
    EXPECT_EQ(json["specimen"].contains("diameter"), cylinder);
    EXPECT_EQ(json["specimen"].contains("depth"), !cylinder);
    EXPECT_EQ(json["specimen"].contains("width"), !cylinder);
    expectSameParameters(parseConfig(parametersToToml(p), "resolved.toml", {}), p);
    EXPECT_EQ(parametersToJson(parseConfig(jsonToToml(json), "from-json.toml", {})), json);
  }
}

TEST(ioConfig, JsonRoundTripsThroughTheReader) {
  for (const char* config : {kEveryKey, "[specimen]\n", "[specimen]\nwidth = 0.1000000000000001\nseed = 18446744073\n",
                             kBrazilianKeys, kTensionKeys, kBiaxialKeys, kConfinedKeys}) {
    const SimulationParameters p = parseConfig(config, "a.toml", {});
    const nlohmann::json json = parametersToJson(p);
    EXPECT_EQ(json.size(), 11u);  // the sections, [test] first
    const SimulationParameters back = parseConfig(jsonToToml(json), "from-json.toml", {});
    expectSameParameters(back, p);
    EXPECT_EQ(parametersToJson(back), json);
    expectSameParameters(parseConfig(parametersToToml(p), "resolved.toml", {}), p);
  }
  const nlohmann::json json = parametersToJson(parseConfig(kEveryKey, "a.toml", {}));
  EXPECT_EQ(json["specimen"]["width"], 0.08);
  EXPECT_EQ(json["specimen"]["seed"], 42);
  EXPECT_EQ(json["bonds"]["model"], "bar");
  EXPECT_EQ(json["world"]["gravity"], nlohmann::json::parse("[0.5, -9.81]"));
  EXPECT_EQ(json["specimen"]["outline"].size(), 6u);
  EXPECT_FALSE(parametersToJson(SimulationParameters{})["specimen"].contains("outline"));
}

// --- documentation ------------------------------------------------------------------------------

// The cells of a markdown table row "| a | b \| c |": split at unescaped '|', unescape, trim,
// drop surrounding backticks.
std::vector<std::string> markdownCells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (row[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  for (std::string& c : cells) {
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
    if (c.size() >= 2 && c.front() == '`' && c.back() == '`') c = c.substr(1, c.size() - 2);
  }
  return cells;
}

TEST(ioConfig, DocsDocumentEveryKey) {
  std::ifstream in(fs::path(POLYCRACK_SOURCE_DIR) / "docs" / "config.md");
  ASSERT_TRUE(in) << "docs/config.md is missing";
  std::map<std::string, std::vector<std::string>> documented;  // key -> unit, default, range, meaning
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> cells = markdownCells(line);
    if (cells.size() != 5) {
      ADD_FAILURE() << "a key row needs 5 cells (key, unit, default, range, meaning): " << line;
      continue;
    }
    documented[cells[0]] = {cells[1], cells[2], cells[3], cells[4]};
  }
  std::string expectedRows;
  for (const ConfigKey& key : configKeys()) {
    std::string range = rangeText(key);
    for (std::size_t at = range.find('|'); at != std::string::npos; at = range.find('|', at + 2))
      range.replace(at, 1, "\\|");
    expectedRows += "| `" + std::string(key.name) + "` | " + std::string(key.unit) + " | `" +
                    defaultText(key) + "` | " + range + " | " + std::string(key.meaning) + " |\n";
  }
  for (const ConfigKey& key : configKeys()) {
    const auto it = documented.find(std::string(key.name));
    if (it == documented.end()) {
      ADD_FAILURE() << key.name << " is not documented in docs/config.md";
      continue;
    }
    EXPECT_EQ(it->second[0], key.unit) << key.name;
    EXPECT_EQ(it->second[1], defaultText(key)) << key.name;
    EXPECT_EQ(it->second[2], rangeText(key)) << key.name;
    EXPECT_FALSE(it->second[3].empty()) << key.name;
    documented.erase(it);
  }
  for (const auto& [name, cells] : documented)
    ADD_FAILURE() << "docs/config.md documents '" << name << "', which is not a key";
  if (HasFailure()) std::cout << "The rows of the key table, from the code:\n" << expectedRows;
}

// The TOML examples of docs/config.md are valid configs.
TEST(ioConfig, DocsExamplesAreValid) {
  std::ifstream in(fs::path(POLYCRACK_SOURCE_DIR) / "docs" / "config.md");
  ASSERT_TRUE(in);
  std::vector<std::string> examples;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "```toml") {
      inside = true;
      examples.emplace_back();
    } else if (line == "```") {
      inside = false;
    } else if (inside) {
      examples.back() += line + "\n";
    }
  }
  ASSERT_GE(examples.size(), 2u);
  for (const std::string& example : examples) {
    EXPECT_NO_THROW(parseConfig(example, "docs/config.md", {})) << example;
  }
}

}  // namespace
}  // namespace polycrack

// What `polycrack check` accepts, `polycrack run` runs: random configs over every key of the table
// (docs/config.md), each value drawn from the key's documented range (its bounds included) or
// beside it. For each config that the check accepts (run/run_request's checkRunInput: the config
// read and validated, the specimen generated, the test built), the test is built again as `run`
// builds it and advanced one output interval: no exception, no abort, the run either going on or
// ended (an unstable end is status 3, an answer; status 1 would be a defect). A smaller set goes
// through the whole `run` (runConfig, its outputs written) with a few steps: status 0 or 3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "polycrack/config/config.hpp"
#include "polycrack/config/config_keys.hpp"
#include "polycrack/run/run_request.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
bool chance(Rng& rng, double p) { return std::bernoulli_distribution(p)(rng); }

// A number for a key of range `r` whose default is `fallback`: a bound of the range (an open one is
// refused), a draw between finite bounds, the default scaled by 10^U(-3, 3) (kept inside a finite
// range in three draws of four), or that negated (outside most ranges).
double randomNumber(const ConfigRange& r, double fallback, Rng& rng) {
  const int pick = static_cast<int>(rng() % 10);
  const bool bounded = std::isfinite(r.lower) && std::isfinite(r.upper);
  if (pick == 0 && std::isfinite(r.lower)) return r.lower;
  if (pick == 1 && std::isfinite(r.upper)) return r.upper;
  if (pick <= 3 && bounded) return uniform(rng, r.lower, r.upper);
  const double base = fallback != 0.0 ? std::abs(fallback) : 1e-3;
  double value = base * std::pow(10.0, uniform(rng, -3.0, 3.0));
  if (pick == 9) return -value;
  if (pick >= 6) value = std::clamp(value, std::max(r.lower, 0.0), r.upper);
  return value;
}

std::string tomlNumber(double v) { return formatTomlFloat(v); }

// Keys the case sets itself: the specimen's size (bounded so that a case stays a few hundred
// particles), the output interval (one interval is the step the property takes), the run's length
// and threads, and the kind.
bool setByTheCase(std::string_view name) {
  return name == "test.kind" || name == "specimen.width" || name == "specimen.height" ||
         name == "specimen.diameter" || name == "specimen.particle_size" || name == "specimen.outline" ||
         name == "output.every" || name == "run.max_steps" || name == "run.threads";
}

// The --set arguments of one random config of `kind`.
std::vector<std::string> randomOverrides(TestKind kind, Rng& rng) {
  std::vector<std::string> set;
  set.push_back("test.kind=\"" + std::string(testKindName(kind)) + "\"");
  const double width = uniform(rng, 0.01, 0.1), height = uniform(rng, 0.01, 0.1);
  const double side = kind == TestKind::Brazilian ? width : std::min(width, height);
  const double particleSize = side / uniform(rng, 1.5, 18.0);
  if (kind == TestKind::Brazilian) {
    set.push_back("specimen.diameter=" + tomlNumber(width));
  } else if ((kind == TestKind::Compression || kind == TestKind::Tension) && chance(rng, 0.2)) {
    // a concave outline: an L of the drawn width and height
    const double w = width, h = height;
    char text[256];
    std::snprintf(text, sizeof text, "specimen.outline=[[0.0, 0.0], [%.6g, 0.0], [%.6g, %.6g], [%.6g, %.6g], [%.6g, %.6g], [0.0, %.6g]]",
                  w, w, 0.5 * h, 0.5 * w, 0.5 * h, 0.5 * w, h, h);
    set.push_back(text);
  } else {
    set.push_back("specimen.width=" + tomlNumber(width));
    set.push_back("specimen.height=" + tomlNumber(height));
  }
  set.push_back("specimen.particle_size=" + tomlNumber(particleSize));
  set.push_back("output.every=1");
  const SimulationParameters defaults;
  for (const ConfigKey& key : configKeys()) {
    if (setByTheCase(key.name) || !key.appliesTo(kind) || !key.appliesToDimensions(2) || !chance(rng, 0.06)) continue;
    SimulationParameters p = defaults;
    const ConfigField field = key.field(p);
    std::string value;
    std::visit(
        [&](auto* f) {
          using T = std::remove_pointer_t<decltype(f)>;
          if constexpr (std::is_same_v<T, double>) {
            value = tomlNumber(randomNumber(key.range, *f, rng));
          } else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint64_t> || std::is_same_v<T, int>) {
            const double v = randomNumber(key.range, static_cast<double>(*f), rng);
            value = std::to_string(static_cast<long long>(std::clamp(std::round(v), -1e12, 1e12)));
          } else if constexpr (std::is_same_v<T, Vec2>) {
            const double g = randomNumber(key.range, 10.0, rng);
            value = "[" + tomlNumber(chance(rng, 0.5) ? 0.0 : g) + ", " + tomlNumber(-g) + "]";
          } else if constexpr (std::is_same_v<T, std::vector<Vec2>>) {
            // the outline is drawn above
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            // a loading path of one to three targets within 0.1 mm (inside the default travel
            // limit), one in ten of them negative (refused)
            const int targets = 1 + static_cast<int>(rng() % 3);
            for (int t = 0; t < targets; ++t) {
              const double target = uniform(rng, 0.0, 1e-4);
              value += (t == 0 ? "[" : ", ") + tomlNumber(chance(rng, 0.1) ? -target : target);
            }
            value += "]";
          } else {
            const auto names = namedValues(static_cast<const T*>(nullptr));
            value = "\"" + std::string(names[rng() % names.size()].name) + "\"";
          }
        },
        field);
    if (!value.empty()) set.push_back(std::string(key.name) + "=" + value);
  }
  return set;
}

std::string described(const std::vector<std::string>& set) {
  std::string text;
  for (const std::string& s : set) text += " --set '" + s + "'";
  return text;
}

constexpr TestKind kKinds[] = {TestKind::Compression, TestKind::Brazilian, TestKind::Bending, TestKind::Tension,
                               TestKind::Biaxial};

// Case c of a stream: the kinds in turn, `maxSteps` time steps at most.
RunRequest randomRequest(int c, std::int64_t maxSteps, Rng& rng) {
  RunRequest request;
  request.config = "random.toml";
  request.configText = "[run]\nmax_steps = " + std::to_string(maxSteps) + "\n";
  request.overrides = randomOverrides(kKinds[c % std::size(kKinds)], rng);
  return request;
}

TEST(CheckThenRun, EveryAcceptedConfigBuildsItsTestAndSteps) {
  Rng rng(20261224);
  constexpr int kCases = 200;
  int accepted = 0;
  for (int c = 0; c < kCases; ++c) {
    const RunRequest request = randomRequest(c, 100, rng);
    SimulationParameters parameters;
    Specimen specimen;
    std::string error;
    if (!checkRunInput(request, &parameters, &specimen, &error)) {
      EXPECT_FALSE(error.empty());
      EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
      if (std::getenv("POLYCRACK_SHOW_REFUSALS")) std::printf("%s\n", error.c_str());
      continue;
    }
    ++accepted;
    SCOPED_TRACE("case " + std::to_string(c) + ":" + described(request.overrides));
    std::optional<LabTest> test;
    ASSERT_TRUE(buildLabTest(request.config, parameters, specimen, &test, &error)) << error;
    EXPECT_NO_THROW(test->advance());
    EXPECT_GE(test->system().stepCount, 1);
  }
  // The draws reach the tests: most configs are valid, and some refused.
  EXPECT_GE(accepted, kCases / 3);
  EXPECT_LT(accepted, kCases);
}

TEST(CheckThenRun, EveryAcceptedConfigRunsToStatusDoneOrUnstable) {
  Rng rng(7);
  // The draws reach the tests: at least a quarter of 30 configs valid (9 are with this stream; each
  // key of the table is a draw that can be refused, so the valid share falls as the table grows).
  constexpr int kCases = 30;
  testing::TempDir dir("check_then_run", "whole");
  int ran = 0;
  for (int c = 0; c < kCases; ++c) {
    RunRequest request = randomRequest(c, 3, rng);
    request.out = dir.path() / ("case" + std::to_string(c));
    SimulationParameters parameters;
    Specimen specimen;
    std::string error;
    const bool checked = checkRunInput(request, &parameters, &specimen, &error);
    SCOPED_TRACE("case " + std::to_string(c) + ":" + described(request.overrides));
    RunHooks hooks;
    hooks.control.plots = false;
    RunReport report;
    EXPECT_NO_THROW(report = runConfig(request, hooks));
    if (!checked) {
      EXPECT_EQ(report.status, kRunBadInput);
      EXPECT_EQ(report.error, error) << "run refuses with check's line";
      EXPECT_FALSE(std::filesystem::exists(request.out)) << "nothing written";
      continue;
    }
    ++ran;
    EXPECT_TRUE(report.status == kRunDone || report.status == kRunUnstable) << report.status << ": " << report.error;
  }
  EXPECT_GE(ran, kCases / 4);
}

}  // namespace
}  // namespace polycrack

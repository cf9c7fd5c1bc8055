// The laboratory points of the validation (scripts/validation_lab.py through `scripts/validate
// --suite lab --plots-only`, docs/validation.md) on case directories written here, whose numbers
// give each point in closed form: f_t / f_c, f_t / f_ct,sp, G_F against 73 f_cm^0.18 (fib Model
// Code 2010), the biaxial ratios against Kupfer & Gerstle's (1 + 3.65 alpha) / (1 + alpha)^2, and
// the crack coverage of a straight split (every bin of the diameter) and of crushing under the
// strips (the two end bins of ten) — to 1e-12 relative, with the verdicts. Skipped when
// /usr/bin/python3 lacks matplotlib.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

void writeCase(const fs::path& cases, const std::string& name, const nlohmann::json& summary,
               const std::string& breaksRows = "") {
  fs::create_directories(cases / name);
  nlohmann::json s = summary;
  s["end_reason"] = "collapse";
  std::ofstream(cases / name / "summary.json") << s.dump(2);
  std::ofstream(cases / name / "breaks.csv") << "time_s,x_m,y_m,angle_rad,load_N,step,bond,strain\n" << breaksRows;
}

// Break rows at x along the heights y.
std::string breaksAt(double x, std::initializer_list<double> heights) {
  std::string rows;
  for (double y : heights) rows += "0," + std::to_string(x) + "," + std::to_string(y) + ",0,0,0,0,0\n";
  return rows;
}

std::map<std::string, nlohmann::json> pointsOf(const fs::path& out) {
  std::ifstream in(out / "lab_tests.json");
  const nlohmann::json table = nlohmann::json::parse(in);
  std::map<std::string, nlohmann::json> points;
  for (const nlohmann::json& p : table["points"]) points[p["point"].get<std::string>()] = p;
  return points;
}

TEST(ValidationLab, PointsAndVerdictsFromTheCases) {
  testing::TempDir work("validation_lab", "points");
  if (!testing::pythonHasMatplotlib(work.path())) GTEST_SKIP() << "matplotlib missing";
  const fs::path out = work.path() / "lab", cases = out / "cases";
  const double fc = 40e6, ft = 3e6, fsp = 3.5e6, gf = 130.0;
  writeCase(cases, "compression", {{"strength_Pa", fc}});
  writeCase(cases, "tension", {{"strength_Pa", ft}});
  // A disc of 0.1 m crushed under its strips: breaks at the ends of the diameter only.
  writeCase(cases, "brazilian", {{"strength_Pa", fsp}, {"config", {{"specimen", {{"diameter", 0.1}}}}}},
            breaksAt(0.05, {0.012, 0.013, 0.088}) + breaksAt(0.02, {0.5}));
  // A beam 0.2 x 0.05, notch 0.01: a straight crack from the notch tip (0.01) to 0.9 h (0.045).
  writeCase(cases, "bending",
            {{"fracture_energy_J_m2", gf},
             {"config", {{"specimen", {{"width", 0.2}, {"height", 0.05}, {"notch_depth", 0.01}}}}}},
            breaksAt(0.101, {0.0115, 0.0150, 0.0185, 0.0220, 0.0255, 0.0290, 0.0325, 0.0360, 0.0395, 0.0430}));
  writeCase(cases, "biaxial_0.0", {{"strength_Pa", 1.02 * fc}});
  writeCase(cases, "biaxial_0.5", {{"strength_Pa", 1.25 * fc}});
  writeCase(cases, "biaxial_1.0", {{"strength_Pa", 2.0 * fc}});
  const testing::ProcessResult r = testing::runExecutable(
      {"/usr/bin/python3", POLYCRACK_SOURCE_DIR "/scripts/validate", "--suite", "lab", "--plots-only", "--out",
       work.path().string(), "--images", (work.path() / "images").string()},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;
  std::map<std::string, nlohmann::json> p = pointsOf(out);
  const auto expectPoint = [&](const std::string& name, double measured, double expected, const char* verdict) {
    ASSERT_TRUE(p.count(name)) << name;
    EXPECT_NEAR(p[name]["measured"].get<double>(), measured, 1e-12 * std::abs(measured)) << name;
    EXPECT_NEAR(p[name]["expected"].get<double>(), expected, 1e-12 * std::abs(expected)) << name;
    EXPECT_EQ(p[name]["verdict"], verdict) << name;
  };
  expectPoint("f_t / f_c", ft / fc, 0.3 * std::pow(40.0 - 8.0, 2.0 / 3.0) / 40.0, "within");
  expectPoint("f_t / f_ct,sp", ft / fsp, 0.9, "within");
  expectPoint("G_F", gf, 73.0 * std::pow(40.0, 0.18), "within");
  expectPoint("f_c (alpha = 0) / f_c", 1.02, 1.0, "within");
  expectPoint("f_c (alpha = 0.5) / f_c", 1.25, (1.0 + 3.65 * 0.5) / 2.25, "within");
  expectPoint("f_c (alpha = 1.0) / f_c", 2.0, 4.65 / 4.0, "miss");
  expectPoint("Brazilian: crack along the loaded diameter (covered share)", 0.2, 1.0, "miss");
  expectPoint("bending: crack from the notch tip to the nose (covered share)", 1.0, 1.0, "within");
  EXPECT_TRUE(fs::exists(work.path() / "images" / "lab_tests.png"));
  EXPECT_TRUE(fs::exists(out / "lab_tests.csv"));
}

}  // namespace
}  // namespace polycrack

// The mesostructure's validation points (scripts/validation_meso.py through `scripts/validate
// --suite mesostructure --plots-only`, docs/validation.md) on case directories written here,
// whose series and breaks give each point in closed form: the share of the peak's broken bonds
// broken at 30, 50 and 70 % of the peak, the load fraction where the strain ratio leaves its
// elastic value by 10 %, the platen-friction strength ratio and failure modes, the coefficient of
// variation of five seeds' strengths, and one laboratory point through validation_lab (f_t / f_c),
// to 1e-12 relative, with the verdicts. Skipped when /usr/bin/python3 lacks matplotlib.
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

void writeSummary(const fs::path& dir, nlohmann::json summary) {
  fs::create_directories(dir);
  summary["end_reason"] = "collapse";
  summary["config"] = {{"specimen", {{"width", 0.1}, {"height", 0.1}, {"particle_size", 0.002}}}};
  std::ofstream(dir / "summary.json") << summary.dump(2);
}

// The compression case: rows r = 0 .. 10 with load 10 r kN (the peak, 100 kN, at r = 10, step
// 1000), then 50 kN; strain -1e-4 r; the strain ratio 0.2 up to r = 6 and 0.24 from r = 7 (70 %
// of the peak) on; six breaks at steps 250, 450, 650, 650, 950, 1000 and one after the peak.
void writeCompression(const fs::path& dir, double strength) {
  writeSummary(dir, {{"strength_Pa", strength}, {"peak_stress_Pa", strength}, {"broken_bars_final", 7}});
  std::ofstream series(dir / "series.csv");
  series << "time_s,load_N,stress_Pa,strain_long,strain_ratio,step\n";
  for (int r = 0; r <= 11; ++r) {
    const double load = r <= 10 ? 1e4 * r : 5e4;
    series << r << "," << load << "," << load / 0.01 << "," << -1e-4 * r << "," << (r >= 7 ? 0.24 : 0.2) << ","
           << 100 * r << "\n";
  }
  std::ofstream breaks(dir / "breaks.csv");
  breaks << "time_s,x_m,y_m,angle_rad,load_N,step,bond,strain,phase_pair\n";
  for (int step : {250, 450, 650, 650, 950, 1000, 1100}) breaks << "0,0.05,0.05,0," << 10.0 * step << "," << step << ",0,0,1\n";
}

TEST(ValidationMesostructure, PointsAndVerdictsFromTheCases) {
  testing::TempDir work("validation_meso", "points");
  if (!testing::pythonHasMatplotlib(work.path())) GTEST_SKIP() << "matplotlib missing";
  const fs::path out = work.path() / "mesostructure", cases = out / "concrete" / "cases";
  const double strengths[] = {40e6, 41e6, 39e6, 40e6, 42e6};
  writeCompression(cases / "compression", strengths[0]);
  for (int k = 2; k <= 5; ++k) writeCompression(cases / ("compression_s" + std::to_string(k)), strengths[k - 1]);
  writeSummary(cases / "friction_low", {{"strength_Pa", 30e6}, {"failure_mode", "shear_band"}});
  writeSummary(cases / "friction_high", {{"strength_Pa", 36e6}, {"failure_mode", "cone"}});
  writeSummary(cases / "tension", {{"strength_Pa", 3e6}});
  const testing::ProcessResult r = testing::runExecutable(
      {"/usr/bin/python3", POLYCRACK_SOURCE_DIR "/scripts/validate", "--suite", "mesostructure", "--plots-only",
       "--out", work.path().string(), "--images", (work.path() / "images").string()},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;

  std::ifstream in(out / "mesostructure.json");
  const nlohmann::json table = nlohmann::json::parse(in);
  EXPECT_TRUE(table["homogeneous"].empty()) << "no homogeneous case written";
  std::map<std::string, nlohmann::json> p;
  for (const nlohmann::json& point : table["concrete"]) p[point["point"].get<std::string>()] = point;
  const auto expectPoint = [&](const std::string& name, double measured, const char* verdict) {
    ASSERT_TRUE(p.count(name)) << name;
    EXPECT_NEAR(p[name]["measured"].get<double>(), measured, 1e-12 * std::abs(measured)) << name;
    EXPECT_EQ(p[name]["verdict"], verdict) << name;
  };
  // At 30 % (row 3, step 300) one of the six breaks by the peak; at 50 % two; at 70 % four.
  expectPoint("broken share of the peak's at 30 % of the peak", 1.0 / 6.0, "-");
  expectPoint("broken share of the peak's at 50 % of the peak", 2.0 / 6.0, "within");
  expectPoint("broken share of the peak's at 70 % of the peak", 4.0 / 6.0, "within");
  expectPoint("strain ratio leaves its elastic value by 10 % at load / peak", 0.7, "within");
  expectPoint("f_c (platen friction 0.6) / f_c (0.02)", 1.2, "within");
  ASSERT_TRUE(p.count("failure mode at platen friction 0.02"));
  EXPECT_EQ(p["failure mode at platen friction 0.02"]["measured"], "shear_band");
  EXPECT_EQ(p["failure mode at platen friction 0.02"]["verdict"], "miss");
  EXPECT_EQ(p["failure mode at platen friction 0.6"]["verdict"], "within");
  double mean = 0.0, squares = 0.0;
  for (double s : strengths) mean += s / 5.0;
  for (double s : strengths) squares += (s - mean) * (s - mean);
  expectPoint("coefficient of variation of f_c over 5 seeds", std::sqrt(squares / 4.0) / mean, "within");
  expectPoint("f_t / f_c", 3.0 / 40.0, "within");
  EXPECT_TRUE(fs::exists(work.path() / "images" / "mesostructure.png"));
  EXPECT_TRUE(fs::exists(work.path() / "images" / "mesostructure_curves.png"));
  EXPECT_TRUE(fs::exists(out / "mesostructure.csv"));
  const std::string markdown = testing::readTextFile(out / "mesostructure.md");
  EXPECT_NE(markdown.find("| f_c (platen friction 0.6) / f_c (0.02) | - | 1.2 (within) |"), std::string::npos) << markdown;
}

}  // namespace
}  // namespace polycrack

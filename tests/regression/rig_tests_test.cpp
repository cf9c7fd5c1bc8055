// The laboratory's other tests on the rig (experiments/brazilian, experiments/tension), run
// through the program on small specimens: the kind's channels in series.csv, its nominal
// strength in summary.json from its formula, its end (a tension prism separates), its bodies;
// and the geometry they rest on (the disc's outline, the smallest cross-section).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/experiments/tension.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

nlohmann::json summaryOf(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(RigTests, TensionPrismSeparatesAtItsTensileStrength) {
  testing::TempDir work("rig_tests", "tension");
  const testing::ProcessResult r = testing::runPolycrack(
      {"run", POLYCRACK_SOURCE_DIR "/examples/tension.toml", "--out", (work.path() / "run").string(), "--no-plots",
       "--quiet", "--set", "specimen.width=0.02", "--set", "specimen.height=0.04", "--set",
       "specimen.particle_size=0.0025", "--set", "loading.velocity=1.0", "--set", "output.every=50", "--set",
       "output.vtk_every=0"},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json s = summaryOf(work.path() / "run");
  EXPECT_EQ(s["test"], "tension");
  EXPECT_EQ(s["end_reason"], "separated");
  EXPECT_GT(s["broken_bars_final"].get<int>(), 0);
  // P / (w d): the rectangle's cross-section is its width.
  const double peak = s["peak_load_N"], strength = s["strength_Pa"];
  EXPECT_GT(peak, 0.0);
  EXPECT_NEAR(strength, peak / (0.02 * 0.1), 1e-9 * strength);
  const CsvTable series = readCsvTable(work.path() / "run" / "series.csv");
  for (const char* column : {"time_s", "displacement_m", "load_N", "stress_Pa", "strain_nominal", "load_upper_N",
                             "load_lower_N", "broken_bars", "step"}) {
    EXPECT_LT(series.columnIndex(column), series.columnCount()) << column;
  }
  EXPECT_EQ(series.columnIndex("strain_long"), series.columnCount()) << "no compression gauges in tension";
  // The upper grip moves up: the travel grows, and the load is tensile (positive) before the peak.
  const std::size_t travel = series.columnIndex("displacement_m"), load = series.columnIndex("load_N");
  EXPECT_GT(series.value(series.rowCount() - 1, travel), series.value(0, travel));
  EXPECT_GT(series.value(series.rowCount() / 4, load), 0.0);
}

TEST(RigTests, BrazilianDiscReportsTheSplittingStrength) {
  testing::TempDir work("rig_tests", "brazilian");
  const testing::ProcessResult r = testing::runPolycrack(
      {"run", POLYCRACK_SOURCE_DIR "/examples/brazilian.toml", "--out", (work.path() / "run").string(), "--no-plots",
       "--quiet", "--set", "specimen.diameter=0.04", "--set", "specimen.particle_size=0.004", "--set",
       "loading.velocity=1.0", "--set", "run.max_displacement=0.0006", "--set", "output.vtk_every=0"},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json s = summaryOf(work.path() / "run");
  EXPECT_EQ(s["test"], "brazilian");
  const double peak = s["peak_load_N"], strength = s["strength_Pa"];
  EXPECT_GT(peak, 0.0);
  EXPECT_NEAR(strength, 2.0 * peak / (std::numbers::pi * 0.04 * 0.1), 1e-9 * strength);
  // The resolved config holds the disc's keys and none of the rectangle's.
  EXPECT_EQ(s["config"]["specimen"]["diameter"], 0.04);
  EXPECT_FALSE(s["config"]["specimen"].contains("width"));
  EXPECT_TRUE(s["config"]["loading"].contains("strip_width"));
  EXPECT_FALSE(s["config"]["loading"].contains("grip_length"));
  const CsvTable series = readCsvTable(work.path() / "run" / "series.csv");
  EXPECT_LT(series.columnIndex("sigma_xx_centre_Pa"), series.columnCount());
}

TEST(RigTests, KeyOfAnotherTestIsRefusedWithStatus2) {
  testing::TempDir work("rig_tests", "mismatch");
  const testing::ProcessResult r = testing::runPolycrack(
      {"run", POLYCRACK_SOURCE_DIR "/examples/tension.toml", "--out", (work.path() / "run").string(), "--set",
       "loading.strip_width=0.01"},
      work.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "polycrack: --set loading.strip_width=0.01: loading.strip_width does not apply to test.kind = \"tension\" "
            "(docs/config.md lists the keys of each test)");
  EXPECT_FALSE(fs::exists(work.path() / "run" / "summary.json"));
}

TEST(RigGeometry, DiscOutlineIsInscribedInTheCircleWithVerticesOnTheLoadedDiameter) {
  const double d = 0.1, a = 0.005;
  const std::vector<Vec2> disc = discOutline(d, a);
  ASSERT_EQ(disc.size() % 4, 0u);
  EXPECT_GE(disc.size(), 32u);
  double longest = 0.0;
  bool top = false, bottom = false;
  for (std::size_t k = 0; k < disc.size(); ++k) {
    EXPECT_NEAR(length(disc[k] - Vec2{0.05, 0.05}), 0.05, 1e-15);
    longest = std::max(longest, length(disc[(k + 1) % disc.size()] - disc[k]));
    top = top || (std::abs(disc[k].x - 0.05) < 1e-15 && std::abs(disc[k].y - 0.1) < 1e-15);
    bottom = bottom || (std::abs(disc[k].x - 0.05) < 1e-15 && std::abs(disc[k].y) < 1e-15);
  }
  EXPECT_LE(longest, 0.25 * a * (1.0 + 1e-12));
  EXPECT_TRUE(top);
  EXPECT_TRUE(bottom);
  // The inscribed polygon's area: (n / 2) r^2 sin(2 pi / n), within 1e-3 of the circle's.
  const double n = static_cast<double>(disc.size());
  const double area = signedArea(disc.data(), static_cast<int>(disc.size()));
  EXPECT_NEAR(area, 0.5 * n * 0.0025 * std::sin(2.0 * std::numbers::pi / n), 1e-15);
  EXPECT_NEAR(area / (std::numbers::pi * 0.0025), 1.0, 1e-3);
}

TEST(RigGeometry, SmallestCrossSectionIsTheNeckOfADogBone) {
  // 40 mm wide ends, a 20 mm neck between y = 30 and 50 mm, 80 mm high.
  const std::vector<Vec2> bone{{0, 0},        {0.04, 0},     {0.04, 0.03}, {0.03, 0.03}, {0.03, 0.05},
                               {0.04, 0.05},  {0.04, 0.08},  {0, 0.08},    {0, 0.05},    {0.01, 0.05},
                               {0.01, 0.03},  {0, 0.03}};
  EXPECT_NEAR(smallestCrossSection(bone, 0.01, 0.07), 0.02, 1e-15);
  EXPECT_NEAR(smallestCrossSection(bone, 0.0, 0.02), 0.04, 1e-15);
  EXPECT_NEAR(smallestCrossSection(rectangleOutline(0.05, 0.1), 0.01, 0.09), 0.05, 1e-15);
}

TEST(RigGeometry, TensionGripsHoldTheEndZones) {
  SimulationParameters p;
  p.test.kind = TestKind::Tension;
  p.specimen.width = 0.02;
  p.specimen.height = 0.04;
  p.specimen.particleSize = 0.0025;
  LabTest test(p, generateSpecimen(p.specimen));
  const System& s = test.system();
  const Body& lower = s.bodies[test.bodyIndex(TensionExperiment::kLowerGrip)];
  const Body& upper = s.bodies[test.bodyIndex(TensionExperiment::kUpperGrip)];
  // The end zones two particle sizes deep (the default grip length), and nothing else.
  std::size_t inZones = 0;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    const double y = s.initialPosition[i].y;
    const bool low = y < 0.005, high = y > 0.035;
    inZones += low || high;
    EXPECT_EQ(std::binary_search(lower.gripped.begin(), lower.gripped.end(), i), low) << i;
    EXPECT_EQ(std::binary_search(upper.gripped.begin(), upper.gripped.end(), i), high) << i;
    EXPECT_EQ(s.inverseMass[i] == 0.0, low || high) << i;
  }
  EXPECT_EQ(lower.gripped.size() + upper.gripped.size(), inZones);
  EXPECT_EQ(upper.control.kind, BodyControlKind::Velocity);
  EXPECT_EQ(upper.control.velocity.y, p.loading.velocity);  // upwards
  EXPECT_EQ(lower.control.kind, BodyControlKind::Fixed);
}

}  // namespace
}  // namespace polycrack

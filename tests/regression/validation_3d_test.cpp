// The 3D validation's points (scripts/validation_3d.py through `scripts/validate --suite 3d
// --plots-only`, docs/validation.md) on case directories written here, whose numbers give each
// point in closed form: f_c and its CoV over two seeds, dry / greased, the strain at peak, the
// elastic ratio, the ratio at 80 % over 40 % of the peak and the micro-cracking onset from the
// series, cylinder / cube, f_t / f_c, f_t / f_ct,sp, Richart's k on the held lateral stress (one
// with no peak: a lower bound from the end), Kupfer's ratios (one with no peak) — to 1e-12
// relative, with the verdicts, the wall times and the figure. Skipped when /usr/bin/python3 lacks
// matplotlib. And `--check-only`: every case's config with examples/concrete3d.toml is valid
// (`polycrack check`), and a material the 3D model refuses stops the suite with polycrack's line,
// which names the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

void writeCase(const fs::path& cases, const std::string& name, nlohmann::json summary, double wall) {
  fs::create_directories(cases / name);
  if (!summary.contains("end_reason")) summary["end_reason"] = "max_displacement";
  std::ofstream(cases / name / "summary.json") << summary.dump(2);
  std::ofstream(cases / name / "validate_times.json") << nlohmann::json{{"wall_s", wall}}.dump();
}

// A compression series: rows at the stress fractions `f` of `peak`, their strain ratios and
// damaged bond counts.
void writeSeries(const fs::path& cases, const std::string& name, double peak, const std::vector<double>& f,
                 const std::vector<double>& ratio, const std::vector<int>& damaged) {
  std::ofstream out(cases / name / "series.csv");
  out << "stress_Pa,strain_long,strain_ratio,damaged_bonds\n";
  for (std::size_t r = 0; r < f.size(); ++r) {
    out << number(f[r] * peak) << "," << number(-1e-3 * static_cast<double>(r + 1)) << "," << number(ratio[r]) << ","
        << damaged[r] << "\n";
  }
}

TEST(Validation3D, PointsVerdictsAndWallTimesFromTheCases) {
  testing::TempDir work("validation_3d", "points");
  if (!testing::pythonHasMatplotlib(work.path())) GTEST_SKIP() << "matplotlib missing";
  const fs::path out = work.path() / "3d", cases = out / "cases";
  const double g1 = 32e6, g2 = 36e6, d1 = 38e6, d2 = 40e6, cylinder = 30e6;
  const double ft = 3.1e6, fsp = 3.6e6, gf = 140.0, p = 3.2e6;
  const std::vector<double> f{0.2, 0.4, 0.6, 0.8, 1.0, 0.9};
  writeCase(cases, "cube_greased_s1", {{"strength_Pa", g1}, {"strain_at_peak", -2.0e-3}, {"elastic_strain_ratio", 0.18}},
            10.0);
  writeSeries(cases, "cube_greased_s1", g1, f, {0.2, 0.2, 0.21, 0.21, 0.3, 0.5}, {0, 0, 3, 9, 40, 80});
  writeCase(cases, "cube_greased_s2", {{"strength_Pa", g2}, {"strain_at_peak", -2.4e-3}, {"elastic_strain_ratio", 0.20}},
            11.0);
  writeSeries(cases, "cube_greased_s2", g2, f, {0.2, 0.2, 0.2, 0.2, 0.4, 0.6}, {0, 2, 3, 9, 40, 80});
  writeCase(cases, "cube_dry_s1", {{"strength_Pa", d1}}, 12.0);
  writeCase(cases, "cube_dry_s2", {{"strength_Pa", d2}}, 13.0);
  writeCase(cases, "cylinder_dry_s1", {{"strength_Pa", cylinder}}, 14.0);
  writeCase(cases, "tension", {{"strength_Pa", ft}, {"end_reason", "separated"}}, 15.0);
  writeCase(cases, "brazilian", {{"strength_Pa", fsp}, {"end_reason", "collapse"}}, 16.0);
  writeCase(cases, "bending", {{"fracture_energy_J_m2", gf}, {"end_reason", "collapse"}}, 17.0);
  writeCase(cases, "triaxial_0.1",
            {{"strength_Pa", g1 + 4.2 * p}, {"stress_x_at_peak_Pa", 0.9 * p}, {"stress_z_at_peak_Pa", 1.1 * p}}, 18.0);
  writeCase(cases, "biaxial_1.0", {{"strength_Pa", 1.2 * g1}, {"peak_reached", true}}, 19.0);
  writeCase(cases, "biaxial_0.5",
            {{"strength_Pa", 9.0 * g1}, {"peak_reached", false}, {"stress_at_end_Pa", 1.5 * g1},
             {"end_reason", "no_peak_by_max_strain"}},
            20.0);
  // no peak by the strain limit: a lower bound from the stresses at the end
  writeCase(cases, "triaxial_0.2",
            {{"stress_at_end_Pa", g1 + 2.0 * p}, {"stress_x_at_end_Pa", p}, {"stress_z_at_end_Pa", p},
             {"peak_reached", false}, {"end_reason", "no_peak_by_max_strain"}},
            21.0);
  // not finished: left out of the points and the times
  writeCase(cases, "cylinder_dry_s2", {{"strength_Pa", 1e9}, {"end_reason", "running"}}, 99.0);
  // The suite on what is there: its table, its points by name.
  nlohmann::json table;
  std::map<std::string, nlohmann::json> pt;
  const auto rerun = [&] {
    const testing::ProcessResult r = testing::runExecutable(
        {"/usr/bin/python3", POLYCRACK_SOURCE_DIR "/scripts/validate", "--suite", "3d", "--plots-only", "--out",
         work.path().string(), "--images", (work.path() / "images").string()},
        work.path());
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(out / "validation_3d.json");
    table = nlohmann::json::parse(in);
    pt.clear();
    for (const nlohmann::json& x : table["points"]) pt[x["point"].get<std::string>()] = x;
  };
  rerun();
  ASSERT_FALSE(pt.empty());
  const auto expectPoint = [&](const std::string& name, double measured, double expected, const char* verdict) {
    ASSERT_TRUE(pt.count(name)) << name;
    EXPECT_NEAR(pt[name]["measured"].get<double>(), measured, 1e-12 * std::abs(measured)) << name;
    EXPECT_NEAR(pt[name]["expected"].get<double>(), expected, 1e-12 * std::abs(expected)) << name;
    EXPECT_EQ(pt[name]["verdict"], verdict) << name;
  };
  const double fc = 0.5 * (g1 + g2), fcDry = 0.5 * (d1 + d2);
  expectPoint("f_c (greased platens)", fc / 1e6, 37.5, "within");
  expectPoint("strain at peak", 2.2, 2.3, "within");
  expectPoint("elastic strain ratio", 0.19, 0.2, "within");
  // ratio at 80 % over 40 %: 0.21 / 0.2 and 0.2 / 0.2
  expectPoint("strain ratio at 80 % / at 40 % of the peak", 0.5 * (0.21 / 0.2 + 1.0), 1.0, "within");
  // the first damaged row: 0.6 of the peak (seed 1), 0.4 (seed 2)
  expectPoint("micro-cracking onset / peak stress", 0.5, 0.4, "within");
  const double covGreased = 100.0 * std::sqrt(2.0 * 2e6 * 2e6) / fc;  // sample std of two: |a - b| / sqrt 2
  expectPoint("CoV of f_c (greased)", covGreased, 5.0, "miss");
  expectPoint("CoV of f_c (dry)", 100.0 * std::sqrt(2.0 * 1e6 * 1e6) / fcDry, 5.0, "within");
  expectPoint("f_c dry / greased", fcDry / fc, 1.2, "within");
  expectPoint("cylinder / cube (dry)", cylinder / fcDry, 0.8, "within");
  expectPoint("f_t / f_c", ft / fc, 0.085, "within");
  expectPoint("f_t / f_ct,sp", ft / fsp, 0.9, "within");
  expectPoint("triaxial k at p = 0.1 f_c", 4.2, 4.0, "within");
  expectPoint("f_c (alpha = 1.0) / f_c", 1.2, 4.65 / 4.0, "within");
  expectPoint("f_c (alpha = 0.5) / f_c (no peak: stress at the end)", 1.5, 2.825 / 2.25, "miss");
  expectPoint("triaxial k at p = 0.2 f_c (no peak: a lower bound)", 2.0, 4.0, "miss");
  expectPoint("G_F", gf, 73.0 * std::pow(fc / 1e6, 0.18), "within");
  EXPECT_EQ(pt["cylinder / cube (dry)"]["seeds"], 1) << "an unfinished case counts in no point";
  EXPECT_EQ(table["wall_s"].size(), 12u);
  EXPECT_NEAR(table["total_wall_s"].get<double>(), 10.0 + 11 + 12 + 13 + 14 + 15 + 16 + 17 + 18 + 19 + 20 + 21, 1e-9);
  EXPECT_TRUE(fs::exists(work.path() / "images" / "validation_3d.png"));
  EXPECT_TRUE(fs::exists(out / "validation_3d.csv"));

  // A series that has fallen 10 % from its largest row by the end has peaked there (the run
  // policy's 0.7 not reached): k from that row's axial and lateral stresses; 4 % is no peak.
  const auto confinedSeries = [&](double drop) {
    std::ofstream series(cases / "triaxial_0.2" / "series.csv");
    series << "stress_Pa,stress_x_Pa,stress_z_Pa,strain_long\n"
           << number(g1) << "," << number(0.5 * p) << "," << number(0.5 * p) << ",-0.001\n"
           << number(g1 + 3.8 * 1.2 * p) << "," << number(1.1 * p) << "," << number(1.3 * p) << ",-0.002\n"
           << number((1.0 - drop) * (g1 + 3.8 * 1.2 * p)) << "," << number(p) << "," << number(p) << ",-0.003\n";
  };
  confinedSeries(0.10);
  rerun();
  expectPoint("triaxial k at p = 0.2 f_c", 3.8, 4.0, "within");
  confinedSeries(0.04);
  rerun();
  expectPoint("triaxial k at p = 0.2 f_c (no peak: a lower bound)", 2.0, 4.0, "miss");
}

TEST(Validation3D, CheckOnlyPassesTheConcreteAndStopsAtARefusedMaterial) {
  testing::TempDir work("validation_3d", "check");
  const auto check = [&](const std::string& material) {
    return testing::runExecutable({"/usr/bin/python3", POLYCRACK_SOURCE_DIR "/scripts/validate", "--suite", "3d",
                                   "--check-only", "--binary", testing::kPolycrackBinary, "--material3d", material,
                                   "--out", work.path().string()},
                                  work.path());
  };
  const testing::ProcessResult good = check(POLYCRACK_SOURCE_DIR "/examples/concrete3d.toml");
  EXPECT_EQ(good.status, 0) << good.err;
  EXPECT_NE(good.out.find("every case's config is valid"), std::string::npos) << good.out;
  const fs::path bad = work.path() / "bad3d.toml";
  std::ofstream(bad) << "[specimen]\ndimensions = 3\nparticle_size = 0.0125\n[bonds]\nfailure = \"surface\"\n"
                        "tensile_strength = -1.0\n";
  const testing::ProcessResult refused = check(bad.string());
  EXPECT_NE(refused.status, 0);
  EXPECT_NE(refused.err.find("bonds.tensile_strength"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(work.path() / "3d" / "cases")) << "nothing ran";
}

}  // namespace
}  // namespace polycrack

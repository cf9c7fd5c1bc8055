// End to end through the run layer (run/run_request runConfig, as `polycrack run`): the compression
// test of a 3D cube of 216 polyhedra (3 cm, 5 mm cells) between frictionless platens, to past its
// peak (low break limits, so that the peak comes early):
//  - the outputs of a 3D run: series.csv with the plane compression's channels and strain_lat_x,
//    strain_lat_z; breaks.csv with z_m; summary.json with dimensions 3, a positive strength and
//    the peak reached;
//  - the elastic slope of stress against the band-gauge strain (summary.json's youngs_modulus_Pa:
//    10-40 % of the strength before the first break) is the rigid-body-spring lattice's modulus (Bolander and Saito 1998, Elias
//    2017: E = E_n (2 + 3 alpha') / (4 + alpha')), where a pressed bonded face carries its bond's
//    normal spring E0 A / L0 and its contact k A / l in parallel (E_n = E0 + k with l = L0, alpha' =
//    alpha E0 / E_n); and the elastic strain ratio of the lateral gauges is its Poisson ratio
//    (1 - alpha') / (4 + alpha');
//  - the same bits on 1 and 2 threads: series.csv and breaks.csv of a 1-thread run stopped at step
//    800 (after the first breaks) are the first rows of the 2-thread run's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/run/run_request.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

const char* kConfig = R"(
[specimen]
dimensions = 3
width = 0.03
height = 0.03
depth = 0.03
particle_size = 0.005
seed = 4
[bonds]
stiffness = 1.75e10
max_strain = 0.0005
max_rotation = 0.0005
[material]
contact_stiffness = 4.375e9
[loading]
velocity = 0.25
platen_friction = 0.0
[run]
time_step_safety = 0.5
max_displacement = 3.6e-5
[output]
every = 25
vtk_every = 0
)";

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

// The columns of a CSV by name.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == name) return k;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Table readTable(const fs::path& file) {
  const std::vector<std::string> text = lines(file);
  Table t;
  if (text.empty()) return t;
  t.names = split(text[0]);
  for (std::size_t r = 1; r < text.size(); ++r) {
    std::vector<double> row;
    for (const std::string& cell : split(text[r])) row.push_back(std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

RunReport run(const fs::path& out, int threads, std::vector<std::string> overrides = {}) {
  RunRequest request;
  request.config = "cube3d_test.toml";
  request.configText = kConfig;
  request.out = out;
  request.threads = threads;
  request.overrides = std::move(overrides);
  RunHooks hooks;
  hooks.control.plots = false;
  return runConfig(request, hooks);
}

TEST(Compression3DRun, ReachesItsPeakWithTheLatticeModulusOnAnyThreadCount) {
  testing::TempDir work("compression3d", "run");
  const fs::path two = work.path() / "two";
  const RunReport report = run(two, 2);
  ASSERT_EQ(report.status, kRunDone) << report.error;
  EXPECT_EQ(report.figures.endReason, "max_displacement");

  std::ifstream in(two / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["dimensions"], 3);
  EXPECT_EQ(summary["test"], "compression");
  EXPECT_EQ(summary["particles"], 216);
  EXPECT_TRUE(summary["peak_reached"].get<bool>()) << "the load fell below 70 % of its peak with bonds broken";
  const double strength = summary["strength_Pa"].get<double>();
  EXPECT_GT(strength, 0.0);
  EXPECT_LT(summary["strain_at_peak"].get<double>(), 0.0);
  EXPECT_GT(summary["broken_bars_at_peak"].get<int>(), 0);
  EXPECT_TRUE(summary.contains("elastic_strain_ratio"));

  const Table series = readTable(two / "series.csv");
  for (const char* name : {"time_s", "displacement_m", "load_N", "stress_Pa", "strain_long", "strain_lat",
                           "strain_ratio", "broken_bars", "kinetic_energy_J", "contacts", "step", "load_lower_N",
                           "strain_long_platen", "load_upper_N", "strain_lat_x", "strain_lat_z"}) {
    EXPECT_NE(std::find(series.names.begin(), series.names.end(), name), series.names.end()) << name;
  }
  const Table breaks = readTable(two / "breaks.csv");
  EXPECT_EQ(breaks.names, (std::vector<std::string>{"time_s", "x_m", "y_m", "z_m", "load_N", "step", "bond"}));
  EXPECT_EQ(breaks.rows.size(), summary["broken_bars_final"].get<std::size_t>());

  // The elastic fit of summary.json (the plane calibration's: 10-40 % of the strength, before the
  // first break, reports/compression3d_report) against the lattice's constants.
  const double e0 = 1.75e10, k = 4.375e9, alpha = 0.25;
  const double en = e0 + k, alphaEffective = alpha * e0 / en;
  const double modulus = en * (2.0 + 3.0 * alphaEffective) / (4.0 + alphaEffective);
  const double poisson = (1.0 - alphaEffective) / (4.0 + alphaEffective);
  ASSERT_GE(summary["elastic_fit_rows"].get<int>(), 4);
  const double measured = summary["youngs_modulus_Pa"].get<double>();
  const double ratio = summary["elastic_strain_ratio"].get<double>();
  std::printf("3D cube: E %.4g Pa (lattice %.4g), elastic strain ratio %.3f (lattice %.3f), strength %.4g Pa\n",
              measured, modulus, ratio, poisson, strength);
  // 10 %: the pressed-specimen test of the 3D engine measured this network 1.14 times the formula
  // with the platens' compliance (tests/physics/system3d_slow_test.cpp: cut cells at the faces,
  // bodies at the centroids); the band gauges leave the platens out, and the run's strain rate
  // (8 / s) leaves a wave of a few per cent in them. Measured 0.97 and 0.202.
  EXPECT_NEAR(measured / modulus, 1.0, 0.10);
  EXPECT_NEAR(ratio, poisson, 0.03);

  // 1 thread to step 800 (past the first breaks): the 2-thread run's first rows, bit for bit.
  const fs::path one = work.path() / "one";
  ASSERT_EQ(run(one, 1, {"run.max_steps=800"}).status, kRunDone);
  const std::vector<std::string> seriesOne = lines(one / "series.csv"), seriesTwo = lines(two / "series.csv");
  ASSERT_EQ(seriesOne.size(), 1u + 800u / 25u);
  ASSERT_LT(seriesOne.size(), seriesTwo.size());
  for (std::size_t r = 0; r < seriesOne.size(); ++r) ASSERT_EQ(seriesOne[r], seriesTwo[r]) << "series row " << r;
  const std::vector<std::string> breaksOne = lines(one / "breaks.csv"), breaksTwo = lines(two / "breaks.csv");
  EXPECT_GT(breaksOne.size(), 1u) << "bonds broke before step 800";
  ASSERT_LE(breaksOne.size(), breaksTwo.size());
  for (std::size_t r = 0; r < breaksOne.size(); ++r) ASSERT_EQ(breaksOne[r], breaksTwo[r]) << "break " << r;
}

}  // namespace
}  // namespace polycrack

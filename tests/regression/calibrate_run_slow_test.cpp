// End to end: `polycrack calibrate` on a coarse, fast config: the outputs exist and parse, the
// JSON carries every documented key and agrees with the CSV series and the Brazilian formula.
// About 5-10 s (both virtual tests to collapse): labelled `slow` (tests/CMakeLists.txt), so the
// sanitizer build of CI leaves it out; bad input: calibrate_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <utility>
#include <nlohmann/json.hpp>

#include "polycrack/formats/csv_writer.hpp"
#include "support/process.hpp"
#include "support/run_outputs.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

// The config is testing::kFastCalibrationConfig (support/run_outputs.hpp): 400 particles in the
// compression square, about 700 in the disc; a few seconds for both tests.
void checkEveryOutputAndTheTable(const fs::path& dir, const testing::ProcessResult& result) {
  for (const char* name : {"calibration.json", "calibration_compression.csv", "calibration_brazilian.csv"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  for (const char* text : {"Young's modulus E", "GPa", "Poisson-like ratio nu", "compressive strength f_c", "MPa",
                           "strain at peak", "tensile strength f_t"}) {
    EXPECT_NE(result.out.find(text), std::string::npos) << text << "\n" << result.out;
  }
}

void checkJsonKeysAndSeries(const fs::path& dir) {
  const nlohmann::json j = testing::readJsonFile(dir / "calibration.json");
  for (const char* key : {"youngs_modulus_Pa", "youngs_modulus_platen_Pa", "poisson_ratio", "strain_ratio_rve",
                          "compressive_strength_Pa", "compressive_peak_reached", "strain_at_peak",
                          "strain_at_peak_platen", "tensile_strength_Pa", "tensile_peak_reached", "strain_rate_per_s",
                          "elastic_fit", "compression_test", "brazilian_test", "quasi_static_min_transit_times",
                          "verdicts", "config"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // Physical sanity, not calibration targets (the defaults may change): E above 1 GPa, a
  // positive ratio below 1 (a bar lattice gives about 0.6), both peaks reached, f_c > f_t.
  EXPECT_GT(j["youngs_modulus_Pa"].get<double>(), 1e9);
  EXPECT_GT(j["poisson_ratio"].get<double>(), 0.0);
  EXPECT_LT(j["poisson_ratio"].get<double>(), 1.0);
  EXPECT_TRUE(j["compressive_peak_reached"].get<bool>());
  EXPECT_TRUE(j["tensile_peak_reached"].get<bool>());
  EXPECT_GT(j["compressive_strength_Pa"].get<double>(), j["tensile_strength_Pa"].get<double>());
  EXPECT_TRUE(j["verdicts"].is_array());
  for (const nlohmann::json& v : j["verdicts"]) EXPECT_NE(v["kind"], "unstable") << v;
  EXPECT_DOUBLE_EQ(j["strain_rate_per_s"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(j["compression_test"]["width_m"].get<double>(), 0.1);

  // The peak is the largest load_N of the series (the run's own definition, channel load_N): f_c is
  // it over the side d = 0.1 x 0.1 m^2, f_t = 2 P_max / (pi D d) with D = 30 a = 0.15 m; load_N
  // is the mean of the two platens' columns.
  const auto peakOf = [](const CsvTable& t) {
    const std::size_t load = t.columnIndex("load_N"), upper = t.columnIndex("load_upper_N"),
                      lower = t.columnIndex("load_lower_N");
    double peak = -INFINITY;
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
      peak = std::max(peak, t.value(r, load));
      EXPECT_NEAR(t.value(r, load), 0.5 * (t.value(r, upper) + t.value(r, lower)), 1e-12 * std::abs(t.value(r, load)));
    }
    return peak;
  };
  const CsvTable compression = readCsvTable(dir / "calibration_compression.csv");
  const CsvTable brazilian = readCsvTable(dir / "calibration_brazilian.csv");
  const double fc = j["compressive_strength_Pa"].get<double>(), ft = j["tensile_strength_Pa"].get<double>();
  EXPECT_NEAR(fc, peakOf(compression) / (0.1 * 0.1), 1e-12 * fc);
  EXPECT_DOUBLE_EQ(j["brazilian_test"]["diameter_m"].get<double>(), 0.15);
  EXPECT_NEAR(ft, 2.0 * peakOf(brazilian) / (std::numbers::pi * 0.15 * 0.1), 1e-12 * ft);
  EXPECT_EQ(j["config"]["specimen"]["particle_size"].get<double>(), 0.005);
}

// One run, several checks (ctest runs each TEST in its own process: one test, one simulation).
TEST(CalibrateCommand, CoarseConfig) {
  testing::TempDir dir("regression", "calibrate");
  std::ofstream(dir.path() / "coarse.toml") << testing::kFastCalibrationConfig;
  const testing::ProcessResult r =
      testing::runPolycrack({"calibrate", "coarse.toml", "--out", "cal", "--threads", "1"}, dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  // 20 /s on 10 cm: the compression peak comes after a few transit times of the elastic wave.
  EXPECT_NE(r.err.find("warning: the compression test is not quasi-static"), std::string::npos) << r.err;
  {
    SCOPED_TRACE("outputs and table");
    checkEveryOutputAndTheTable(dir.path() / "cal", r);
  }
  {
    SCOPED_TRACE("JSON keys and series");
    checkJsonKeysAndSeries(dir.path() / "cal");
  }
}

}  // namespace
}  // namespace polycrack

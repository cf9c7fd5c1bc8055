// scripts/plot_run.py: the three plots from a synthetic series.csv / breaks.csv, and a one-line
// error for missing input (skipped when /usr/bin/python3 lacks matplotlib).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "polycrack/io/formats/csv_writer.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

// prefix of this file's temporary directories
class TempDir : public testing::TempDir {
 public:
  explicit TempDir(const std::string& name) : testing::TempDir("io_plot", name) {}
};

bool pythonHasMatplotlib() {
  static const bool available = testing::pythonHas("matplotlib, numpy");
  return available;
}

using testing::readText;

// Runs the script on `runDir`; returns its exit status, stderr in `errors`.
int plotRun(const fs::path& runDir, std::string* errors) {
  const fs::path script = fs::path(POLYCRACK_SOURCE_DIR) / "scripts" / "plot_run.py";
  const testing::ProcessResult r = testing::runExecutable({"/usr/bin/python3", script.string(), runDir.string()}, runDir);
  *errors = r.err;
  return r.status;
}

// A compression test in miniature: linear rise to a 40 MPa peak at 2.2 per mille, then softening;
// strain ratio 0.18 up to 80 % of the peak, then rising.
void writeSyntheticRun(const fs::path& dir, bool withRve) {
  std::vector<std::string> columns{"time_s", "displacement_m", "load_N", "stress_Pa", "strain_long", "strain_lat",
                                   "strain_ratio", "broken_bars", "kinetic_energy_J", "contacts"};
  if (withRve) columns.push_back("strain_ratio_rve");
  CsvTable series(columns);
  CsvTable breaks({"time_s", "x_m", "y_m", "angle_rad", "load_N"});
  const double area = 0.1 * 0.1, peakStrain = 2.2e-3, peakStress = 40e6;
  int broken = 0;
  for (int i = 0; i <= 120; ++i) {
    const double strain = 3.3e-3 * i / 120.0, time = strain * 0.1 / 0.1;
    const double x = strain / peakStrain;
    const double stress = peakStress * (x <= 1.0 ? x * (2.0 - x) : std::max(0.2, 1.0 - 2.0 * (x - 1.0)));
    const double level = stress / peakStress;
    const double ratio = x <= 1.0 && level < 0.8 ? 0.18 : 0.18 + 0.8 * (level < 0.8 ? 1.0 : (level - 0.8) / 0.2);
    const int newBreaks = x < 0.5 ? 0 : static_cast<int>(20 * x);
    for (int b = 0; b < newBreaks; ++b) breaks.addRow({time, 0.05 + 0.001 * b, 0.05, 0.3 * b, -stress * area});
    broken += newBreaks;
    std::vector<double> row{time, strain * 0.1, -stress * area, -stress, -strain, ratio * strain, ratio, double(broken),
                            1e-3 * x, 9000.0 + i};
    if (withRve) row.push_back(ratio * 0.95);
    series.addRow(row);
  }
  series.writeAtomically(dir / "series.csv");
  breaks.writeAtomically(dir / "breaks.csv");
}

void expectPng(const fs::path& file) {
  ASSERT_TRUE(fs::exists(file)) << file;
  EXPECT_EQ(readText(file).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file;
  EXPECT_GT(fs::file_size(file), 10000u) << file;
}

TEST(ioPlot, WritesTheThreePlots) {
  if (!pythonHasMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  for (bool withRve : {false, true}) {
    const TempDir scratch(withRve ? "rve" : "plain");
  const fs::path& dir = scratch.path();
    writeSyntheticRun(dir, withRve);
    std::string errors;
    ASSERT_EQ(plotRun(dir, &errors), 0) << errors;
    for (const char* name : {"stress_strain.png", "strain_ratio.png", "damage.png"}) expectPng(dir / "pictures" / name);
    for (const auto& entry : fs::directory_iterator(dir / "pictures")) {
      EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
    }
  }
}

TEST(ioPlot, MissingInputIsAOneLineError) {
  if (!pythonHasMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  const TempDir scratch("missing");
  const fs::path& dir = scratch.path();
  std::string errors;
  EXPECT_EQ(plotRun(dir, &errors), 2);
  EXPECT_EQ(errors, "plot_run.py: " + (dir / "series.csv").string() + ": missing\n");
  std::ofstream(dir / "series.csv") << "time_s,load_N\n0,1\n";
  EXPECT_EQ(plotRun(dir, &errors), 2);
  EXPECT_NE(errors.find("missing column(s) displacement_m"), std::string::npos) << errors;
  EXPECT_FALSE(fs::exists(dir / "pictures"));
}

}  // namespace
}  // namespace polycrack

// End to end: `polycrack run` on a small specimen to collapse; the outputs exist, parse and agree
// with each other, and the elastic branch is linear.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <cstdio>
#include <unistd.h>

#include "polycrack/formats/csv_writer.hpp"
#include "support/process.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;


// A 4 cm x 4 cm specimen of 5 mm particles (64 particles): the full test in a few seconds.
const char* kConfig = R"(
[specimen]
width = 0.04
height = 0.04
particle_size = 0.005
seed = 3
[material]
normal_damping = 1.0e5
tangential_damping = 1.0e5
[bonds]
damping = 1.0e5
[run]
max_displacement = 0.002
[output]
every = 100
vtk_every = 50
)";

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "run" / "summary.json");
  return nlohmann::json::parse(in);
}

void checkEveryOutputExists(const fs::path& dir_, int status_) {
  ASSERT_EQ(status_, 0);
  for (const char* name : {"summary.json", "series.csv", "breaks.csv", "vtk/run.pvd", "vtk/specimen.vtp",
                           "pictures/crack_peak.png", "pictures/crack_collapse.png", "pictures/specimen.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "run" / name)) << name;
  }
  EXPECT_EQ(summary(dir_)["end_reason"], "collapse");
}

void checkSummaryAgreesWithTables(const fs::path& dir_, int status_) {
  ASSERT_EQ(status_, 0);
  const nlohmann::json s = summary(dir_);
  const CsvTable series = readCsvTable(dir_ / "run" / "series.csv");
  const CsvTable breaks = readCsvTable(dir_ / "run" / "breaks.csv");
  // The peak of series.csv is the summary's peak, exactly (the same double, printed round-trip).
  const std::size_t load = series.columnIndex("load_N");
  ASSERT_LT(load, series.columnCount());
  double peak = -INFINITY;
  for (std::size_t r = 0; r < series.rowCount(); ++r) peak = std::max(peak, series.value(r, load));
  EXPECT_EQ(peak, s["peak_load_N"].get<double>());
  EXPECT_EQ(breaks.rowCount(), s["broken_bars_final"].get<std::size_t>());
  const std::size_t broken = series.columnIndex("broken_bars");
  EXPECT_LE(series.value(series.rowCount() - 1, broken), s["broken_bars_final"].get<double>());
  EXPECT_GT(s["broken_bars_final"].get<double>(), 0.0);
}

void checkVtkFramesHaveOneCellPerParticle(const fs::path& dir_, int status_) {
  ASSERT_EQ(status_, 0);
  if (!testing::pythonHas("vtk")) {
    std::printf("python3-vtk9 missing: VTK check skipped\n");
    return;
  }
  const std::size_t particles = summary(dir_)["particles"].get<std::size_t>();
  const fs::path script = dir_ / "count.py";
  std::ofstream(script) << "import sys, vtk\n"
                           "r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()\n"
                           "print(r.GetOutput().GetNumberOfPolys())\n";
  for (const char* frame : {"specimen.vtp", "particles_final.vtp"}) {
    const testing::ProcessResult r =
        testing::runExecutable({"/usr/bin/python3", script.string(), (dir_ / "run" / "vtk" / frame).string()}, dir_);
    ASSERT_EQ(r.status, 0) << frame << ": " << r.err;
    std::size_t cells = 0;
    std::istringstream(r.out) >> cells;
    EXPECT_EQ(cells, particles) << frame;
  }
}

void checkElasticBranchHasConstantSlope(const fs::path& dir_, int status_) {
  // Below 30 % of the peak the specimen is elastic: the slope of stress over longitudinal strain
  // (least squares) on [5 %, 17.5 %] and on [17.5 %, 30 %] of the peak load agree within 5 %.
  // (Below 5 % the loading wave of the sudden platen start still runs through the specimen.)
  ASSERT_EQ(status_, 0);
  const CsvTable series = readCsvTable(dir_ / "run" / "series.csv");
  const std::size_t load = series.columnIndex("load_N"), stress = series.columnIndex("stress_Pa"),
                    strain = series.columnIndex("strain_long");
  const double peak = summary(dir_)["peak_load_N"].get<double>();
  const auto slope = [&](double lo, double hi) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t r = 0; r < series.rowCount(); ++r) {
      if (series.value(r, load) == peak) break;  // the rising branch only
      const double f = series.value(r, load) / peak;
      if (f < lo || f > hi) continue;
      const double x = -series.value(r, strain), y = series.value(r, stress);
      n += 1; sx += x; sy += y; sxx += x * x; sxy += x * y;
    }
    EXPECT_GE(n, 3.0) << "too few rows in [" << lo << ", " << hi << "]";
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  };
  const double lower = slope(0.05, 0.175), upper = slope(0.175, 0.30);
  EXPECT_GT(lower, 0.0);
  EXPECT_NEAR(upper / lower, 1.0, 0.05);
}

// One run, several checks (ctest runs each TEST in its own process: one test, one simulation).
TEST(CompressionRun, SmallSpecimenToCollapse) {
  const fs::path dir = fs::temp_directory_path() / ("polycrack_e2e_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "small.toml") << kConfig;
  const int status =
      testing::runPolycrack({"run", (dir / "small.toml").string(), "--out", (dir / "run").string(), "--quiet"}, dir).status;
  {
    SCOPED_TRACE("outputs exist");
    checkEveryOutputExists(dir, status);
  }
  {
    SCOPED_TRACE("summary agrees with the tables");
    checkSummaryAgreesWithTables(dir, status);
  }
  {
    SCOPED_TRACE("VTK frames");
    checkVtkFramesHaveOneCellPerParticle(dir, status);
  }
  {
    SCOPED_TRACE("elastic branch");
    checkElasticBranchHasConstantSlope(dir, status);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polycrack

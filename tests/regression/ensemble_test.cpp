// `polycrack ensemble` (issue 8): under `mpirun -n 2` the realisations equal the same runs made
// one by one with `polycrack run`, bit for bit; a restarted ensemble skips what is done and ends
// with the aggregates of an uninterrupted one; a failing realisation is recorded with its status;
// statistics.csv agrees with realisations.csv; the crack map of an ensemble of one is that run's
// broken-bar map; plot_ensemble.py draws its pictures. Small runs: a 4 cm specimen of 5 mm
// particles (64), 0.2 mm of platen travel (past the first breaks of every seed: 54, 60 and 6 broken
// bonds for seeds 1-3 with the Timoshenko default; 0.15 mm broke none).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/analysis/crack_pattern_distance.hpp"
#include "polycrack/reports/crack_report.hpp"
#include "support/ensemble_runs.hpp"
#include "support/process.hpp"
#include "support/time_limit.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;
using testing::expectSameRun;
using testing::kMpirun;
using testing::mpirunAvailable;
using testing::readCells;
using testing::readTextFile;
using testing::reproducibleSummary;
using testing::runPolycrack;
using testing::setMpirunEnvironment;

const char* kSmallConfig = R"([specimen]
width = 0.04
height = 0.04
particle_size = 0.005
seed = 1
[run]
max_displacement = 0.0002
[output]
every = 200
vtk_every = 0
checkpoint_every = 0
)";

class EnsembleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    work_ = fs::temp_directory_path() / ("polycrack_ensemble_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
    std::ofstream(work_ / "small.toml") << kSmallConfig;
  }
  void TearDown() override {
    std::error_code ignored;
    if (!HasFailure()) fs::remove_all(work_, ignored);
  }
  fs::path work_;
};

TEST_F(EnsembleTest, UnderMpirunTwoRanksEqualsSeparateRunsBitForBit) {
  if (!mpirunAvailable()) GTEST_SKIP() << "mpirun not found (openmpi-bin)";
  setMpirunEnvironment();
  const testing::ProcessResult r =
      testing::runExecutable({kMpirun, "-n", "2", "--oversubscribe", "-x", "ASAN_OPTIONS", testing::kPolycrackBinary,
                              "ensemble", "small.toml", "--seeds", "1-4", "--out", "ens", "--threads", "1", "--no-plots"},
                             work_);
  const std::string log = r.out + r.err;
  if (log.find("built without MPI") != std::string::npos) GTEST_SKIP() << "polycrack built with POLYCRACK_MPI=OFF";
  ASSERT_EQ(r.status, 0) << log;
  EXPECT_NE(log.find("MPI, 2 processes"), std::string::npos) << log;

  for (int seed = 1; seed <= 4; ++seed) {
    const std::string single = "single/seed" + std::to_string(seed);
    const testing::ProcessResult r =
        runPolycrack({"run", "small.toml", "--out", single, "--set", "specimen.seed=" + std::to_string(seed),
                      "--quiet", "--no-plots", "--threads", "1"}, work_);
    ASSERT_EQ(r.status, 0) << r.err;
    expectSameRun(work_ / "ens" / "runs" / ("seed" + std::to_string(seed)), work_ / single);
  }
  const auto rows = readCells(work_ / "ens" / "realisations.csv");
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], std::to_string(i)) << "rows in seed order";
    EXPECT_EQ(rows[i][6], "0") << "status";
  }
}

TEST_F(EnsembleTest, RestartSkipsDoneRealisationsAndEndsWithTheSameAggregates) {
  const std::vector<std::string> args{"ensemble", "small.toml", "--seeds", "1-3", "--out", "full", "--no-plots", "--quiet"};
  const testing::ProcessResult full = runPolycrack(args, work_);
  ASSERT_EQ(full.status, 0) << full.err;

  // The state of an ensemble stopped after two realisations: seed3 not run, no aggregates yet.
  fs::copy(work_ / "full", work_ / "stopped", fs::copy_options::recursive);
  fs::remove_all(work_ / "stopped" / "runs" / "seed3");
  for (const char* file : {"realisations.csv", "statistics.csv", "crack_probability.csv", "crack_distances.csv"}) {
    fs::remove(work_ / "stopped" / file);
  }
  const fs::file_time_type before1 = fs::last_write_time(work_ / "stopped" / "runs" / "seed1" / "summary.json");
  const fs::file_time_type before2 = fs::last_write_time(work_ / "stopped" / "runs" / "seed2" / "summary.json");

  std::vector<std::string> restart = args;
  restart[5] = "stopped";
  const testing::ProcessResult resumed = runPolycrack(restart, work_);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(fs::last_write_time(work_ / "stopped" / "runs" / "seed1" / "summary.json"), before1) << "seed1 was run again";
  EXPECT_EQ(fs::last_write_time(work_ / "stopped" / "runs" / "seed2" / "summary.json"), before2) << "seed2 was run again";
  expectSameRun(work_ / "full" / "runs" / "seed3", work_ / "stopped" / "runs" / "seed3");
  for (const char* file : {"realisations.csv", "statistics.csv", "crack_probability.csv", "crack_distances.csv"}) {
    EXPECT_EQ(readTextFile(work_ / "stopped" / file), readTextFile(work_ / "full" / file)) << file;
  }
  // Three realisations, three pairs; each pair's distance from the two runs' crack_faces.csv.
  const auto pairs = readCells(work_ / "full" / "crack_distances.csv");
  ASSERT_EQ(pairs.size(), 4u);
  EXPECT_EQ(pairs[0], (std::vector<std::string>{"run_a", "run_b", "crack_distance_m", "crack_overlap"}));
  const std::vector<std::string> names{"seed1", "seed2", "seed3"};
  std::size_t row = 1;
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b, ++row) {
      const auto faces = [&](const std::string& run) {
        return readCrackFaces(work_ / "full" / "runs" / run / "crack_faces.csv").faces;
      };
      EXPECT_EQ(pairs[row][0], names[a]);
      EXPECT_EQ(pairs[row][1], names[b]);
      EXPECT_EQ(std::stod(pairs[row][2]), meanFaceDistance(faces(names[a]), faces(names[b])));
      const double overlap = std::stod(pairs[row][3]);
      EXPECT_TRUE(overlap >= 0.0 && overlap <= 1.0) << overlap;
    }
  }

  // statistics.csv against mean and standard deviation computed here from realisations.csv.
  const auto realisations = readCells(work_ / "full" / "realisations.csv");  // has a text column: run
  const CsvTable statistics = readCsvTable(work_ / "full" / "statistics.csv");
  ASSERT_EQ(realisations.size(), 4u);
  ASSERT_EQ(statistics.rowCount(), 1u);
  EXPECT_EQ(statistics.value(0, statistics.columnIndex("realisations")), 3.0);
  for (const char* quantity : {"peak_stress_Pa", "strain_at_peak", "broken_bars_final"}) {
    const auto header = realisations[0];
    const std::size_t column = static_cast<std::size_t>(std::find(header.begin(), header.end(), quantity) - header.begin());
    ASSERT_LT(column, header.size()) << quantity;
    std::vector<double> x;
    for (std::size_t r = 1; r < realisations.size(); ++r) x.push_back(std::stod(realisations[r][column]));
    long double sum = 0.0L, squares = 0.0L;
    for (const double v : x) sum += v;
    const double lo = *std::min_element(x.begin(), x.end()), hi = *std::max_element(x.begin(), x.end());
    const long double mean = sum / 3.0L;
    for (const double v : x) squares += (v - mean) * (v - mean);
    const double std = static_cast<double>(std::sqrt(squares / 2.0L));
    const auto value = [&](const char* suffix) {
      const std::size_t c = statistics.columnIndex(std::string(quantity) + suffix);
      EXPECT_LT(c, statistics.columnCount()) << quantity << suffix;
      return c < statistics.columnCount() ? statistics.value(0, c) : NAN;
    };
    EXPECT_NEAR(value("_mean"), static_cast<double>(mean), 1e-12 * std::abs(static_cast<double>(mean))) << quantity;
    EXPECT_NEAR(value("_std"), std, 1e-12 * std) << quantity;
    EXPECT_NEAR(value("_cv"), std / std::abs(static_cast<double>(mean)), 1e-12 * std / std::abs(static_cast<double>(mean)))
        << quantity;
    EXPECT_EQ(value("_min"), lo) << quantity;
    EXPECT_EQ(value("_max"), hi) << quantity;
  }
}

TEST_F(EnsembleTest, FailingRealisationIsRecordedAndCrackMapOfOneIsItsBreakMap) {
  // The second swept value is invalid: its realisation fails with status 2, the other runs. RVE
  // circles of 8 mm (1.6 particles) leave the 4 cm specimen's central particles a strain.
  const testing::ProcessResult r = runPolycrack({"ensemble", "small.toml", "--seeds", "5", "--sweep",
                                                 "run.max_displacement=-1,0.0003", "--out", "ens", "--no-plots",
                                                 "--foresight-load", "0.7", "--set", "analysis.rve_radius=0.008"},
                                                work_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("run.max_displacement = -1 m: must be > 0"), std::string::npos) << r.err;
  const auto rows = readCells(work_ / "ens" / "realisations.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][1], "run.max_displacement");
  EXPECT_EQ(rows[1][1], "-1");
  EXPECT_EQ(rows[1][7], "2") << "status of the invalid realisation";
  EXPECT_EQ(rows[1][2], "nan");
  EXPECT_EQ(rows[2][1], "0.0003");
  EXPECT_EQ(rows[2][7], "0");
  const fs::path run = work_ / "ens" / "runs" / "0.0003_seed5";
  ASSERT_TRUE(fs::exists(run / "summary.json"));

  // The map of the one good realisation: 1 in every 5 mm cell holding a broken bar, else 0.
  const CsvTable breaks = readCsvTable(run / "breaks.csv");
  ASSERT_GT(breaks.rowCount(), 0u);
  std::set<std::pair<int, int>> broken;
  for (std::size_t b = 0; b < breaks.rowCount(); ++b) {
    const auto cell = [](double v) { return std::clamp(static_cast<int>(std::floor(v / 0.005)), 0, 7); };
    broken.insert({cell(breaks.value(b, breaks.columnIndex("x_m"))), cell(breaks.value(b, breaks.columnIndex("y_m")))});
  }
  const auto cells = readCells(work_ / "ens" / "crack_probability.csv");
  ASSERT_EQ(cells[0], (std::vector<std::string>{"run.max_displacement", "ix", "iy", "x_m", "y_m", "runs", "fraction"}));
  std::size_t good = 0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    if (cells[i][0] != "0.0003") continue;
    ++good;
    const bool hasBreak = broken.count({std::stoi(cells[i][1]), std::stoi(cells[i][2])}) > 0;
    EXPECT_EQ(cells[i][6], hasBreak ? "1" : "0") << "cell " << cells[i][1] << "," << cells[i][2];
  }
  EXPECT_EQ(good, 64u) << "8 x 8 cells of 5 mm";

  // The foresight study of the good realisation: the first row at 0.7 x peak, an AUC in [0, 1].
  const auto foresight = readCells(work_ / "ens" / "foresight.csv");
  ASSERT_EQ(foresight.size(), 2u);
  EXPECT_EQ(foresight[0], (std::vector<std::string>{
                              "seed", "run.max_displacement", "load_fraction", "step", "load_N", "particles",
                              "positives", "positives_macro", "auc_eps_xx", "auc_eps_1", "auc_eps_xx_macro",
                              "auc_eps_1_macro", "auc_ae_density", "auc_ae_density_macro", "run"}));
  EXPECT_EQ(foresight[1][2], "0.7");
  const nlohmann::json summary = nlohmann::json::parse(readTextFile(run / "summary.json"));
  EXPECT_GE(std::abs(std::stod(foresight[1][4])), 0.7 * std::abs(summary["peak_load_N"].get<double>()));
  EXPECT_LE(std::stoll(foresight[1][3]), summary["steps"].get<long long>());
  for (std::size_t column = 8; column <= 13; ++column) {
    const double auc = std::stod(foresight[1][column]);
    EXPECT_TRUE(auc >= 0.0 && auc <= 1.0) << foresight[0][column] << " = " << auc;
  }
  EXPECT_GT(std::stoi(foresight[1][5]), 0) << "particles with an RVE strain";
  // The macro-crack's particles are among those next to any broken bar.
  EXPECT_GT(std::stoi(foresight[1][7]), 0);
  EXPECT_LE(std::stoi(foresight[1][7]), std::stoi(foresight[1][6]));

  // The pictures (when /usr/bin/python3 has matplotlib).
  if (testing::pythonHas("matplotlib, numpy")) {
    const testing::ProcessResult plot = testing::runExecutable(
        {"/usr/bin/python3", POLYCRACK_SOURCE_DIR "/scripts/plot_ensemble.py", (work_ / "ens").string()}, work_);
    ASSERT_EQ(plot.status, 0) << plot.err;
    for (const char* picture : {"crack_probability.png", "stress_strain_overlay.png", "crack_scatter.png"}) {
      EXPECT_GT(fs::file_size(work_ / "ens" / "pictures" / picture), 1000u) << picture;
    }
  }
}

// Under mpirun, a failure on one rank ends both ranks with its status, within a time limit (a
// rank left waiting for the other in the work sharing would hang).
std::size_t occurrences(const std::string& text, const std::string& fragment) {
  std::size_t count = 0;
  for (std::size_t at = text.find(fragment); at != std::string::npos; at = text.find(fragment, at + 1)) ++count;
  return count;
}

constexpr std::chrono::seconds kMpirunLimit{180};

// One rank cannot create its output directory (its --out lies below a regular file: a path that
// only its machine lacks, as two app contexts of mpirun give it), the other can: both end with
// status 2 and the failing rank's message, printed once, before any realisation is run.
TEST_F(EnsembleTest, UnderMpirunARankThatCannotPrepareEndsBothRanks) {
  if (!mpirunAvailable()) GTEST_SKIP() << "mpirun not found (openmpi-bin)";
  setMpirunEnvironment();
  std::ofstream(work_ / "blocked") << "a file, not a directory\n";
  const auto ensemble = [](const std::string& out) {
    return std::vector<std::string>{"-n", "1", testing::kPolycrackBinary, "ensemble", "small.toml", "--seeds", "1-2",
                                    "--out", out, "--threads", "1", "--no-plots", "--quiet"};
  };
  for (const int failingRank : {1, 0}) {
    SCOPED_TRACE("failing rank " + std::to_string(failingRank));
    const std::string good = "ens" + std::to_string(failingRank), bad = "blocked/ens";
    std::vector<std::string> argv{kMpirun, "--oversubscribe", "-x", "ASAN_OPTIONS"};
    for (const std::string& out : failingRank == 1 ? std::vector<std::string>{good, bad} : std::vector<std::string>{bad, good}) {
      if (argv.size() > 4) argv.push_back(":");
      for (const std::string& a : ensemble(out)) argv.push_back(a);
    }
    const testing::LimitedProcessResult r = testing::runExecutableWithin(argv, work_, kMpirunLimit);
    const std::string log = r.out + r.err;
    if (log.find("built without MPI") != std::string::npos) GTEST_SKIP() << "polycrack built with POLYCRACK_MPI=OFF";
    ASSERT_FALSE(r.timedOut) << "a rank waits for the failed one: " << log;
    EXPECT_EQ(r.status, 2) << log;
    EXPECT_EQ(occurrences(r.err, "polycrack: cannot create 'blocked/ens/runs': Not a directory"), 1u) << log;
    EXPECT_TRUE(fs::is_empty(work_ / good / "runs")) << "no realisation run";
  }
}

// realisations.csv cannot be written (a directory of that name is in the way) when rank 0 records
// the first realisation that ends: no further realisation is handed out and both ranks end with
// status 1 and the write's error.
TEST_F(EnsembleTest, UnderMpirunAFailedWriteOnRankZeroEndsBothRanks) {
  if (!mpirunAvailable()) GTEST_SKIP() << "mpirun not found (openmpi-bin)";
  setMpirunEnvironment();
  fs::create_directories(work_ / "ens" / "realisations.csv" / "in_the_way");
  const testing::LimitedProcessResult r = testing::runExecutableWithin(
      {kMpirun, "-n", "2", "--oversubscribe", "-x", "ASAN_OPTIONS", testing::kPolycrackBinary, "ensemble", "small.toml",
       "--seeds", "1-6", "--out", "ens", "--threads", "1", "--no-plots", "--quiet", "--set", "run.max_steps=200"},
      work_, kMpirunLimit);
  const std::string log = r.out + r.err;
  if (log.find("built without MPI") != std::string::npos) GTEST_SKIP() << "polycrack built with POLYCRACK_MPI=OFF";
  ASSERT_FALSE(r.timedOut) << "a rank waits for the failed one: " << log;
  EXPECT_EQ(r.status, 1) << log;
  EXPECT_EQ(occurrences(r.err, "polycrack: error: cannot write '"), 1u) << log;
  EXPECT_NE(r.err.find("realisations.csv"), std::string::npos) << log;
  std::size_t runs = 0;
  for (const auto& entry : fs::directory_iterator(work_ / "ens" / "runs")) runs += entry.is_directory() ? 1 : 0;
  EXPECT_LT(runs, 6u) << "realisations handed out after the failure";
}

}  // namespace
}  // namespace polycrack

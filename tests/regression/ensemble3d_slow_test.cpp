// `polycrack ensemble` of a 3D config: three seeds of the cube of examples/cube3d.toml on 64 cells
// of 25 mm, loaded at 2 m/s past the peak of every seed (0.9 mm of platen travel), under `mpirun -n
// 2` where Debian's openmpi-bin is installed (else in one process):
//  - each realisation's run directory is that of `polycrack run --set specimen.seed=k` of the same
//    config, bit for bit (series.csv, breaks.csv, config.toml, summary.json but the wall clock);
//  - realisations.csv holds each seed's strength (peak_stress_Pa) and strain at peak, the single
//    run's summary.json values to the last digit (both printed round-trip);
//  - statistics.csv holds their sample statistics: mean, the standard deviation with n - 1, min and
//    max, recomputed here from the single runs' values (to 1e-12 relative: the same sums in the
//    same order give the same bits; the tolerance only spares the test the text's rounding);
//  - the crack-probability map covers the cube's x-y extent (columns through z), and a 3D ensemble
//    with --foresight-load is refused (status 2) with the option named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/ensemble_runs.hpp"
#include "support/process.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

const std::vector<std::string> kCubeSets = {"specimen.particle_size=0.025", "loading.velocity=2.0",
                                            "run.max_displacement=0.0009", "output.vtk_every=0"};

std::vector<std::string> withSets(std::vector<std::string> argv) {
  for (const std::string& s : kCubeSets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return argv;
}

double cellNumber(const std::vector<std::string>& header, const std::vector<std::string>& row, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return it == header.end() ? NAN : std::stod(row.at(static_cast<std::size_t>(it - header.begin())));
}

TEST(Ensemble3D, ThreeSeedsOfTheCubeAreTheirSingleRunsWithTheirStatistics) {
  const fs::path work = fs::temp_directory_path() / ("polycrack_ensemble3d_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string config = POLYCRACK_SOURCE_DIR "/examples/cube3d.toml";
  std::vector<std::string> ensemble = withSets({testing::kPolycrackBinary, "ensemble", config, "--seeds", "1-3", "--out",
                                                "ens", "--threads", "1", "--no-plots"});
  if (testing::mpirunAvailable()) {
    testing::setMpirunEnvironment();
    ensemble.insert(ensemble.begin(), {testing::kMpirun, "-n", "2", "--oversubscribe", "-x", "ASAN_OPTIONS"});
  }
  const testing::ProcessResult r = testing::runExecutable(ensemble, work);
  ASSERT_EQ(r.status, 0) << r.out << r.err;

  std::vector<double> strength, strainAtPeak;
  const auto rows = testing::readCells(work / "ens" / "realisations.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string single = "single/seed" + std::to_string(seed);
    const testing::ProcessResult s = testing::runPolycrack(
        withSets({"run", config, "--out", single, "--set", "specimen.seed=" + std::to_string(seed), "--quiet",
                  "--no-plots", "--threads", "1"}),
        work);
    ASSERT_EQ(s.status, 0) << s.err;
    testing::expectSameRun(work / "ens" / "runs" / ("seed" + std::to_string(seed)), work / single);
    const nlohmann::json summary = testing::reproducibleSummary(work / single);
    ASSERT_EQ(summary["dimensions"], 3);
    ASSERT_LT(summary["displacement_at_peak_m"].get<double>(), 0.0009) << "the peak lies before the end";
    strength.push_back(summary["strength_Pa"].get<double>());
    strainAtPeak.push_back(summary["strain_at_peak"].get<double>());
    const auto& row = rows[static_cast<std::size_t>(seed)];
    EXPECT_EQ(row[0], std::to_string(seed));
    EXPECT_EQ(cellNumber(rows[0], row, "peak_stress_Pa"), strength.back()) << "seed " << seed;
    EXPECT_EQ(cellNumber(rows[0], row, "strain_at_peak"), strainAtPeak.back()) << "seed " << seed;
    EXPECT_EQ(row[6], "0") << "status";
  }
  ASSERT_NE(strength[0], strength[1]) << "the seeds give different specimens";

  const auto statistics = testing::readCells(work / "ens" / "statistics.csv");
  ASSERT_EQ(statistics.size(), 2u);
  const auto& header = statistics[0];
  const auto& values = statistics[1];
  EXPECT_EQ(cellNumber(header, values, "realisations"), 3.0);
  for (const auto& [name, sample] : {std::pair{"peak_stress_Pa", strength}, std::pair{"strain_at_peak", strainAtPeak}}) {
    SCOPED_TRACE(name);
    const double mean = (sample[0] + sample[1] + sample[2]) / 3.0;
    double squares = 0.0;
    for (const double v : sample) squares += (v - mean) * (v - mean);
    const double deviation = std::sqrt(squares / 2.0);
    const double scale = std::abs(mean);
    EXPECT_NEAR(cellNumber(header, values, std::string(name) + "_mean"), mean, 1e-12 * scale);
    EXPECT_NEAR(cellNumber(header, values, std::string(name) + "_std"), deviation, 1e-12 * scale);
    EXPECT_EQ(cellNumber(header, values, std::string(name) + "_min"), *std::min_element(sample.begin(), sample.end()));
    EXPECT_EQ(cellNumber(header, values, std::string(name) + "_max"), *std::max_element(sample.begin(), sample.end()));
  }

  // The map's cells cover the cube's 0.1 m x 0.1 m face in x and y (cells of the particle size).
  const auto map = testing::readCells(work / "ens" / "crack_probability.csv");
  ASSERT_EQ(map.size(), 1u + 4u * 4u);
  EXPECT_EQ(map.back()[0], "3");
  EXPECT_EQ(map.back()[1], "3");

  const testing::ProcessResult foresight = testing::runPolycrack(
      withSets({"ensemble", config, "--seeds", "1-2", "--out", "foresight", "--foresight-load", "0.8", "--no-plots"}),
      work);
  EXPECT_EQ(foresight.status, 2);
  EXPECT_NE(foresight.err.find("--foresight-load"), std::string::npos) << foresight.err;
  EXPECT_FALSE(fs::exists(work / "foresight" / "runs")) << "refused before anything is made";
  if (!HasFailure()) fs::remove_all(work);
}

}  // namespace
}  // namespace polycrack

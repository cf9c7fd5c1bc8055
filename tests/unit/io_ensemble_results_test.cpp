// reports/ensemble_results and run/realisation_record: run directory names, the CSV layouts, and
// the crack-probability map and the crack scatter of hand-made run directories.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "polycrack/reports/crack_report.hpp"
#include "polycrack/reports/ensemble_results.hpp"
#include "polycrack/run/realisation_record.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

TEST(EnsembleNames, RunDirectoryNames) {
  EXPECT_EQ(realisationRunName("", 7), "seed7");
  EXPECT_EQ(realisationRunName("0.005", 12), "0.005_seed12");
  EXPECT_EQ(realisationRunName("\"beam\"", 1), "_beam__seed1");
  EXPECT_EQ(realisationRunName("[0,-9.81]", 2), "_0_-9.81__seed2");
}

TEST(EnsembleCsv, RealisationsAndStatisticsLayout) {
  std::vector<RealisationRecord> records(3);
  for (std::size_t i = 0; i < records.size(); ++i) {
    records[i].seed = static_cast<std::int64_t>(i + 1);
    records[i].sweepValue = "0.005";
    records[i].runName = realisationRunName("0.005", records[i].seed);
    records[i].status = 0;
    records[i].particles = 64;
    records[i].peakLoad = 1.0;
    records[i].peakStress = 10.0 * static_cast<double>(i + 1);
    records[i].strainAtPeak = -0.001;
    records[i].brokenBarsFinal = 3;
  }
  records[2].status = 3;
  const std::string csv = realisationsCsv(records, "specimen.particle_size");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "seed,specimen.particle_size,particles,peak_load_N,peak_stress_Pa,strain_at_peak,broken_bars_final,status,run");
  EXPECT_NE(csv.find("\n3,0.005,64,1,30,-0.001,3,3,0.005_seed3\n"), std::string::npos) << csv;
  const std::vector<std::string> values{"0.005", "0.004"};
  const std::string stats = statisticsCsv(records, "specimen.particle_size", values);
  // Realisations 1 and 2 (status 0): peak stress 10 and 20: mean 15, std sqrt(50), cv sqrt(50)/15.
  const std::size_t line = stats.find('\n') + 1;
  EXPECT_EQ(stats.substr(line, stats.find('\n', line) - line).substr(0, 28), "0.005,2,1,64,15,7.0710678118");
  EXPECT_NE(stats.find("\n0.004,0,0,nan,nan"), std::string::npos) << stats;
}

TEST(EnsembleCrackMap, FractionOfRunsWithABreakPerCell) {
  const fs::path dir = fs::temp_directory_path() / ("polycrack_crackmap_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  // Two breaks in cell (0, 0) of run a count once; (1, 1) is broken in both runs; a point outside
  // the box goes to the nearest cell (1, 0).
  std::ofstream(dir / "a" / "breaks.csv") << "time_s,x_m,y_m\n0,0.1,0.1\n0,0.2,0.3\n0,1.5,1.5\n";
  std::ofstream(dir / "b" / "breaks.csv") << "time_s,x_m,y_m\n0,1.9,1.1\n0,2.5,-0.5\n";
  const std::vector<fs::path> runs{dir / "a", dir / "b"};
  const CrackProbabilityMap map = crackProbability(runs, 0.0, 0.0, 2.0, 2.0, 1.0);
  ASSERT_EQ(map.nx, 2u);
  ASSERT_EQ(map.ny, 2u);
  EXPECT_EQ(map.runs, 2u);
  EXPECT_EQ(map.fraction, (std::vector<double>{0.5, 0.5, 0.0, 1.0}));
  const std::vector<CrackProbabilityMap> maps{map};
  const std::vector<std::string> values{""};
  EXPECT_EQ(crackProbabilityCsv(maps, "", values),
            "ix,iy,x_m,y_m,runs,fraction\n0,0,0.5,0.5,2,0.5\n1,0,1.5,0.5,2,0.5\n0,1,0.5,1.5,2,0\n1,1,1.5,1.5,2,1\n");
  fs::remove_all(dir);
}


// The crack scatter of three runs' crack_faces.csv: A, C = A (identical) and B = A shifted by
// s = 4 mm across the faces. Ten faces of 1 cm along y = 52.5 mm: midpoints 1 cm apart, so that
// each midpoint's nearest in the shifted copy is its own image (s < half the spacing) and the
// distance is |s| exactly; on a 5 mm grid A's faces lie in row 10 (50..55 mm) and B's in row 11
// (55..60 mm): overlap 0, and 1 for identical patterns. A fourth run without crack_faces.csv (a run
// directory of an earlier version) is left out of every pair.
TEST(EnsembleCrackScatter, IdenticalPatternsAtZeroAndAShiftedCopyAtTheShift) {
  const fs::path dir = fs::temp_directory_path() / ("polycrack_scatter_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const double shift = 0.004;
  const auto writePattern = [&](const std::string& name, double dy) {
    fs::create_directories(dir / name);
    CrackAnalysis analysis;
    for (int f = 0; f < 10; ++f) {
      CrackFace face;
      face.bond = static_cast<std::uint32_t>(f);
      face.start = {0.01 * f, 0.0525 + dy};
      face.end = {0.01 * (f + 1), 0.0525 + dy};
      analysis.faces.push_back(face);
      analysis.pattern.crackOfFace.push_back(0);
    }
    writeCrackFaces(dir / name / "crack_faces.csv", analysis);
  };
  writePattern("a", 0.0);
  writePattern("b", shift);
  writePattern("c", 0.0);
  fs::create_directories(dir / "old");
  const std::vector<fs::path> runs{dir / "a", dir / "b", dir / "old", dir / "c"};
  const std::vector<std::string> names{"a", "b", "old", "c"};
  const CrackScatter scatter = crackScatter(runs, names, 0.0, 0.0, 0.005);
  ASSERT_EQ(scatter.pairs.size(), 3u);
  EXPECT_EQ(scatter.pairs[0].runA, "a");
  EXPECT_EQ(scatter.pairs[0].runB, "b");
  EXPECT_NEAR(scatter.pairs[0].distance, shift, 1e-12 * shift);
  EXPECT_EQ(scatter.pairs[0].overlap, 0.0);
  EXPECT_EQ(scatter.pairs[1].runB, "c");
  EXPECT_EQ(scatter.pairs[1].distance, 0.0);
  EXPECT_EQ(scatter.pairs[1].overlap, 1.0);
  EXPECT_NEAR(scatter.pairs[2].distance, shift, 1e-12 * shift);  // b - c
  EXPECT_NEAR(scatter.distance.mean, 2.0 * shift / 3.0, 1e-12 * shift);
  EXPECT_EQ(scatter.distance.min, 0.0);
  EXPECT_NEAR(scatter.distance.max, shift, 1e-12 * shift);
  EXPECT_NEAR(scatter.overlap.mean, 1.0 / 3.0, 1e-15);

  // statistics.csv carries them per swept value; crack_distances.csv one row per pair.
  std::vector<RealisationRecord> records(1);
  records[0].status = 0;
  const std::vector<std::string> values{""};
  const std::vector<CrackScatter> perValue{scatter};
  const std::string stats = statisticsCsv(records, "", values, perValue);
  const std::string header = stats.substr(0, stats.find('\n'));
  EXPECT_NE(header.find(",crack_pairs,crack_distance_m_mean,crack_distance_m_std,crack_distance_m_min,"
                        "crack_distance_m_max,crack_overlap_mean,crack_overlap_std,crack_overlap_min,crack_overlap_max"),
            std::string::npos)
      << header;
  EXPECT_NE(stats.find(",3,0.0026666666666666"), std::string::npos) << stats;
  const std::string pairs = crackDistancesCsv(perValue, "", values);
  EXPECT_EQ(pairs.substr(0, pairs.find('\n')), "run_a,run_b,crack_distance_m,crack_overlap");
  EXPECT_NE(pairs.find("\na,c,0,1\n"), std::string::npos) << pairs;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polycrack

// The biaxial envelope of a loading.stress_ratio sweep (scripts/plot_ensemble.py, docs/ensembles.md):
// on ensemble directories written here (realisations.csv, crack_probability.csv and each
// realisation's series.csv and summary.json, as `polycrack ensemble` writes them) the script draws
// pictures/biaxial_envelope.png, its points are each realisation's (sigma_lat, sigma_axial) at the
// peak over the mean strength at ratio 0 (or, without any, at the smallest ratio) to 1e-12
// relative; a realisation that is not a biaxial test makes the script fail with a line that names
// its summary.json, and the ensemble's drawEnsemblePlots reports that line as a warning. Skipped
// when /usr/bin/python3 lacks matplotlib.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "polycrack/reports/ensemble_results.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

const char* kScripts = POLYCRACK_SOURCE_DIR "/scripts";

struct Member {
  int seed;
  std::string ratio;   // loading.stress_ratio as given on the command line
  double strength;     // strength_Pa: the peak axial stress, compression positive [Pa]
  double lateral;      // lateral_stress_at_peak_Pa, compression positive [Pa]
  std::string test = "biaxial";
};

// An ensemble directory of the members, all completed (status 0).
void writeEnsemble(const fs::path& dir, const std::vector<Member>& members) {
  fs::create_directories(dir / "runs");
  std::ofstream realisations(dir / "realisations.csv");
  realisations << "seed,loading.stress_ratio,particles,peak_load_N,peak_stress_Pa,strain_at_peak,"
                  "broken_bars_final,status,run\n";
  std::ofstream cracks(dir / "crack_probability.csv");
  cracks << "loading.stress_ratio,ix,iy,x_m,y_m,runs,fraction\n";
  std::vector<std::string> ratios;
  for (const Member& m : members) {
    const std::string run = m.ratio + "_seed" + std::to_string(m.seed);
    realisations << m.seed << ',' << m.ratio << ",64,1000," << m.strength << ",-0.002,3,0," << run << '\n';
    fs::create_directories(dir / "runs" / run);
    nlohmann::json summary = {{"test", m.test}, {"strength_Pa", m.strength}, {"peak_stress_Pa", m.strength}};
    if (m.test == "biaxial") summary["lateral_stress_at_peak_Pa"] = m.lateral;
    std::ofstream(dir / "runs" / run / "summary.json") << summary.dump(2);
    std::ofstream(dir / "runs" / run / "series.csv") << "stress_Pa,strain_long\n0,0\n" << m.strength << ",-0.002\n";
    if (std::find(ratios.begin(), ratios.end(), m.ratio) == ratios.end()) ratios.push_back(m.ratio);
  }
  for (const std::string& ratio : ratios) cracks << ratio << ",0,0,0.005,0.005,2,0.5\n";
}

testing::ProcessResult plotEnsemble(const fs::path& dir) {
  return testing::runExecutable({"/usr/bin/python3", std::string(kScripts) + "/plot_ensemble.py", dir.string()},
                                dir);
}

// biaxial_envelope_points of the script: the reference ratio, f_c0 [Pa], then per member alpha,
// sigma_lat / f_c0, sigma_axial / f_c0, one per line.
std::vector<double> envelopePoints(const fs::path& dir) {
  const std::string program =
      "import csv, sys\n"
      "sys.path.insert(0, sys.argv[1])\n"
      "import plot_ensemble as p\n"
      "header, rows = p.read_rows(sys.argv[2] + '/realisations.csv')\n"
      "reference, f_c0, points = p.biaxial_envelope_points(sys.argv[2], 'loading.stress_ratio', rows)\n"
      "print(repr(reference)); print(repr(f_c0))\n"
      "for point in points: print(' '.join(repr(v) for v in point))\n";
  const testing::ProcessResult r =
      testing::runExecutable({"/usr/bin/python3", "-c", program, kScripts, dir.string()}, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

void expectRelative(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected)) << what;
}

class BiaxialEnvelope : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::pythonHas("matplotlib, numpy")) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  }
  testing::TempDir work_{"biaxial_envelope", ::testing::UnitTest::GetInstance()->current_test_info()->name()};
};

TEST_F(BiaxialEnvelope, PointsOverTheUniaxialStrengthAndThePicture) {
  const fs::path dir = work_.path() / "ens";
  writeEnsemble(dir, {{1, "0", 40e6, 0.01e6}, {2, "0", 42e6, 0.0}, {1, "0.5", 51e6, 25.5e6}, {2, "0.5", 53e6, 26.5e6}});
  const testing::ProcessResult r = plotEnsemble(dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "pictures" / "biaxial_envelope.png"), 10000u);
  const std::vector<double> v = envelopePoints(dir);
  ASSERT_EQ(v.size(), 2u + 4 * 3);
  EXPECT_EQ(v[0], 0.0) << "normalised by the ratio 0";
  const double fc0 = 41e6;
  expectRelative(v[1], fc0, "f_c0: the mean strength at ratio 0");
  const double expected[4][3] = {{0.0, 0.01e6 / fc0, 40e6 / fc0}, {0.0, 0.0, 42e6 / fc0},
                                 {0.5, 25.5e6 / fc0, 51e6 / fc0}, {0.5, 26.5e6 / fc0, 53e6 / fc0}};
  for (int m = 0; m < 4; ++m) {
    for (int c = 0; c < 3; ++c) expectRelative(v[2 + 3 * m + c], expected[m][c], "a member's point");
  }
}

TEST_F(BiaxialEnvelope, WithoutRatioZeroTheSmallestRatioNormalises) {
  const fs::path dir = work_.path() / "ens";
  writeEnsemble(dir, {{1, "0.25", 48e6, 12e6}, {1, "0.5", 51e6, 25.5e6}});
  const testing::ProcessResult r = plotEnsemble(dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "pictures" / "biaxial_envelope.png"), 10000u);
  const std::vector<double> v = envelopePoints(dir);
  ASSERT_EQ(v.size(), 2u + 2 * 3);
  EXPECT_EQ(v[0], 0.25);
  expectRelative(v[1], 48e6, "f_c of the smallest ratio");
  expectRelative(v[7], 51e6 / 48e6, "the axial point of ratio 0.5");
}

TEST_F(BiaxialEnvelope, ARealisationOfAnotherTestFailsTheScriptAndIsReported) {
  const fs::path dir = work_.path() / "ens";
  Member compression{2, "0.5", 51e6, 0.0};
  compression.test = "compression";
  writeEnsemble(dir, {{1, "0", 40e6, 0.0}, compression});
  const testing::ProcessResult r = plotEnsemble(dir);
  EXPECT_EQ(r.status, 2);
  const std::string reason = "runs/0.5_seed2/summary.json: test 'compression': a sweep of loading.stress_ratio needs "
                             "biaxial runs";
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "pictures" / "biaxial_envelope.png"));

  // The ensemble's own call (reports/ensemble_results): false, and a warning with that reason.
  ::testing::internal::CaptureStderr();
  const bool drawn = drawEnsemblePlots(dir);
  const std::string warning = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(drawn);
  EXPECT_NE(warning.find("the ensemble pictures were not drawn"), std::string::npos) << warning;
  EXPECT_NE(warning.find(reason), std::string::npos) << warning;
}

}  // namespace
}  // namespace polycrack

// End to end: `polycrack calibrate --target` recovers a known material. The known material's
// E and f_c are measured (an evaluation of its own config); given as targets to a search that
// starts from the default material, the search converges, and the material it writes
// (calibrated.toml) measures within the tolerance of them. A search stopped after 3 evaluations and
// continued into the same directory gives the uninterrupted search's evaluations and parameters.
// Tiny specimens (--test-size 8: 64 and about 110 particles) of kFastCalibrationConfig, 2 s an
// evaluation of 3 seeds; about 80 s in all: `slow`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "polycrack/config/config.hpp"
#include "support/process.hpp"
#include "support/run_outputs.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

// The history without the wall times (which differ between runs).
nlohmann::json evaluations(nlohmann::json record) {
  for (nlohmann::json& e : record["history"]) e.erase("wall_s");
  return record["history"];
}

std::vector<std::string> searchArgs(const std::string& config, const std::string& out, const std::string& targets,
                                    int maxEvaluations, bool plots = false) {
  std::vector<std::string> args{"calibrate", config, "--out", out, "--quiet", "--threads", "1", "--test-size", "8",
                                "--target", targets, "--max-evaluations", std::to_string(maxEvaluations)};
  if (!plots) args.push_back("--no-plots");
  return args;
}

TEST(CalibrateSearch, RecoversAKnownMaterialAndContinuesAfterAnInterruption) {
  testing::TempDir work("calibrate_search", "recover");
  std::ofstream(work.path() / "cal.toml") << testing::kFastCalibrationConfig;
  // The known material: 1.3 times the default stiffnesses (k / E_b kept), 1.25 times th_max.
  std::ofstream(work.path() / "known.toml") << testing::kFastCalibrationConfig
                                            << "[material]\ncontact_stiffness = 5.6875e9\n"
                                               "[bonds]\nstiffness = 2.275e10\nmax_rotation = 0.00375\n";

  // Its measured values: the first evaluation of a search is the config itself.
  const testing::ProcessResult known = testing::runPolycrack(searchArgs("known.toml", "known", "E=30e9,f_c=50e6", 1), work.path());
  ASSERT_EQ(known.status, 0) << known.err;
  const nlohmann::json measured = testing::readJsonFile(work.path() / "known" / "calibration.json");
  ASSERT_EQ(measured["history"].size(), 1u);
  EXPECT_EQ(measured["history"][0]["values"]["bonds.stiffness"].get<double>(), 2.275e10);
  const double modulus = measured["achieved"]["E"].get<double>();
  const double strength = measured["achieved"]["f_c"].get<double>();
  ASSERT_GT(modulus, 5e9);
  ASSERT_GT(strength, 5e6);
  char targets[200];
  std::snprintf(targets, sizeof targets, "E=%.17g,f_c=%.17g", modulus, strength);

  // The search from the default material.
  const testing::ProcessResult search = testing::runPolycrack(searchArgs("cal.toml", "found", targets, 30, true), work.path());
  ASSERT_EQ(search.status, 0) << search.err;
  if (testing::pythonHasMatplotlib(work.path())) {
    for (const char* picture : {"calibration_convergence.png", "calibration_achieved.png"}) {
      EXPECT_TRUE(fs::exists(work.path() / "found" / "pictures" / picture)) << picture << "\n" << search.err;
    }
  }
  const nlohmann::json found = testing::readJsonFile(work.path() / "found" / "calibration.json");
  for (const char* key : {"targets", "achieved", "std", "seeds", "parameters", "converged", "evaluations", "history"}) {
    EXPECT_TRUE(found.contains(key)) << key;
  }
  EXPECT_TRUE(found["converged"].get<bool>()) << found.dump(1);
  EXPECT_EQ(found["seeds"], nlohmann::json({2, 3, 4}));
  EXPECT_EQ(found["evaluations"].get<std::size_t>(), found["history"].size());
  EXPECT_NEAR(found["achieved"]["E"].get<double>(), modulus, 0.05 * modulus);
  EXPECT_NEAR(found["achieved"]["f_c"].get<double>(), strength, 0.05 * strength);
  EXPECT_GT(found["std"]["f_c"].get<double>(), 0.0) << "three lattices scatter";
  EXPECT_EQ(found["parameters"][0]["name"], "bonds.stiffness");
  EXPECT_EQ(found["parameters"][1]["name"], "bonds.max_rotation");

  // calibrated.toml is a complete config that the reader takes, with the found parameters; its own
  // measurement meets the targets.
  const SimulationParameters calibrated = loadConfig(work.path() / "found" / "calibrated.toml", {});
  EXPECT_EQ(calibrated.bonds.stiffness, found["parameters"][0]["value"].get<double>());
  EXPECT_EQ(calibrated.bonds.maxRotation, found["parameters"][1]["value"].get<double>());
  EXPECT_DOUBLE_EQ(calibrated.material.contactStiffness / calibrated.bonds.stiffness, 4.375e9 / 17.5e9);
  fs::copy_file(work.path() / "found" / "calibrated.toml", work.path() / "calibrated.toml");
  const testing::ProcessResult check = testing::runPolycrack(searchArgs("calibrated.toml", "check", targets, 1), work.path());
  ASSERT_EQ(check.status, 0) << check.err;
  const nlohmann::json remeasured = testing::readJsonFile(work.path() / "check" / "calibration.json");
  EXPECT_TRUE(remeasured["converged"].get<bool>()) << remeasured["relative_miss"].dump();

  // Stopped after 3 evaluations, then continued: the same evaluations and the same result.
  const testing::ProcessResult first = testing::runPolycrack(searchArgs("cal.toml", "again", targets, 3), work.path());
  ASSERT_EQ(first.status, 0) << first.err;
  const nlohmann::json stopped = testing::readJsonFile(work.path() / "again" / "calibration.json");
  EXPECT_FALSE(stopped["converged"].get<bool>());
  EXPECT_EQ(stopped["stop_reason"], "max_evaluations");
  const testing::ProcessResult second = testing::runPolycrack(searchArgs("cal.toml", "again", targets, 30), work.path());
  ASSERT_EQ(second.status, 0) << second.err;
  const nlohmann::json again = testing::readJsonFile(work.path() / "again" / "calibration.json");
  EXPECT_EQ(evaluations(again), evaluations(found)) << "same evaluations after the restart";
  for (std::size_t k = 0; k < 3; ++k) {
    // Taken from the record, not run again: the wall time is the first run's.
    EXPECT_EQ(again["history"][k]["wall_s"], stopped["history"][k]["wall_s"]) << k;
  }
  EXPECT_EQ(again["parameters"], found["parameters"]);
  EXPECT_EQ(again["achieved"], found["achieved"]);
  EXPECT_EQ(testing::readTextFile(work.path() / "again" / "calibrated.toml"),
            testing::readTextFile(work.path() / "found" / "calibrated.toml"));

  // Another target into the same directory is refused, naming the file.
  const testing::ProcessResult other = testing::runPolycrack(searchArgs("cal.toml", "again", "E=25e9", 30), work.path());
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("calibration.json: a calibration of another config, targets"), std::string::npos) << other.err;
}

}  // namespace
}  // namespace polycrack

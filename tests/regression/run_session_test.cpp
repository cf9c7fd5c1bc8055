// The library's run policy (run/run_session), as a front end other than the command line calls
// it: a stop flag raised after some rows ends the run with kRunInterrupted and a checkpoint, and
// the run resumed from that checkpoint writes the same series.csv and breaks.csv, byte for byte,
// as the run that was never stopped; an unstable run rolls back to its last good row.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/run/run_request.hpp"
#include "polycrack/run/run_session.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/process.hpp"
#include "support/small_run.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;
using testing::readTextFile;

// 64 particles of 5 mm, to collapse in a few hundred rows.
SimulationParameters smallRun() {
  SimulationParameters p = testing::smallCompressionParameters();
  p.run.maxDisplacement = 0.002;
  p.output.every = 100;
  p.output.vtkEvery = 0;
  p.output.checkpointEvery = 0;
  return p;
}

RunOutcome runIn(const fs::path& dir, const SimulationParameters& p, LabTest& test, const Specimen& specimen,
                 const RunControl& control) {
  RunVisuals visuals(dir, specimen, p);
  return runToEnd(dir, p, specimen, test, visuals, control);
}

TEST(RunSession, StopFlagInterruptsAndTheResumedRunEqualsTheUninterruptedOne) {
  testing::TempDir work("run_session", "stop");
  const SimulationParameters p = smallRun();
  const Specimen specimen = generateSpecimen(p.specimen);
  RunControl control;
  control.plots = false;

  const fs::path straight = work.path() / "straight";
  prepareOutputDirectory(straight, false);
  LabTest whole(p, specimen);
  ASSERT_EQ(runIn(straight, p, whole, specimen, control).status, kRunDone);
  EXPECT_EQ(whole.endReason(), EndReason::Collapse);
  EXPECT_FALSE(fs::exists(straight / kCheckpointFileName)) << "checkpoints off: none left behind";

  // The flag is raised by the front end after the 7th row.
  const fs::path stopped = work.path() / "stopped";
  prepareOutputDirectory(stopped, false);
  volatile std::sig_atomic_t stop = 0;
  RunControl stopping = control;
  stopping.stop = &stop;
  stopping.onRow = [&stop](const TestRun& test) {
    if (test.series().rowCount() == 7) stop = 1;
  };
  LabTest first(p, specimen);
  const RunOutcome interrupted = runIn(stopped, p, first, specimen, stopping);
  EXPECT_EQ(interrupted.status, kRunInterrupted);
  EXPECT_EQ(interrupted.figures.endReason, "interrupted");
  EXPECT_EQ(first.series().rowCount(), 7u);
  ASSERT_TRUE(fs::exists(stopped / kCheckpointFileName));
  EXPECT_TRUE(fs::exists(stopped / "summary.json")) << "the outputs hold the state at the interruption";

  LabTest resumed(p, specimen);
  const CheckpointRunInfo info = restoreCheckpoint(readCheckpointFile(stopped / kCheckpointFileName), resumed);
  EXPECT_EQ(resumed.series().rowCount(), 7u);
  RunControl resuming = control;
  resuming.wallSecondsBefore = info.wallSeconds;
  RunVisuals visuals(stopped, specimen, p);
  visuals.restoreFrames(info.frames);
  ASSERT_EQ(runToEnd(stopped, p, specimen, resumed, visuals, resuming).status, kRunDone);
  for (const char* file : {"series.csv", "breaks.csv"}) {
    EXPECT_TRUE(readTextFile(straight / file) == readTextFile(stopped / file)) << file;
  }
}

TEST(RunSession, UnstableRunRollsBackToTheLastGoodRow) {
  testing::TempDir work("run_session", "unstable");
  // No bonds, no damping, the largest safety factor, stiff contacts and a platen at 500 m/s (as
  // regression/checkpoint_unstable_test.cpp): a few good rows, then unstable.
  SimulationParameters p = smallRun();
  p.material.contactStiffness = 3.0e10;
  p.run.maxDisplacement = 0.02;
  p.material.normalDamping = 0.0;
  p.material.tangentialDamping = 0.0;
  p.bonds.model = BondModel::None;
  p.loading.velocity = 500.0;
  p.run.timeStepSafety = 1.0;
  p.output.every = 10;
  const Specimen specimen = generateSpecimen(p.specimen);
  LabTest test(p, specimen);
  std::size_t rowsSeen = 0;
  RunControl control;
  control.plots = false;
  control.onRow = [&rowsSeen](const TestRun& t) { rowsSeen = t.series().rowCount(); };
  prepareOutputDirectory(work.path(), false);
  const RunOutcome outcome = runIn(work.path(), p, test, specimen, control);
  ASSERT_EQ(outcome.status, kRunUnstable);
  ASSERT_GT(rowsSeen, 1u) << "good rows before the instability";
  EXPECT_FALSE(outcome.figures.message.empty());
  EXPECT_EQ(test.series().rowCount(), rowsSeen) << "restored to the last row that was recorded in good state";
  EXPECT_EQ(test.series().last(channel::kStep), static_cast<double>(test.system().stepCount));
  EXPECT_TRUE(fs::exists(work.path() / kCheckpointFileName));
}

// runConfig, what a front end other than the command line calls for `polycrack run CONFIG --out
// DIR --set ...`: the same series.csv and breaks.csv, byte for byte, as the program; bad input is
// status 2 with the program's one line (without its "polycrack: " prefix) and writes nothing.
TEST(RunSession, RunConfigWritesWhatTheProgramWrites) {
  testing::TempDir work("run_session", "config");
  const std::string config = POLYCRACK_SOURCE_DIR "/examples/quick.toml";
  std::vector<std::string> cli{"run", config, "--out", "program", "--quiet", "--no-plots"};
  std::vector<std::string> overrides;
  const std::vector<std::string> small = testing::smallQuickRunOverrides();
  for (std::size_t k = 0; k + 1 < small.size(); k += 2) {
    cli.push_back(small[k]);
    cli.push_back(small[k + 1]);
    overrides.push_back(small[k + 1]);
  }
  ASSERT_EQ(testing::runPolycrack(cli, work.path()).status, 0);
  RunHooks hooks;
  hooks.control.plots = false;
  int started = 0, ended = 0;
  hooks.onStart = [&started](const TestRun&, const Specimen* specimen, int threads) {
    ++started;
    ASSERT_NE(specimen, nullptr);
    EXPECT_EQ(specimen->particles.size(), 64u);
    EXPECT_GE(threads, 1);
  };
  hooks.onEnd = [&ended](const TestRun& test, const RunOutcome& outcome) {
    ++ended;
    EXPECT_EQ(outcome.status, kRunDone);
    EXPECT_EQ(test.endReason(), EndReason::Collapse);
  };
  const RunReport report = runConfig({config, work.path() / "library", overrides, 1, false, {}}, hooks);
  EXPECT_EQ(report.status, kRunDone);
  EXPECT_TRUE(report.error.empty()) << report.error;
  EXPECT_EQ(report.figures.endReason, "collapse");
  EXPECT_EQ(started, 1);
  EXPECT_EQ(ended, 1);
  for (const char* file : {"series.csv", "breaks.csv"}) {
    const std::string a = readTextFile(work.path() / "program" / file), b = readTextFile(work.path() / "library" / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file;
  }

  const RunReport bad = runConfig({config, work.path() / "bad", {"material.friction=-1"}, 1, false, {}}, hooks);
  EXPECT_EQ(bad.status, kRunBadInput);
  const testing::ProcessResult program =
      testing::runPolycrack({"run", config, "--out", "bad", "--set", "material.friction=-1"}, work.path());
  EXPECT_EQ(program.status, kRunBadInput);
  EXPECT_EQ(program.err.substr(0, program.err.find('\n') + 1), "polycrack: " + bad.error + "\n");
  EXPECT_NE(bad.error.find("material.friction"), std::string::npos) << bad.error;
  EXPECT_FALSE(fs::exists(work.path() / "bad"));
  EXPECT_EQ(ended, 1) << "no run, no end";
}

}  // namespace
}  // namespace polycrack

// run/ensemble_plan and run/ensemble_run called directly, as a front end other than the program
// would (issue 16): an ensemble of three small realisations run in order writes the aggregates that
// `polycrack ensemble` writes for the same input, byte for byte; restarted after two realisations
// it skips them (their hooks are never asked for, their summary.json untouched) and ends with the
// same aggregates; a realisation stopped by its flag continues from its checkpoint to the series of
// an uninterrupted run; restart reads summary.json's end_reason; bad input comes back as lines.
// Small runs: the 4 cm specimen of 5 mm particles of ensemble_test.cpp, given as overrides.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "polycrack/reports/ensemble_results.hpp"
#include "polycrack/run/ensemble_plan.hpp"
#include "polycrack/run/ensemble_run.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;
using testing::readTextFile;

// 0.2 mm of platen travel: past the first breaks of seeds 1 to 3 (ensemble_test.cpp).
const std::vector<std::string> kSmallOverrides{
    "specimen.width=0.04", "specimen.height=0.04",  "specimen.particle_size=0.005", "run.max_displacement=0.0002",
    "output.every=200",    "output.vtk_every=0",    "output.checkpoint_every=0"};

const char* const kAggregates[] = {"realisations.csv", "statistics.csv", "crack_probability.csv"};

EnsembleRequest smallRequest(const fs::path& work, const std::string& out) {
  std::ofstream(work / "small.toml") << "[specimen]\nseed = 1\n";
  EnsembleRequest request;
  request.config = work / "small.toml";
  request.out = work / out;
  request.overrides = kSmallOverrides;
  request.threads = 1;
  return request;
}

// The same with DIR/runs/ made, as every ensemble starts.
EnsembleRequest preparedSmallRequest(const fs::path& work, const std::string& out) {
  const EnsembleRequest request = smallRequest(work, out);
  std::string error;
  EXPECT_TRUE(prepareEnsemble(request, &error)) << error;
  return request;
}

// The ensemble in order on this thread, as a front end without MPI runs it; `hooked` gets the run
// directories whose hooks were asked for (those that ran or resumed), `stop` is their stop flag.
struct InOrder {
  std::vector<RealisationReport> reports;
  std::vector<fs::path> hooked;
  volatile std::sig_atomic_t stop = 0;
  bool stopAfterFirstRow = false;
};

void runInOrder(const EnsembleRequest& request, EnsemblePlan& plan, InOrder& run) {
  RealisationHooks hooks;
  hooks.runHooks = [&run](const fs::path& dir) {
    run.hooked.push_back(dir);
    RunHooks h;
    h.control.plots = false;
    h.control.stop = &run.stop;
    if (run.stopAfterFirstRow) h.control.onRow = [&run](const TestRun&) { run.stop = 1; };
    return h;
  };
  for (std::size_t i = 0; i < plan.realisations.size(); ++i) {
    run.reports.push_back(runRealisation(request, plan, i, hooks));
    recordRealisation(request.out, plan, i, run.reports.back().status);
  }
  aggregateEnsemble(request, plan);
}

std::vector<std::string> programArguments(const std::string& out, const std::string& seeds) {
  std::vector<std::string> args{"ensemble", "small.toml", "--seeds", seeds, "--out", out, "--threads", "1", "--quiet", "--no-plots"};
  for (const std::string& o : kSmallOverrides) args.insert(args.end(), {"--set", o});
  return args;
}

TEST(EnsembleLibrary, InOrderEqualsTheProgramAndRestartSkipsWhatEnded) {
  const testing::TempDir work("ensemble_library", "aggregates");
  const EnsembleRequest request = preparedSmallRequest(work.path(), "library");
  EnsemblePlan plan = makeEnsemblePlan("1-3", "");
  InOrder full;
  runInOrder(request, plan, full);
  ASSERT_EQ(full.reports.size(), 3u);
  for (const RealisationReport& r : full.reports) {
    EXPECT_EQ(r.status, kRunDone);
    EXPECT_FALSE(r.skipped);
    EXPECT_TRUE(r.messages.empty()) << r.messages.front();
  }
  EXPECT_EQ(full.hooked, (std::vector<fs::path>{request.out / "runs/seed1", request.out / "runs/seed2",
                                                request.out / "runs/seed3"}));

  const testing::ProcessResult program = testing::runPolycrack(programArguments("program", "1-3"), work.path());
  ASSERT_EQ(program.status, 0) << program.err;
  for (const char* file : kAggregates) {
    EXPECT_EQ(readTextFile(request.out / file), readTextFile(work.path() / "program" / file)) << file;
  }
  for (const char* seed : {"seed1", "seed2", "seed3"}) {
    for (const char* file : {"series.csv", "breaks.csv", "config.toml"}) {
      EXPECT_EQ(readTextFile(request.out / "runs" / seed / file), readTextFile(work.path() / "program/runs" / seed / file))
          << seed << "/" << file;
    }
  }

  // Stopped after two realisations: seed3 not run, no aggregates yet.
  const fs::path stopped = work.path() / "stopped";
  fs::copy(request.out, stopped, fs::copy_options::recursive);
  fs::remove_all(stopped / "runs/seed3");
  for (const char* file : kAggregates) fs::remove(stopped / file);
  const fs::file_time_type before1 = fs::last_write_time(stopped / "runs/seed1/summary.json");
  const fs::file_time_type before2 = fs::last_write_time(stopped / "runs/seed2/summary.json");
  EXPECT_EQ(endedRealisationStatus(stopped / "runs/seed1"), kRunDone);
  EXPECT_EQ(endedRealisationStatus(stopped / "runs/seed3"), -1);

  EnsembleRequest restart = request;
  restart.out = stopped;
  EnsemblePlan again = makeEnsemblePlan("1-3", "");
  InOrder resumed;
  runInOrder(restart, again, resumed);
  ASSERT_EQ(resumed.reports.size(), 3u);
  EXPECT_TRUE(resumed.reports[0].skipped);
  EXPECT_TRUE(resumed.reports[1].skipped);
  EXPECT_FALSE(resumed.reports[2].skipped);
  EXPECT_EQ(resumed.hooked, std::vector<fs::path>{stopped / "runs/seed3"}) << "only seed3 ran";
  EXPECT_EQ(fs::last_write_time(stopped / "runs/seed1/summary.json"), before1);
  EXPECT_EQ(fs::last_write_time(stopped / "runs/seed2/summary.json"), before2);
  for (const char* file : kAggregates) {
    EXPECT_EQ(readTextFile(stopped / file), readTextFile(work.path() / "program" / file)) << file;
  }
  EXPECT_EQ(again.realisations[0].peakStress, plan.realisations[0].peakStress) << "numbers read back";
}

TEST(EnsembleLibrary, StoppedRealisationContinuesFromItsCheckpoint) {
  const testing::TempDir work("ensemble_library", "stop");
  const EnsembleRequest request = preparedSmallRequest(work.path(), "library");
  EnsemblePlan plan = makeEnsemblePlan("2", "");
  const fs::path run = request.out / "runs/seed2";

  InOrder stopped;
  stopped.stopAfterFirstRow = true;
  runInOrder(request, plan, stopped);
  ASSERT_EQ(stopped.reports.at(0).status, kRunInterrupted);
  EXPECT_EQ(endedRealisationStatus(run), -1) << "an interrupted run is not an ended one";
  EXPECT_TRUE(fs::exists(run / "checkpoint.bin"));
  EXPECT_NE(readTextFile(request.out / "realisations.csv").find(",130,seed2\n"), std::string::npos) << "recorded";

  EnsemblePlan again = makeEnsemblePlan("2", "");
  InOrder continued;
  runInOrder(request, again, continued);
  ASSERT_EQ(continued.reports.at(0).status, kRunDone) << continued.reports[0].messages.size();
  EXPECT_FALSE(continued.reports[0].skipped);
  EXPECT_EQ(continued.hooked, std::vector<fs::path>{run});

  const testing::ProcessResult program = testing::runPolycrack(programArguments("program", "2"), work.path());
  ASSERT_EQ(program.status, 0) << program.err;
  for (const char* file : {"series.csv", "breaks.csv"}) {
    EXPECT_EQ(readTextFile(run / file), readTextFile(work.path() / "program/runs/seed2" / file)) << file;
  }
}

TEST(EnsembleLibrary, RestartReadsTheEndReasonOfSummaryJson) {
  const testing::TempDir work("ensemble_library", "restart");
  const auto summary = [&](const char* name, const char* text) {
    fs::create_directories(work.path() / name);
    std::ofstream(work.path() / name / "summary.json") << text;
    return work.path() / name;
  };
  EXPECT_EQ(endedRealisationStatus(work.path() / "none"), -1) << "not started";
  EXPECT_EQ(endedRealisationStatus(summary("partial", "{\"end_reason\": \"max_disp")), -1) << "cut short";
  EXPECT_EQ(endedRealisationStatus(summary("interrupted", R"({"end_reason": "interrupted"})")), -1);
  EXPECT_EQ(endedRealisationStatus(summary("unstable", R"({"end_reason": "unstable"})")), kRunUnstable);
  EXPECT_EQ(endedRealisationStatus(summary("done", R"({"end_reason": "max_displacement"})")), kRunDone);
  EXPECT_EQ(endedRealisationStatus(summary("collapse", R"({"end_reason": "collapse"})")), kRunDone);
}

TEST(EnsembleLibrary, BadInputComesBackAsLines) {
  const testing::TempDir work("ensemble_library", "bad_input");
  EnsembleRequest request = smallRequest(work.path(), "ens");
  std::string error;
  request.overrides.push_back("run.max_displacement=-1");
  EXPECT_FALSE(prepareEnsemble(request, &error));
  EXPECT_EQ(error, "--set run.max_displacement=-1: run.max_displacement = -1 m: must be > 0");
  EXPECT_FALSE(fs::exists(request.out)) << "nothing written before the input is valid";

  std::ofstream(work.path() / "afile") << "";
  request = smallRequest(work.path(), "afile/ens");
  EXPECT_FALSE(prepareEnsemble(request, &error));
  EXPECT_EQ(error.rfind("cannot create '" + (request.out / "runs").string() + "': ", 0), 0u) << error;

  // An invalid swept value: its realisation ends with status 2 and the config's message, unprinted,
  // and its crack map stays empty; the ensemble goes on.
  request = preparedSmallRequest(work.path(), "ens");
  EnsemblePlan plan = makeEnsemblePlan("1", "run.max_displacement=-1");
  const RealisationReport report = runRealisation(request, plan, 0, {});
  EXPECT_EQ(report.status, kRunBadInput);
  EXPECT_EQ(report.messages, std::vector<std::string>{"--set run.max_displacement=-1: run.max_displacement = -1 m: must be > 0"});
  recordRealisation(request.out, plan, 0, report.status);
  aggregateEnsemble(request, plan);
  EXPECT_EQ(readTextFile(request.out / "crack_probability.csv"), "run.max_displacement,ix,iy,x_m,y_m,runs,fraction\n");
  EXPECT_NE(readTextFile(request.out / "realisations.csv").find("\n1,-1,nan,"), std::string::npos);
}

}  // namespace
}  // namespace polycrack

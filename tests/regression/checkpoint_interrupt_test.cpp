// Interrupt and resume, end to end (issue 7): a run stopped by SIGINT, SIGTERM or SIGKILL and
// continued with `polycrack resume DIR` writes the same series.csv, breaks.csv, events.csv, vtk/run.pvd and
// summary numbers (wall time aside) as the same run uninterrupted, bit for bit; a damaged
// checkpoint is refused with status 2 and one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/process.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;
using testing::readTextFile;
using testing::runPolycrack;
using testing::startPolycrack;
using testing::waitFor;
using testing::waitUntil;

// 64 particles of 5 mm in a 4 cm square, to collapse in about 170 rows (8,500 steps): the
// uninterrupted run takes about a second, so a signal after the first checkpoint (row 10) lands
// early in the run. Frames every 20 rows, checkpoints every 10. The plots (matplotlib, 1.5 s a
// run) are left out.
const char* kConfig = R"(
[specimen]
width = 0.04
height = 0.04
particle_size = 0.005
seed = 3
[loading]
velocity = 0.2
[run]
max_displacement = 0.002
[output]
every = 50
vtk_every = 20
checkpoint_every = 10
)";

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::size_t lineCount(const fs::path& file) {
  const std::string text = readTextFile(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

class Interrupt : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    work_ = fs::temp_directory_path() / ("polycrack_interrupt_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
    std::ofstream(work_ / "small.toml") << kConfig;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(work_);
  }

  // The uninterrupted run, in work_/reference.
  void runReference() {
    const testing::ProcessResult r = runPolycrack({"run", "small.toml", "--out", "reference", "--quiet", "--no-plots"}, work_);
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(readJson(work_ / "reference" / "summary.json")["end_reason"], "collapse");
    ASSERT_GT(lineCount(work_ / "reference" / "breaks.csv"), 1u) << "the run must break bars";
  }

  // Starts `args`, waits until `ready()` holds, sends `signal`, and returns the exit status.
  template <class Ready>
  int signalWhen(const std::vector<std::string>& args, Ready ready, int signal) {
    const pid_t pid = startPolycrack(args, work_, work_ / "stdout.txt", work_ / "stderr.txt");
    int ended = -1;
    if (!waitUntil(pid, ready, &ended) || ended >= 0) {
      ADD_FAILURE() << "the process ended (status " << ended << ") before it could be signalled: "
                    << readTextFile(work_ / "stderr.txt");
      if (ended < 0) {
        ::kill(pid, SIGKILL);
        waitFor(pid);
      }
      return ended;
    }
    ::kill(pid, signal);
    return waitFor(pid);
  }

  int interruptRun(int signal) {
    const fs::path checkpoint = work_ / "run" / "checkpoint.bin";
    return signalWhen({"run", "small.toml", "--out", "run", "--quiet", "--no-plots"}, [&] { return fs::exists(checkpoint); },
                      signal);
  }

  // Outputs of `dir` against the reference: tables and the ParaView collection byte for byte,
  // the summary number for number except the wall-time and memory figures.
  void expectSameAsReference(const std::string& dir) {
    const fs::path a = work_ / "reference", b = work_ / dir;
    for (const char* file : {"series.csv", "breaks.csv", "events.csv", "vtk/run.pvd", "config.toml"}) {
      EXPECT_EQ(readTextFile(a / file), readTextFile(b / file)) << file << " differs";
    }
    nlohmann::json sa = readJson(a / "summary.json"), sb = readJson(b / "summary.json");
    for (const char* key : {"wall_s", "particle_steps_per_s", "peak_memory_mib"}) {
      sa.erase(key);
      sb.erase(key);
    }
    EXPECT_EQ(sa, sb) << "summary.json differs beyond the wall-time and memory figures";
  }

  fs::path work_;
};

TEST_F(Interrupt, SigintTwiceThenResumeGivesTheUninterruptedOutputs) {
  runReference();
  const std::size_t referenceRows = lineCount(work_ / "reference" / "series.csv");

  ASSERT_EQ(interruptRun(SIGINT), 130);
  const nlohmann::json stopped = readJson(work_ / "run" / "summary.json");
  EXPECT_EQ(stopped["end_reason"], "interrupted");
  EXPECT_LT(lineCount(work_ / "run" / "series.csv"), referenceRows) << "interrupted before the end";

  // Interrupt the resumed run as well, once it has loaded the checkpoint.
  const fs::path out = work_ / "stdout.txt";
  ASSERT_EQ(signalWhen({"resume", "run", "--no-plots"}, [&] { return readTextFile(out).find("resuming") != std::string::npos; },
                       SIGINT),
            130);

  const testing::ProcessResult resumed = runPolycrack({"resume", "run", "--quiet", "--no-plots"}, work_);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expectSameAsReference("run");

  // The run is complete: resuming again has nothing to do and changes nothing.
  const testing::ProcessResult again = runPolycrack({"resume", "run"}, work_);
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("nothing to resume"), std::string::npos) << again.out;
  expectSameAsReference("run");
}

// A 3D run stopped by SIGINT says where its checkpoint is and how to continue, as a plane one
// does, and the resume finishes it (the 3D cube of 64 cells, 25 mm, at 1 m/s to 3 per mille,
// checkpoints every 2 rows).
TEST_F(Interrupt, A3DRunStoppedBySigintTellsHowToContinueAndResumes) {
  std::ofstream(work_ / "cube3d.toml") << "[specimen]\ndimensions = 3\nwidth = 0.1\nheight = 0.1\ndepth = 0.1\n"
                                          "particle_size = 0.025\n[loading]\nvelocity = 1.0\n[run]\n"
                                          "max_displacement = 0.0003\n[output]\nevery = 10\nvtk_every = 0\n"
                                          "checkpoint_every = 2\n";
  const fs::path checkpoint = work_ / "run3d" / "checkpoint.bin";
  ASSERT_EQ(signalWhen({"run", "cube3d.toml", "--out", "run3d", "--no-plots"}, [&] { return fs::exists(checkpoint); },
                       SIGINT),
            130);
  const std::string err = readTextFile(work_ / "stderr.txt");
  EXPECT_NE(err.find("continue with: polycrack resume run3d"), std::string::npos) << err;
  const testing::ProcessResult resumed = runPolycrack({"resume", "run3d", "--quiet", "--no-plots"}, work_);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(readJson(work_ / "run3d" / "summary.json")["end_reason"], "max_displacement");
}

TEST_F(Interrupt, SigtermThenResumeWithOtherThreadCountGivesTheUninterruptedOutputs) {
  runReference();
  ASSERT_EQ(interruptRun(SIGTERM), 130);
  EXPECT_EQ(readJson(work_ / "run" / "summary.json")["end_reason"], "interrupted");
  const testing::ProcessResult resumed = runPolycrack({"resume", "run", "--quiet", "--no-plots", "--threads", "1"}, work_);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const fs::path a = work_ / "reference", b = work_ / "run";
  for (const char* file : {"series.csv", "breaks.csv", "events.csv", "vtk/run.pvd"}) {
    EXPECT_EQ(readTextFile(a / file), readTextFile(b / file)) << file << " differs";
  }
}

// A job killed outright (SIGKILL, e.g. by a cluster's scheduler after its grace period) resumes
// from its last periodic checkpoint.
TEST_F(Interrupt, SigkillThenResumeFromPeriodicCheckpointGivesTheUninterruptedOutputs) {
  runReference();
  ASSERT_EQ(interruptRun(SIGKILL), 128 + SIGKILL);
  const testing::ProcessResult resumed = runPolycrack({"resume", "run", "--quiet", "--no-plots"}, work_);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expectSameAsReference("run");
}

TEST_F(Interrupt, DamagedCheckpointIsRefusedWithOneLine) {
  ASSERT_EQ(interruptRun(SIGINT), 130);
  const fs::path checkpoint = work_ / "run" / "checkpoint.bin";
  const std::string good = readTextFile(checkpoint);
  const std::string series = readTextFile(work_ / "run" / "series.csv");
  ASSERT_GT(good.size(), 1000u);
  struct Damage {
    const char* what;
    std::string bytes;
    const char* message;
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  std::string newer = good;
  newer[8] = 99;  // format version 99
  const Damage damages[] = {
      {"truncated to half", good.substr(0, good.size() / 2), "truncated checkpoint"},
      {"truncated inside the header", good.substr(0, 20), "truncated checkpoint"},
      {"one bit flipped", flipped, "checksum mismatch"},
      {"a newer format", newer, "newer polycrack"},
      {"foreign", "PK\x03\x04 this is a zip file, not a checkpoint", "not a polycrack checkpoint"},
      {"empty", "", "empty file"},
  };
  for (const Damage& d : damages) {
    std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << d.bytes;
    const testing::ProcessResult r = runPolycrack({"resume", "run", "--quiet", "--no-plots"}, work_);
    EXPECT_EQ(r.status, 2) << d.what;
    EXPECT_NE(r.err.find(d.message), std::string::npos) << d.what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << d.what << ": one line: " << r.err;
    EXPECT_EQ(readTextFile(work_ / "run" / "series.csv"), series) << d.what << ": outputs untouched";
  }
  fs::remove(checkpoint);
  const testing::ProcessResult missing = runPolycrack({"resume", "run"}, work_);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no checkpoint"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace polycrack

#include "polycrack/run/run_session.hpp"

#include <sys/resource.h>

#include <chrono>
#include <string>

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/sim/system_state.hpp"

namespace polycrack {
namespace fs = std::filesystem;
namespace {

bool stopRequested(const RunControl& control) { return control.stop != nullptr && *control.stop != 0; }

}  // namespace

// The plane test's artifacts: its state as a checkpoint payload (the last good one kept in
// memory, sealed into DIR/checkpoint.bin), its VTK frames and pictures (reports/run_visuals), its
// breaks, events, cracks and summary.
class RunSession::PlaneArtifacts final : public RunArtifacts {
 public:
  PlaneArtifacts(fs::path dir, const SimulationParameters& parameters, const Specimen& specimen, LabTest& test,
                 RunVisuals& visuals)
      : dir_(std::move(dir)),
        parameters_(parameters),
        specimen_(specimen),
        test_(test),
        visuals_(visuals),
        specimenFingerprint_(systemFingerprint(test.system())) {}

  TestRun& test() override { return test_; }
  void keepState(double wallSeconds) override { lastGood_ = checkpointPayload(wallSeconds); }
  void restoreKeptState() override { restoreCheckpointPayload(lastGood_, "the last good state", test_); }
  bool writesCheckpoints() const override { return true; }
  void writeCheckpoint() override { writeCheckpointFile(dir_ / kCheckpointFileName, sealCheckpoint(lastGood_)); }
  void writeFrame() override {
    visuals_.writeFrame(test_.system(), test_.emission(), test_.series().last(channel::kTime), "");
  }
  void writeRunningTables() override {
    writeBreaks(dir_ / "breaks.csv", test_.system().breaks, test_.system().bonds.phasePair);
    writeEvents(dir_ / "events.csv", test_.emission());
  }
  // Every output of the run as it stands (also after an interruption or instability).
  void writeOutputs(const RunFigures& figures, bool plots) override {
    writeBreaks(dir_ / "breaks.csv", test_.system().breaks, test_.system().bonds.phasePair);
    const CrackAnalysis cracks = analyseCracks(test_);
    writeCracks(dir_ / "cracks.csv", cracks);
    writeCrackFaces(dir_ / "crack_faces.csv", cracks);
    writeEvents(dir_ / "events.csv", test_.emission());
    visuals_.writeFrame(test_.system(), test_.emission(), test_.system().time, "final");
    visuals_.writeCrackPictures(test_);
    writeJson(dir_ / "summary.json",
              makeSummary(test_, figures, parametersToJson(parameters_), specimen_.subParticleCount, cracks));
    if (plots) visuals_.writePlots();
  }

  std::string checkpointPayload(double wallSeconds) const override {
    std::string bytes;
    encodeCheckpointPayload(test_, parameters_, {wallSeconds, visuals_.frames()}, specimenFingerprint_, &bytes);
    return bytes;
  }

 private:
  fs::path dir_;
  const SimulationParameters& parameters_;
  const Specimen& specimen_;
  LabTest& test_;
  RunVisuals& visuals_;
  std::uint64_t specimenFingerprint_;  // of the test's fixed data, for every encoding (computed once)
  std::string lastGood_;  // the state after the last good output row, encoded (0.7 ms for the paper's cube)
};

double peakResidentMemoryMib() {
  struct rusage usage {};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

RunSession::RunSession(fs::path dir, const SimulationParameters& parameters, const Specimen& specimen, LabTest& test,
                       RunVisuals& visuals, RunControl control)
    : dir_(std::move(dir)),
      parameters_(parameters),
      plane_(std::make_unique<PlaneArtifacts>(dir_, parameters, specimen, test, visuals)),
      artifacts_(*plane_),
      test_(test),
      control_(std::move(control)),
      start_(std::chrono::steady_clock::now()) {
  artifacts_.keepState(wallSeconds());
}

RunSession::RunSession(fs::path dir, const SimulationParameters& parameters, RunArtifacts& artifacts,
                       RunControl control)
    : dir_(std::move(dir)),
      parameters_(parameters),
      artifacts_(artifacts),
      test_(artifacts.test()),
      control_(std::move(control)),
      start_(std::chrono::steady_clock::now()) {
  artifacts_.keepState(wallSeconds());
}

RunSession::~RunSession() = default;

double RunSession::wallSeconds() const {
  return control_.wallSecondsBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string RunSession::checkpointPayload() const { return artifacts_.checkpointPayload(wallSeconds()); }

bool RunSession::advanceRow() {
  if (!test_.advance()) return false;
  const std::size_t rows = test_.series().rowCount();
  const std::int64_t vtkEvery = parameters_.output.vtkEvery;
  const std::int64_t checkpointEvery = artifacts_.writesCheckpoints() ? parameters_.output.checkpointEvery : 0;
  if (control_.onRow) control_.onRow(test_);
  if (vtkEvery > 0 && rows % static_cast<std::size_t>(vtkEvery) == 0) {
    artifacts_.writeFrame();
    writeSeries(dir_ / "series.csv", test_.series());
  }
  artifacts_.keepState(wallSeconds());
  if (checkpointEvery > 0 && rows % static_cast<std::size_t>(checkpointEvery) == 0) {
    artifacts_.writeCheckpoint();
    writeSeries(dir_ / "series.csv", test_.series());
    artifacts_.writeRunningTables();
  }
  return true;
}

RunOutcome RunSession::finish() {
  const fs::path checkpointFile = dir_ / kCheckpointFileName;
  const bool checkpoints = artifacts_.writesCheckpoints();
  RunOutcome outcome;
  RunFigures& figures = outcome.figures;
  figures.threads = control_.threads;
  const EndReason reason = test_.endReason();
  if (reason == EndReason::Unstable) {
    figures.endReason = endReasonName(reason);
    figures.message = test_.instability().message;
    // Back to the last good state, exactly: its outputs are written and its checkpoint kept.
    artifacts_.restoreKeptState();
    if (checkpoints) artifacts_.writeCheckpoint();
    outcome.status = kRunUnstable;
  } else if (reason != EndReason::Running) {
    figures.endReason = endReasonName(reason);
    // The run is complete: its final state replaces the last checkpoint (resume then has nothing
    // to do); with checkpoints off, an older checkpoint (of an interruption) is removed.
    if (checkpoints && parameters_.output.checkpointEvery > 0) {
      artifacts_.keepState(wallSeconds());
      artifacts_.writeCheckpoint();
    } else {
      std::error_code ignored;
      fs::remove(checkpointFile, ignored);
    }
  } else {
    figures.endReason = "interrupted";
    if (checkpoints) {
      figures.message = "interrupted by a signal; outputs hold the state at the interruption; continue with "
                        "`polycrack resume " + dir_.string() + "`";
      artifacts_.writeCheckpoint();
    } else {
      figures.message = "interrupted by a signal; outputs hold the state at the interruption (this test has no "
                        "checkpoint to resume from yet)";
    }
    outcome.status = kRunInterrupted;
  }
  figures.wallSeconds = wallSeconds();
  figures.peakMemoryMib = peakResidentMemoryMib();
  writeSeries(dir_ / "series.csv", test_.series());
  artifacts_.writeOutputs(figures, control_.plots);
  return outcome;
}

RunOutcome runToEnd(const fs::path& dir, const SimulationParameters& parameters, const Specimen& specimen,
                    LabTest& test, RunVisuals& visuals, const RunControl& control) {
  RunSession session(dir, parameters, specimen, test, visuals, control);
  while (!stopRequested(control) && session.advanceRow()) {
  }
  return session.finish();
}

RunOutcome runToEnd(const fs::path& dir, const SimulationParameters& parameters, RunArtifacts& artifacts,
                    const RunControl& control) {
  RunSession session(dir, parameters, artifacts, control);
  while (!stopRequested(control) && session.advanceRow()) {
  }
  return session.finish();
}

}  // namespace polycrack

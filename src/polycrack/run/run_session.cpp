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

// Writes every output of the run as it stands (also after an interruption or instability).
void writeRunOutputs(const fs::path& dir, const LabTest& test, const SimulationParameters& parameters,
                     const Specimen& specimen, const RunFigures& figures, RunVisuals& visuals, bool plots) {
  writeSeries(dir / "series.csv", test.series());
  writeBreaks(dir / "breaks.csv", test.system().breaks, test.system().bonds.phasePair);
  const CrackAnalysis cracks = analyseCracks(test);
  writeCracks(dir / "cracks.csv", cracks);
  writeCrackFaces(dir / "crack_faces.csv", cracks);
  writeEvents(dir / "events.csv", test.emission());
  visuals.writeFrame(test.system(), test.emission(), test.system().time, "final");
  visuals.writeCrackPictures(test);
  writeJson(dir / "summary.json",
            makeSummary(test, figures, parametersToJson(parameters), specimen.subParticleCount, cracks));
  if (plots) visuals.writePlots();
}

bool stopRequested(const RunControl& control) { return control.stop != nullptr && *control.stop != 0; }

}  // namespace

double peakResidentMemoryMib() {
  struct rusage usage {};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

RunSession::RunSession(fs::path dir, const SimulationParameters& parameters, const Specimen& specimen, LabTest& test,
                       RunVisuals& visuals, RunControl control)
    : dir_(std::move(dir)),
      parameters_(parameters),
      specimen_(specimen),
      test_(test),
      visuals_(visuals),
      control_(std::move(control)),
      start_(std::chrono::steady_clock::now()),
      specimenFingerprint_(systemFingerprint(test.system())) {
  keepLastGood();
}

double RunSession::wallSeconds() const {
  return control_.wallSecondsBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RunSession::keepLastGood() {
  encodeCheckpointPayload(test_, parameters_, {wallSeconds(), visuals_.frames()}, specimenFingerprint_, &lastGood_);
}

std::string RunSession::checkpointPayload() const {
  std::string payload;
  encodeCheckpointPayload(test_, parameters_, {wallSeconds(), visuals_.frames()}, specimenFingerprint_, &payload);
  return payload;
}

bool RunSession::advanceRow() {
  if (!test_.advance()) return false;
  const std::size_t rows = test_.series().rowCount();
  const std::int64_t vtkEvery = parameters_.output.vtkEvery;
  const std::int64_t checkpointEvery = parameters_.output.checkpointEvery;
  if (control_.onRow) control_.onRow(test_);
  if (vtkEvery > 0 && rows % static_cast<std::size_t>(vtkEvery) == 0) {
    visuals_.writeFrame(test_.system(), test_.emission(), test_.series().last(channel::kTime), "");
    writeSeries(dir_ / "series.csv", test_.series());
  }
  keepLastGood();
  if (checkpointEvery > 0 && rows % static_cast<std::size_t>(checkpointEvery) == 0) {
    writeCheckpointFile(dir_ / kCheckpointFileName, sealCheckpoint(lastGood_));
    writeSeries(dir_ / "series.csv", test_.series());
    writeBreaks(dir_ / "breaks.csv", test_.system().breaks, test_.system().bonds.phasePair);
    writeEvents(dir_ / "events.csv", test_.emission());
  }
  return true;
}

RunOutcome RunSession::finish() {
  const fs::path checkpointFile = dir_ / kCheckpointFileName;
  RunOutcome outcome;
  RunFigures& figures = outcome.figures;
  figures.threads = control_.threads;
  const EndReason reason = test_.endReason();
  if (reason == EndReason::Unstable) {
    figures.endReason = endReasonName(reason);
    figures.message = test_.instability().message;
    // Back to the last good state, exactly: its outputs are written and its checkpoint kept.
    restoreCheckpointPayload(lastGood_, "the last good state", test_);
    writeCheckpointFile(checkpointFile, sealCheckpoint(lastGood_));
    outcome.status = kRunUnstable;
  } else if (reason != EndReason::Running) {
    figures.endReason = endReasonName(reason);
    // The run is complete: its final state replaces the last checkpoint (resume then has nothing
    // to do); with checkpoints off, an older checkpoint (of an interruption) is removed.
    if (parameters_.output.checkpointEvery > 0) {
      keepLastGood();
      writeCheckpointFile(checkpointFile, sealCheckpoint(lastGood_));
    } else {
      std::error_code ignored;
      fs::remove(checkpointFile, ignored);
    }
  } else {
    figures.endReason = "interrupted";
    figures.message = "interrupted by a signal; outputs hold the state at the interruption; continue with "
                      "`polycrack resume " + dir_.string() + "`";
    writeCheckpointFile(checkpointFile, sealCheckpoint(lastGood_));
    outcome.status = kRunInterrupted;
  }
  figures.wallSeconds = wallSeconds();
  figures.peakMemoryMib = peakResidentMemoryMib();
  writeRunOutputs(dir_, test_, parameters_, specimen_, figures, visuals_, control_.plots);
  return outcome;
}

RunOutcome runToEnd(const fs::path& dir, const SimulationParameters& parameters, const Specimen& specimen,
                    LabTest& test, RunVisuals& visuals, const RunControl& control) {
  RunSession session(dir, parameters, specimen, test, visuals, control);
  while (!stopRequested(control) && session.advanceRow()) {
  }
  return session.finish();
}

}  // namespace polycrack

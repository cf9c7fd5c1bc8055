#include "polycrack/run/run_session.hpp"

#include <sys/resource.h>

#include <chrono>
#include <string>

#include "polycrack/io/checkpoint/checkpoint.hpp"
#include "polycrack/io/config/config.hpp"

namespace polycrack {
namespace fs = std::filesystem;
namespace {

// Writes every output of the run as it stands (also after an interruption or instability).
void writeRunOutputs(const fs::path& dir, const LabTest& test, const SimulationParameters& parameters,
                     const Specimen& specimen, const RunFigures& figures, RunVisuals& visuals, bool plots) {
  writeSeries(dir / "series.csv", test.series());
  writeBreaks(dir / "breaks.csv", test.system().breaks);
  const CrackAnalysis cracks = analyseCracks(test);
  writeCracks(dir / "cracks.csv", cracks);
  writeCrackFaces(dir / "crack_faces.csv", cracks);
  visuals.writeFrame(test.system(), test.system().time, "final");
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

RunOutcome runToEnd(const fs::path& dir, const SimulationParameters& parameters, const Specimen& specimen,
                    LabTest& test, RunVisuals& visuals, const RunControl& control) {
  const fs::path checkpointFile = dir / kCheckpointFileName;
  const std::int64_t vtkEvery = parameters.output.vtkEvery;
  const std::int64_t checkpointEvery = parameters.output.checkpointEvery;
  const auto start = std::chrono::steady_clock::now();
  const auto wallSeconds = [&] {
    return control.wallSecondsBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // The state after the last good output row, encoded (a few ms for thousands of particles).
  std::string lastGood;
  const auto keepLastGood = [&] { encodeCheckpointPayload(test, parameters, {wallSeconds(), visuals.frames()}, &lastGood); };
  keepLastGood();

  while (!stopRequested(control) && test.advance()) {
    const std::size_t rows = test.series().rowCount();
    if (control.onRow) control.onRow(test);
    if (vtkEvery > 0 && rows % static_cast<std::size_t>(vtkEvery) == 0) {
      visuals.writeFrame(test.system(), test.series().last(channel::kTime), "");
      writeSeries(dir / "series.csv", test.series());
    }
    keepLastGood();
    if (checkpointEvery > 0 && rows % static_cast<std::size_t>(checkpointEvery) == 0) {
      writeCheckpointFile(checkpointFile, sealCheckpoint(lastGood));
      writeSeries(dir / "series.csv", test.series());
      writeBreaks(dir / "breaks.csv", test.system().breaks);
    }
  }

  RunOutcome outcome;
  RunFigures& figures = outcome.figures;
  figures.threads = control.threads;
  const EndReason reason = test.endReason();
  if (reason == EndReason::Unstable) {
    figures.endReason = endReasonName(reason);
    figures.message = test.instability().message;
    // Back to the last good state, exactly: its outputs are written and its checkpoint kept.
    restoreCheckpointPayload(lastGood, "the last good state", test);
    writeCheckpointFile(checkpointFile, sealCheckpoint(lastGood));
    outcome.status = kRunUnstable;
  } else if (reason != EndReason::Running) {
    figures.endReason = endReasonName(reason);
    // The run is complete: its final state replaces the last checkpoint (resume then has nothing
    // to do); with checkpoints off, an older checkpoint (of an interruption) is removed.
    if (checkpointEvery > 0) {
      keepLastGood();
      writeCheckpointFile(checkpointFile, sealCheckpoint(lastGood));
    } else {
      std::error_code ignored;
      fs::remove(checkpointFile, ignored);
    }
  } else {
    figures.endReason = "interrupted";
    figures.message = "interrupted by a signal; outputs hold the state at the interruption; continue with "
                      "`polycrack resume " + dir.string() + "`";
    writeCheckpointFile(checkpointFile, sealCheckpoint(lastGood));
    outcome.status = kRunInterrupted;
  }
  figures.wallSeconds = wallSeconds();
  figures.peakMemoryMib = peakResidentMemoryMib();
  writeRunOutputs(dir, test, parameters, specimen, figures, visuals, control.plots);
  return outcome;
}

}  // namespace polycrack

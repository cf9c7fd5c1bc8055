#include "polycrack/run/run3d.hpp"

#include <cstdio>

#include "polycrack/config/config.hpp"
#include "polycrack/reports/crack_sections3d.hpp"
#include "polycrack/reports/plot_process.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace fs = std::filesystem;

Compression3DArtifacts::Compression3DArtifacts(fs::path dir, const SimulationParameters& parameters,
                                               Compression3DTest& test)
    : dir_(std::move(dir)),
      parameters_(parameters),
      test_(test),
      frames_(dir_),
      modelFingerprint_(test.modelFingerprint()) {}

void Compression3DArtifacts::keepState(double wallSeconds) {
  encodeCheckpointPayload(test_, parameters_, {wallSeconds, frames_.entries()}, modelFingerprint_, &lastGood_);
}

std::string Compression3DArtifacts::checkpointPayload(double wallSeconds) const {
  std::string bytes;
  encodeCheckpointPayload(test_, parameters_, {wallSeconds, frames_.entries()}, modelFingerprint_, &bytes);
  return bytes;
}

void Compression3DArtifacts::restoreKeptState() {
  restoreCheckpointPayload(lastGood_, "the last good state", test_);
}

void Compression3DArtifacts::writeCheckpoint() {
  writeCheckpointFile(dir_ / kCheckpointFileName, sealCheckpoint(lastGood_));
}

void Compression3DArtifacts::writeRunningTables() { writeBreaks3D(dir_ / "breaks.csv", test_); }

void Compression3DArtifacts::writeOutputs(const RunFigures& figures, bool plots) {
  writeBreaks3D(dir_ / "breaks.csv", test_);
  if (parameters_.output.vtkEvery > 0) frames_.write(test_);
  writeCrackSections3D(dir_ / "pictures", test_);
  writeJson(dir_ / "summary.json", makeSummary3D(test_, figures, parametersToJson(parameters_)));
  if (!plots) return;
  // the pictures of series.csv and breaks.csv by the plane run's script (stress-strain, strain ratio, damage)
  if (const std::optional<std::string> failure = runPlotScript("plot_run.py", dir_)) {
    std::fprintf(stderr, "polycrack: warning: the plots were not drawn: %s\n", failure->c_str());
  }
}

bool checkRunInput3D(const RunRequest& request, const SimulationParameters& parameters, Specimen3D* specimen,
                     std::optional<Compression3DTest>* test, std::string* error) {
  try {
    *specimen = generateSpecimen3D(parameters.specimen);
    test->emplace(parameters, *specimen);
    return true;
  } catch (const SpecimenError& e) {
    *error = request.config.string() + ": " + e.what();
  }
  return false;
}

namespace {

// The run of a prepared test in `dir` to its end, with its artifacts (the frames of a resume).
RunReport runPrepared3D(const fs::path& dir, const SimulationParameters& parameters, Compression3DTest& test, int threads,
                        double wallSecondsBefore, std::vector<PvdEntry> frames, const RunHooks& hooks) {
  if (hooks.onStart) hooks.onStart(test, nullptr, threads);
  Compression3DArtifacts artifacts(dir, parameters, test);
  artifacts.restoreFrames(std::move(frames));
  RunControl control = hooks.control;
  control.threads = threads;
  control.wallSecondsBefore = wallSecondsBefore;
  const RunOutcome outcome = runToEnd(dir, parameters, artifacts, control);
  if (hooks.onEnd) hooks.onEnd(test, outcome);
  RunReport report;
  report.status = outcome.status;
  report.figures = outcome.figures;
  return report;
}

RunReport badInput3D(std::string message) {
  RunReport report;
  report.status = kRunBadInput;
  report.error = std::move(message);
  return report;
}

}  // namespace

RunReport runConfig3D(const RunRequest& request, SimulationParameters parameters, const RunHooks& hooks) {
  const int threads = applyThreads(parameters, request.threads);
  Specimen3D specimen;
  std::optional<Compression3DTest> built;
  std::string error;
  if (!checkRunInput3D(request, parameters, &specimen, &built, &error) ||
      !prepareRunDirectory(request.out, request.force, parameters, &error)) {
    return badInput3D(error);
  }
  return runPrepared3D(request.out, parameters, *built, threads, 0.0, {}, hooks);
}

RunReport resumeRun3D(const fs::path& dir, const Checkpoint& checkpoint, SimulationParameters parameters, int threads,
                      const RunHooks& hooks) {
  const int team = applyThreads(parameters, threads);
  Specimen3D specimen;
  std::optional<Compression3DTest> built;
  std::string error;
  RunRequest request;
  request.config = checkpoint.source;
  if (!checkRunInput3D(request, parameters, &specimen, &built, &error)) return badInput3D(error);
  Compression3DTest& test = *built;
  CheckpointRunInfo info;
  if (std::optional<RunReport> ended = restoreForResume(dir, checkpoint, test, &info)) return *ended;
  return runPrepared3D(dir, parameters, test, team, info.wallSeconds, std::move(info.frames), hooks);
}

}  // namespace polycrack

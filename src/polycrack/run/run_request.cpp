#include "polycrack/run/run_request.hpp"

#include <optional>
#include <system_error>

#include "polycrack/core/parallel.hpp"
#include "polycrack/formats/atomic_file.hpp"
#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/run/run3d.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace fs = std::filesystem;

bool loadRunInput(const fs::path& config, const std::vector<std::string>& overrides, SimulationParameters* parameters,
                  Specimen* specimen, std::string* error) {
  RunRequest request;
  request.config = config;
  request.overrides = overrides;
  return loadRunInput(request, parameters, specimen, error);
}

bool loadRunParameters(const RunRequest& request, SimulationParameters* parameters, std::string* error) {
  try {
    *parameters = request.configText.empty()
                      ? loadConfig(request.config, request.overrides)
                      : parseConfig(request.configText, request.config.string(), request.overrides);
    return true;
  } catch (const ConfigError& e) {
    *error = e.what();
  }
  return false;
}

bool loadRunInput(const RunRequest& request, SimulationParameters* parameters, Specimen* specimen, std::string* error) {
  const fs::path& config = request.config;
  try {
    *parameters = request.configText.empty() ? loadConfig(config, request.overrides)
                                             : parseConfig(request.configText, config.string(), request.overrides);
    if (parameters->specimen.dimensions == 3) {
      *error = config.string() + ": " + std::string(kNo3DFrontEndMessage);
      return false;
    }
    if (specimen != nullptr) *specimen = generateSpecimen(parameters->specimen);
    return true;
  } catch (const ConfigError& e) {
    *error = e.what();
  } catch (const SpecimenError& e) {
    *error = config.string() + ": " + e.what();
  }
  return false;
}

bool buildLabTest(const fs::path& source, const SimulationParameters& parameters, const Specimen& specimen,
                  std::optional<LabTest>* test, std::string* error) {
  try {
    test->emplace(parameters, specimen);
    return true;
  } catch (const SpecimenError& e) {
    *error = source.string() + ": " + e.what();
  }
  return false;
}

bool checkRunInput(const RunRequest& request, SimulationParameters* parameters, Specimen* specimen,
                   std::string* error) {
  if (!loadRunInput(request, parameters, specimen, error)) return false;
  std::optional<LabTest> test;
  return buildLabTest(request.config, *parameters, *specimen, &test, error);
}

bool prepareRunDirectory(const fs::path& dir, bool force, const SimulationParameters& parameters, std::string* error) {
  try {
    prepareOutputDirectory(dir, force);
  } catch (const OutputDirectoryError& e) {
    std::error_code ec;
    const bool resumable = fs::exists(dir / kCheckpointFileName, ec) && !fs::exists(dir / "summary.json", ec);
    *error = std::string(e.what()) + (resumable ? "; to continue its interrupted run: polycrack resume " + dir.string() : "");
    return false;
  }
  writeFileAtomically(dir / "config.toml", parametersToToml(parameters));
  return true;
}

bool loadCheckpointInput(const fs::path& file, Checkpoint* checkpoint, SimulationParameters* parameters,
                         Specimen* specimen, std::string* error) {
  try {
    *checkpoint = readCheckpointFile(file);
    *parameters = parseConfig(checkpoint->configToml, file.string() + " (its config)", {});
    if (specimen == nullptr) return true;
    if (parameters->specimen.dimensions == 3) {
      *error = file.string() + ": " + std::string(kNo3DFrontEndMessage);
      return false;
    }
    *specimen = generateSpecimen(parameters->specimen);
    return true;
  } catch (const CheckpointError& e) {
    *error = e.what();
  } catch (const ConfigError& e) {
    *error = e.what();
  } catch (const SpecimenError& e) {
    *error = file.string() + ": " + e.what();
  }
  return false;
}

int applyThreads(SimulationParameters& parameters, int threads) {
  if (threads > 0) parameters.run.threads = threads;
  return runThreadCount(parameters.run.threads);
}

namespace {

RunReport badInput(std::string message) {
  RunReport report;
  report.status = kRunBadInput;
  report.error = std::move(message);
  return report;
}

RunReport runPrepared(const fs::path& dir, const SimulationParameters& parameters, const Specimen& specimen,
                      LabTest& test, RunVisuals& visuals, RunControl control, const RunHooks& hooks) {
  const RunOutcome outcome = runToEnd(dir, parameters, specimen, test, visuals, control);
  if (hooks.onEnd) hooks.onEnd(test, outcome);
  RunReport report;
  report.status = outcome.status;
  report.figures = outcome.figures;
  return report;
}

}  // namespace

RunReport runConfig(const RunRequest& request, const RunHooks& hooks) {
  SimulationParameters parameters;
  Specimen specimen;
  std::string error;
  if (!loadRunParameters(request, &parameters, &error)) return badInput(error);
  if (parameters.specimen.dimensions == 3) return runConfig3D(request, parameters, hooks);
  if (!loadRunInput(request, &parameters, &specimen, &error)) return badInput(error);
  const int threads = applyThreads(parameters, request.threads);
  std::optional<LabTest> built;
  if (!buildLabTest(request.config, parameters, specimen, &built, &error)) return badInput(error);
  LabTest& test = *built;
  const fs::path& dir = request.out;
  if (!prepareRunDirectory(dir, request.force, parameters, &error)) return badInput(error);
  if (hooks.onStart) hooks.onStart(test, &specimen, threads);
  RunVisuals visuals(dir, specimen, parameters);
  visuals.writeSpecimen(test.system());
  RunControl control = hooks.control;
  control.threads = threads;
  control.wallSecondsBefore = 0.0;
  return runPrepared(dir, parameters, specimen, test, visuals, control, hooks);
}

std::optional<RunReport> restoreForResume(const fs::path& dir, const Checkpoint& checkpoint, TestRun& test,
                                         CheckpointRunInfo* info) {
  try {
    *info = restoreCheckpoint(checkpoint, test);
  } catch (const CheckpointError& e) {
    return badInput(e.what());
  }
  if (test.endReason() != EndReason::Running) {
    RunReport report;
    report.notice = dir.string() + ": the run has already ended (" + endReasonName(test.endReason()) + " at step " +
                    std::to_string(test.counts().steps) + "); nothing to resume";
    return report;
  }
  for (const fs::path& d : {dir / "vtk", dir / "pictures"}) {
    std::error_code ec;
    fs::create_directories(d, ec);
    if (ec) return badInput("cannot create output directory '" + d.string() + "': " + ec.message());
  }
  return std::nullopt;
}

RunReport resumeRun(const fs::path& dir, int threadsOption, const RunHooks& hooks) {
  const fs::path file = dir / kCheckpointFileName;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return badInput(dir.string() + ": no such run directory");
  if (!fs::exists(file, ec)) {
    return badInput(file.string() + ": no checkpoint to resume from (the run is complete, or it ran with "
                    "output.checkpoint_every = 0 and was not interrupted)");
  }
  Checkpoint checkpoint;
  SimulationParameters parameters;
  std::string error;
  if (!loadCheckpointInput(file, &checkpoint, &parameters, nullptr, &error)) return badInput(error);
  if (parameters.specimen.dimensions == 3) return resumeRun3D(dir, checkpoint, parameters, threadsOption, hooks);
  Specimen specimen;
  try {
    specimen = generateSpecimen(parameters.specimen);
  } catch (const SpecimenError& e) {
    return badInput(file.string() + ": " + e.what());
  }
  const int threads = applyThreads(parameters, threadsOption);
  std::optional<LabTest> built;
  if (!buildLabTest(file, parameters, specimen, &built, &error)) return badInput(error);
  LabTest& test = *built;
  CheckpointRunInfo info;
  if (std::optional<RunReport> ended = restoreForResume(dir, checkpoint, test, &info)) return *ended;
  if (hooks.onStart) hooks.onStart(test, &specimen, threads);
  RunVisuals visuals(dir, specimen, parameters);
  visuals.restoreFrames(std::move(info.frames));
  RunControl control = hooks.control;
  control.threads = threads;
  control.wallSecondsBefore = info.wallSeconds;
  return runPrepared(dir, parameters, specimen, test, visuals, control, hooks);
}

}  // namespace polycrack

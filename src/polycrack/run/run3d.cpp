#include "polycrack/run/run3d.hpp"

#include <cstdio>

#include "polycrack/config/config.hpp"
#include "polycrack/reports/plot_process.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace fs = std::filesystem;

Compression3DArtifacts::Compression3DArtifacts(fs::path dir, const SimulationParameters& parameters,
                                               Compression3DTest& test)
    : dir_(std::move(dir)), parameters_(parameters), test_(test), frames_(dir_) {}

void Compression3DArtifacts::writeRunningTables() { writeBreaks3D(dir_ / "breaks.csv", test_); }

void Compression3DArtifacts::writeOutputs(const RunFigures& figures, bool plots) {
  writeBreaks3D(dir_ / "breaks.csv", test_);
  if (parameters_.output.vtkEvery > 0) frames_.write(test_);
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

RunReport runConfig3D(const RunRequest& request, SimulationParameters parameters, const RunHooks& hooks) {
  RunReport report;
  const int threads = applyThreads(parameters, request.threads);
  Specimen3D specimen;
  std::optional<Compression3DTest> built;
  std::string error;
  if (!checkRunInput3D(request, parameters, &specimen, &built, &error) ||
      !prepareRunDirectory(request.out, request.force, parameters, &error)) {
    report.status = kRunBadInput;
    report.error = error;
    return report;
  }
  Compression3DTest& test = *built;
  if (hooks.onStart) hooks.onStart(test, nullptr, threads);
  Compression3DArtifacts artifacts(request.out, parameters, test);
  RunControl control = hooks.control;
  control.threads = threads;
  control.wallSecondsBefore = 0.0;
  const RunOutcome outcome = runToEnd(request.out, parameters, artifacts, control);
  if (hooks.onEnd) hooks.onEnd(test, outcome);
  report.status = outcome.status;
  report.figures = outcome.figures;
  return report;
}

}  // namespace polycrack

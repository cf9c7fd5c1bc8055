// `polycrack calibrate CONFIG.toml [--out DIR] [--set k=v]... [--threads N] [--quiet]`: the
// virtual laboratory tests of studies/calibration on the micro parameters of CONFIG, the table of the
// macroscopic properties on stdout, calibration.json and the two test series in DIR
// (docs/calibration.md). With `--target name=value,...` or `--class C30/37`: the search for the
// micro parameters that meet the targets (studies/calibration_search), calibration.json with its
// history and calibrated.toml in DIR; a rerun into the same DIR continues from the evaluations
// recorded there.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "commands.hpp"
#include "polycrack/reports/calibration_report.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/config/config_keys.hpp"
#include "polycrack/reports/calibration_search_report.hpp"
#include "polycrack/run/calibration_search_run.hpp"
#include "polycrack/studies/calibration.hpp"
#include "polycrack/specimen/generator.hpp"
#include "progress.hpp"

namespace polycrack::app {
namespace fs = std::filesystem;
namespace {

// One progress bar per virtual test, with a header line when the test starts.
class CalibrationProgress {
 public:
  explicit CalibrationProgress(bool quiet) : quiet_(quiet) {}

  void operator()(const char* testName, const TestRun& test) {
    if (quiet_) return;
    if (testName != current_) {
      if (reporter_) reporter_->finish();
      current_ = testName;
      const TestCounts counts = test.counts();
      std::printf("%s test: %zu particles, %zu bonds, dt = %.4g s, platen at %.4g m/s, one row per %lld steps\n",
                  testName, counts.particles, counts.bonds, counts.timeStep, test.parameters().loading.velocity,
                  static_cast<long long>(test.series().at(0, channel::kStep)));
      std::fflush(stdout);
      reporter_.emplace(ProgressReporter::detectMode(false));
    }
    reporter_->update(progressOf(test));
  }
  void finish() {
    if (reporter_) reporter_->finish();
  }

 private:
  bool quiet_;
  std::string current_;
  std::optional<ProgressReporter> reporter_;
};

fs::path calibrationDirectory(const RunOptions& o) {
  return o.out.empty() ? fs::path("out") / (fs::path(o.config).stem().string() + "-calibration") : fs::path(o.out);
}

// The search for the targets (run/calibration_search_run, docs/calibration.md "Calibration to a
// target"): a line per evaluation, the table at the end, the targets not met on stderr.
int calibrateToTarget(const RunOptions& o, const CalibrationTargetOptions& t) {
  CalibrationSearchRequest request;
  request.config.config = o.config;
  request.config.overrides = o.overrides;
  request.config.threads = o.threads;
  request.config.out = calibrationDirectory(o);
  request.targets = t.targets;
  request.concreteClass = t.concreteClass;
  request.options.tolerance = t.tolerance;
  request.options.maxEvaluations = t.maxEvaluations;
  request.options.seedCount = t.seeds;
  request.testSize = t.testSize;
  request.plots = !o.noPlots;

  CalibrationSearchHooks hooks;
  hooks.onStart = [&](const CalibrationSearchPlan& plan, std::size_t recorded, int threads) {
    if (o.quiet) return;
    std::printf("calibrating %s to %s: %zu parameter%s, %zu seeds, tolerance %.3g, at most %d evaluations, %d thread%s",
                o.config.c_str(), describeTargets(plan.targets).c_str(), plan.parameters.size(),
                plan.parameters.size() == 1 ? "" : "s", plan.seeds.size(), t.tolerance, t.maxEvaluations, threads,
                threads == 1 ? "" : "s");
    if (recorded > 0) std::printf(", continuing from %zu recorded evaluations", recorded);
    std::printf("\n");
    std::fflush(stdout);
  };
  hooks.onEvaluation = [&](const CalibrationSearchPlan& plan, const std::vector<SearchEvaluation>& history) {
    if (o.quiet) return;
    const SearchEvaluation& e = history.back();
    std::string line = "evaluation " + std::to_string(history.size()) + ":";
    char item[160];
    for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
      std::snprintf(item, sizeof item, " %s %.5g", plan.parameters[i].name.c_str(), e.values[i]);
      line += item;
    }
    line += " ->";
    const std::vector<double> misses = relativeMisses(plan.targets, e);
    for (std::size_t k = 0; k < plan.targets.size(); ++k) {
      std::snprintf(item, sizeof item, " %s %+.1f %%", targetQuantityInfo(plan.targets[k].quantity).name, 100.0 * misses[k]);
      line += item;
    }
    std::printf("%s (%.1f s)\n", line.c_str(), e.wallSeconds);
    std::fflush(stdout);
  };
  const CalibrationSearchReport report = runCalibrationSearch(request, hooks);
  if (report.status != kExitDone) {
    std::fprintf(stderr, "polycrack: %s\n", report.error.c_str());
    return report.status;
  }
  for (const std::string& line : report.notes) std::fprintf(stderr, "polycrack: note: %s\n", line.c_str());
  const CalibrationSearchResult& result = report.result;
  if (!o.quiet) {
    std::printf("%s after %zu evaluations (%zu from the record), best: evaluation %zu\n%s", result.stopReason.c_str(),
                result.history.size(), result.replayed, result.best + 1, calibrationSearchTable(report.plan, result).c_str());
    std::printf("outputs: %s/{calibration.json,calibrated.toml%s}\n", request.config.out.c_str(),
                o.noPlots ? "" : ",pictures/calibration_convergence.png,pictures/calibration_achieved.png");
    std::fflush(stdout);
  }
  for (const std::string& line : report.warnings) std::fprintf(stderr, "polycrack: warning: %s\n", line.c_str());
  return kExitDone;
}

}  // namespace

int calibrateMaterial(const RunOptions& o, const CalibrationTargetOptions& target) {
  if (target.search()) return calibrateToTarget(o, target);
  SimulationParameters parameters;
  RunRequest input;
  input.config = o.config;
  input.overrides = o.overrides;
  std::string error;
  if (!loadRunParameters(input, &parameters, &error)) {
    std::fprintf(stderr, "polycrack: %s\n", error.c_str());
    return kExitBadInput;
  }
  const int dimensions = parameters.specimen.dimensions;
  const CalibrationOptions options = calibrationTestSizes(dimensions, target.testSize);
  try {
    checkCalibrationTestSizes(options);
  } catch (const TargetError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  if (dimensions == 2 && parameters.bonds.model == BondModel::None) {
    std::fprintf(stderr, "polycrack: %s: bonds.model = \"none\": calibrate needs cohesive bonds (\"bar\" or \"beam\"); "
                 "a packing without bonds has no tensile strength to measure\n", o.config.c_str());
    return kExitBadInput;
  }
  const int threads = app::applyThreads(parameters, o.threads);
  const fs::path dir = calibrationDirectory(o);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "polycrack: cannot create output directory '%s': %s\n", dir.c_str(), ec.message().c_str());
    return kExitBadInput;
  }

  if (!o.quiet) {
    const std::string bonds = dimensions == 3 ? "3D " + std::string(valueName(parameters.bonds.model3d)) +
                                                    (parameters.bonds.failure == BondFailure::Surface ? ", failure surface" : "")
                                              : std::string(bondModelName(parameters.bonds.model));
    std::printf("calibrating %s: particle size %.4g mm, disorder %.3g, seed %llu, %s, %d thread%s\n", o.config.c_str(),
                1e3 * parameters.specimen.particleSize, parameters.specimen.disorder,
                static_cast<unsigned long long>(parameters.specimen.seed), bonds.c_str(), threads, threads == 1 ? "" : "s");
    std::fflush(stdout);
  }
  CalibrationProgress progress(o.quiet);
  const auto start = std::chrono::steady_clock::now();
  CalibrationResult result;
  try {
    result = calibrate(parameters, options, [&](const char* name, const TestRun& test) { progress(name, test); });
  } catch (const SpecimenError& e) {
    progress.finish();
    std::fprintf(stderr, "polycrack: %s: a calibration specimen: %s\n", o.config.c_str(), e.what());
    return kExitBadInput;
  }
  progress.finish();
  const double wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeCalibrationOutputs(dir, result, parametersToJson(parameters));

  if (!o.quiet) {
    std::printf("%s", calibrationTable(result).c_str());
    if (dimensions == 3) {
      std::printf("wall time %.1f s (compression %.1f s, Brazilian %.1f s, tension %.1f s); outputs: %s/{calibration.json,"
                  "calibration_compression.csv,calibration_brazilian.csv,calibration_tension.csv}\n",
                  wallSeconds, result.compression.wallSeconds, result.brazilian.wallSeconds, result.tension.wallSeconds,
                  dir.c_str());
    } else {
      std::printf("wall time %.1f s (compression %.1f s, Brazilian %.1f s); outputs: %s/{calibration.json,"
                  "calibration_compression.csv,calibration_brazilian.csv}\n",
                  wallSeconds, result.compression.wallSeconds, result.brazilian.wallSeconds, dir.c_str());
    }
    std::fflush(stdout);  // the table before the warnings
  }
  const std::vector<CalibrationVerdict> verdicts = calibrationVerdicts(result);
  for (const CalibrationVerdict& v : verdicts) {
    const bool failed = v.kind == CalibrationVerdict::Kind::Unstable;
    std::fprintf(stderr, "polycrack: %s%s\n", failed ? "" : "warning: ", v.message.c_str());
  }
  return calibrationFailed(verdicts) ? kExitUnstable : kExitDone;
}

}  // namespace polycrack::app

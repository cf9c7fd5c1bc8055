// `polycrack calibrate CONFIG.toml [--out DIR] [--set k=v]... [--threads N] [--quiet]`: the
// virtual laboratory tests of studies/calibration on the micro parameters of CONFIG, the table of the
// macroscopic properties on stdout, calibration.json and the two test series in DIR
// (docs/calibration.md).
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

  void operator()(const char* testName, const LabTest& test) {
    if (quiet_) return;
    if (testName != current_) {
      if (reporter_) reporter_->finish();
      current_ = testName;
      const System& s = test.system();
      std::printf("%s test: %zu particles, %zu bonds, dt = %.4g s, platen at %.4g m/s, one row per %lld steps\n",
                  testName, static_cast<std::size_t>(s.particleCount()), s.bonds.size(), s.timeStep, test.parameters().loading.velocity,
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

}  // namespace

int calibrateMaterial(const RunOptions& o) {
  SimulationParameters parameters;
  if (!loadInput(o, &parameters, nullptr)) return kExitBadInput;
  if (parameters.bonds.model == BondModel::None) {
    std::fprintf(stderr, "polycrack: %s: bonds.model = \"none\": calibrate needs cohesive bonds (\"bar\" or \"beam\"); "
                 "a packing without bonds has no tensile strength to measure\n", o.config.c_str());
    return kExitBadInput;
  }
  const int threads = applyThreads(parameters, o.threads);
  const fs::path dir = o.out.empty() ? fs::path("out") / (fs::path(o.config).stem().string() + "-calibration") : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "polycrack: cannot create output directory '%s': %s\n", dir.c_str(), ec.message().c_str());
    return kExitBadInput;
  }

  const CalibrationOptions options;
  if (!o.quiet) {
    std::printf("calibrating %s: particle size %.4g mm, disorder %.3g, seed %llu, %s, %d thread%s\n", o.config.c_str(),
                1e3 * parameters.specimen.particleSize, parameters.specimen.disorder,
                static_cast<unsigned long long>(parameters.specimen.seed),
                std::string(bondModelName(parameters.bonds.model)).c_str(), threads, threads == 1 ? "" : "s");
    std::fflush(stdout);
  }
  CalibrationProgress progress(o.quiet);
  const auto start = std::chrono::steady_clock::now();
  CalibrationResult result;
  try {
    result = calibrate(parameters, options, [&](const char* name, const LabTest& test) { progress(name, test); });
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
    std::printf("wall time %.1f s (compression %.1f s, Brazilian %.1f s); outputs: %s/{calibration.json,"
                "calibration_compression.csv,calibration_brazilian.csv}\n",
                wallSeconds, result.compression.wallSeconds, result.brazilian.wallSeconds, dir.c_str());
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

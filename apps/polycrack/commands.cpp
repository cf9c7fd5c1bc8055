#include "commands.hpp"

#include <omp.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "polycrack/io/config.hpp"
#include "polycrack/io/run_directory.hpp"
#include "polycrack/io/run_visuals.hpp"
#include "polycrack/sim/compression_test.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"
#include "progress.hpp"

namespace polycrack::app {
namespace fs = std::filesystem;
namespace {

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onSignal(int) { gInterrupted = 1; }

fs::path outputDirectory(const RunOptions& o) {
  if (!o.out.empty()) return o.out;
  return fs::path("out") / fs::path(o.config).stem();
}

// Reads and validates the config and generates the specimen; prints the one-line error and
// returns false on bad input.
bool loadInput(const RunOptions& o, SimulationParameters* parameters, Specimen* specimen) {
  try {
    *parameters = loadConfig(o.config, o.overrides);
    if (specimen != nullptr) *specimen = generateSpecimen(parameters->specimen);
    return true;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
  } catch (const SpecimenError& e) {
    std::fprintf(stderr, "polycrack: %s: %s\n", o.config.c_str(), e.what());
  }
  return false;
}

void printSpecimen(const Specimen& specimen) {
  std::printf("specimen: %zu particles (%zu sub-particles of split cells), %zu bond sites\n",
              specimen.particles.size(), specimen.subParticleCount, specimen.bonds.size());
}

// Writes every output of the run as it stands (also after an interruption or instability).
void writeRunOutputs(const fs::path& dir, const CompressionTest& test, const SimulationParameters& parameters,
                     const Specimen& specimen, const RunFigures& figures, RunVisuals& visuals) {
  writeSeries(dir / "series.csv", test.series());
  writeBreaks(dir / "breaks.csv", test.system().breaks);
  visuals.writeFrame(test.system(), test.system().time, "final");
  visuals.writeCrackPictures(test);
  writeJson(dir / "summary.json", makeSummary(test, figures, parametersToJson(parameters), specimen.subParticleCount));
  visuals.writePlots();
}

}  // namespace

int checkConfig(const RunOptions& o) {
  SimulationParameters parameters;
  if (!loadInput(o, &parameters, nullptr)) return kExitBadInput;
  std::printf("%s: valid\n%s", o.config.c_str(), describeParameters(parameters).c_str());
  return kExitDone;
}

int generateSpecimenFiles(const RunOptions& o) {
  SimulationParameters parameters;
  Specimen specimen;
  if (!loadInput(o, &parameters, &specimen)) return kExitBadInput;
  const fs::path dir = outputDirectory(o);
  try {
    prepareOutputDirectory(dir, o.force);
    const System system = buildSystem(specimen, parameters);
    RunVisuals visuals(dir, specimen, parameters);
    visuals.writeSpecimen(system);
  } catch (const OutputDirectoryError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  printSpecimen(specimen);
  std::printf("wrote %s/vtk/specimen.vtp and %s/pictures/specimen.png\n", dir.c_str(), dir.c_str());
  return kExitDone;
}

int runCompressionTest(const RunOptions& o) {
  SimulationParameters parameters;
  Specimen specimen;
  if (!loadInput(o, &parameters, &specimen)) return kExitBadInput;
  if (o.threads > 0) parameters.run.threads = o.threads;
  if (parameters.run.threads > 0) omp_set_num_threads(parameters.run.threads);
  const int threads = omp_get_max_threads();
  const fs::path dir = outputDirectory(o);
  try {
    prepareOutputDirectory(dir, o.force);
  } catch (const OutputDirectoryError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  const bool quiet = o.quiet;
  CompressionTest test(parameters, specimen);
  if (!quiet) {
    printSpecimen(specimen);
    std::printf("time step dt = %.4g s (safety factor %.3g), %d thread%s, output in %s/\n", test.system().timeStep,
                parameters.run.timeStepSafety, threads, threads == 1 ? "" : "s", dir.c_str());
  }
  RunVisuals visuals(dir, specimen, parameters);
  visuals.writeSpecimen(test.system());
  ProgressReporter progress(ProgressReporter::detectMode(quiet));
  const auto start = std::chrono::steady_clock::now();
  std::size_t rows = 0;
  while (!gInterrupted && test.advance()) {
    ++rows;
    const SeriesRow& r = test.series().back();
    progress.update({test.progress(), r.displacement, r.load, r.brokenBars, r.step, test.system().particleCount()});
    if (parameters.output.vtkEvery > 0 && rows % static_cast<std::size_t>(parameters.output.vtkEvery) == 0) {
      visuals.writeFrame(test.system(), r.time, "");
      writeSeries(dir / "series.csv", test.series());
    }
  }
  progress.finish();
  RunFigures figures;
  figures.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  figures.threads = threads;
  int status = kExitDone;
  if (gInterrupted) {
    figures.endReason = "interrupted";
    figures.message = "interrupted by a signal; outputs hold the state at the interruption";
    status = kExitInterrupted;
  } else if (test.endReason() == EndReason::Unstable) {
    figures.endReason = endReasonName(test.endReason());
    figures.message = test.instability().message;
    test.restore(test.lastGoodSnapshot());
    status = kExitUnstable;
  } else {
    figures.endReason = endReasonName(test.endReason());
  }
  writeRunOutputs(dir, test, parameters, specimen, figures, visuals);
  if (status == kExitUnstable) {
    std::fprintf(stderr, "polycrack: unstable simulation: %s (the last good state is in %s/)\n",
                 figures.message.c_str(), dir.c_str());
  }
  if (!quiet) {
    const SeriesRow* peak = test.hasPeak() ? &test.peak() : nullptr;
    std::printf("end: %s after %lld steps, %.1f s (%.3g particle-steps/s)\n", figures.endReason.c_str(),
                static_cast<long long>(test.system().stepCount), figures.wallSeconds,
                static_cast<double>(test.system().stepCount) * test.system().particleCount() / figures.wallSeconds);
    if (peak != nullptr) {
      std::printf("peak: %.1f kN = %.2f MPa at longitudinal strain %.3g per mille; broken bars %zu at peak, %zu at end\n",
                  peak->load * 1e-3, peak->stress * 1e-6, -1e3 * peak->strainLong, peak->brokenBars,
                  test.system().breaks.size());
    }
    std::printf("outputs: %s/{summary.json,series.csv,breaks.csv,vtk/,pictures/}\n", dir.c_str());
  }
  return status;
}

}  // namespace polycrack::app

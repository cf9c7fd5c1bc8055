#include "commands.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/config/config_keys.hpp"
#include "polycrack/reports/run_directory.hpp"
#include "polycrack/reports/run_visuals.hpp"
#include "polycrack/run/run3d.hpp"
#include "polycrack/run/run_request.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/formats/vtk_polyhedra.hpp"
#include "polycrack/specimen3d/specimen.hpp"
#include "progress.hpp"

namespace polycrack::app {
namespace fs = std::filesystem;
namespace {

// --- signals ------------------------------------------------------------------------------------
// The first SIGINT or SIGTERM asks the run loop to stop after the current output interval; the
// loop then writes a checkpoint and every output and exits with 130. A second one ends the
// process at once with the signal's default action (every file already in place is complete:
// each is written to a temporary name and renamed).
volatile std::sig_atomic_t gInterrupted = 0;
volatile std::sig_atomic_t gQuiet = 0;

extern "C" void onSignal(int signal) {
  if (gInterrupted) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);  // delivered when this handler returns
    return;
  }
  gInterrupted = 1;
  if (!gQuiet) {
    static const char message[] =
        "\npolycrack: interrupted: finishing the current output interval, then writing a checkpoint and the "
        "outputs (signal again to stop at once)\n";
    const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
    (void)ignored;
  }
}

void installSignalHandlers(bool quiet) {
  gQuiet = quiet ? 1 : 0;
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // file writes in progress are not cut short by EINTR
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

fs::path outputDirectory(const RunOptions& o) {
  if (!o.out.empty()) return o.out;
  return fs::path("out") / fs::path(o.config).stem();
}

}  // namespace

bool loadInput(const RunOptions& o, SimulationParameters* parameters, Specimen* specimen) {
  std::string error;
  if (loadRunInput(o.config, o.overrides, parameters, specimen, &error)) return true;
  std::fprintf(stderr, "polycrack: %s\n", error.c_str());
  return false;
}

int applyThreads(SimulationParameters& parameters, int threadsOption) {
  return polycrack::applyThreads(parameters, threadsOption);
}

namespace {

void printSpecimen3D(const TestCounts& counts, const SimulationParameters& parameters) {
  std::printf("specimen: %zu particles (polyhedra), %zu bonds on shared faces (%s)\n", counts.particles, counts.bonds,
              std::string(valueName(parameters.bonds.model3d)).c_str());
}

void printSpecimen(const Specimen& specimen, BondModel model) {
  const char* bonds = model == BondModel::Bar ? "bars" : (model == BondModel::Beam ? "beams" : "bond sites (no bonds)");
  std::printf("specimen: %zu particles (%zu sub-particles of split cells), %zu %s\n", specimen.particles.size(),
              specimen.subParticleCount, specimen.bonds.size(), bonds);
  if (specimen.aggregates.empty()) return;
  double aggregateArea = 0.0, smallest = specimen.aggregates.front().sieveSize, largest = smallest;
  for (const Aggregate& a : specimen.aggregates) {
    aggregateArea += a.area;
    smallest = std::min(smallest, a.sieveSize);
    largest = std::max(largest, a.sieveSize);
  }
  const double outlineArea = signedArea(specimen.outline.data(), static_cast<int>(specimen.outline.size()));
  std::printf("mesostructure: %zu aggregates of %.3g-%.3g mm, area fraction %.4f\n", specimen.aggregates.size(),
              1e3 * smallest, 1e3 * largest, aggregateArea / outlineArea);
  const SliverMerges& m = specimen.slivers;
  const double a2 = specimen.particleSize * specimen.particleSize;
  std::printf("slivers of the cut: %zu merged into a neighbouring piece (%.3g a^2 to the mortar, %.3g a^2 to the "
              "aggregates), %zu kept\n", m.count, m.toMortar / a2, m.toAggregate / a2, m.kept);
}

// The hooks of `run` and `resume` around the library's run (run/run_request): this program's
// progress bar, stop flag (the signal handlers) and messages.
struct Terminal {
  explicit Terminal(bool quiet) : quiet(quiet), progress(ProgressReporter::detectMode(quiet)) {}
  bool quiet;
  ProgressReporter progress;
};

RunHooks terminalHooks(Terminal& t, const fs::path& dir, bool plots) {
  RunHooks hooks;
  hooks.control.stop = &gInterrupted;
  hooks.control.plots = plots;
  hooks.control.onRow = [&t](const TestRun& test) {
    t.progress.update(progressOf(test));
  };
  hooks.onEnd = [&t, dir](const TestRun& test, const RunOutcome& outcome) {
    t.progress.finish();
    const RunFigures& figures = outcome.figures;
    const fs::path checkpointFile = dir / kCheckpointFileName;
    const TestCounts counts = test.counts();
    const long long steps = static_cast<long long>(counts.steps);
    if (outcome.status == kExitUnstable && test.dimensions() == 3) {
      std::fprintf(stderr, "polycrack: unstable simulation: %s (the last good state, step %lld, is in %s/)\n",
                   figures.message.c_str(), steps, dir.c_str());
    } else if (outcome.status == kExitUnstable) {
      std::fprintf(stderr, "polycrack: unstable simulation: %s (the last good state, step %lld, is in %s/ and in %s)\n",
                   figures.message.c_str(), steps, dir.c_str(), checkpointFile.c_str());
    }
    if (outcome.status == kExitInterrupted && !t.quiet) {
      std::fprintf(stderr, "polycrack: stopped at step %lld; checkpoint %s; continue with: polycrack resume %s\n", steps,
                   checkpointFile.c_str(), dir.c_str());
    }
    if (t.quiet) return;
    std::printf("end: %s after %lld steps, %.1f s (%.3g particle-steps/s)\n", figures.endReason.c_str(), steps,
                figures.wallSeconds, static_cast<double>(steps) * counts.particles / figures.wallSeconds);
    if (test.hasPeak()) {
      if (test.series().hasChannel(channel::kStrainLong)) {
        std::printf("peak: %.1f kN = %.2f MPa at longitudinal strain %.3g per mille; broken bars %zu at peak, %zu at end\n",
                    test.atPeak(channel::kLoad) * 1e-3, test.atPeak(channel::kStress) * 1e-6,
                    -1e3 * test.atPeak(channel::kStrainLong), static_cast<std::size_t>(test.atPeak(channel::kBrokenBars)),
                    counts.breaks);
      } else {
        std::printf("peak: %.1f kN, %s strength %.3g MPa at %.3g mm; broken bars %zu at peak, %zu at end\n",
                    test.atPeak(channel::kLoad) * 1e-3, test.kind(), test.atPeak(channel::kStress) * 1e-6,
                    test.atPeak(channel::kDisplacement) * 1e3,
                    static_cast<std::size_t>(test.atPeak(channel::kBrokenBars)), counts.breaks);
      }
    }
    if (test.dimensions() == 3) {
      std::printf("outputs: %s/{summary.json,series.csv,breaks.csv,vtk/,pictures/}\n", dir.c_str());
    } else {
      std::printf("outputs: %s/{summary.json,series.csv,breaks.csv,cracks.csv,crack_faces.csv,vtk/,pictures/}\n",
                  dir.c_str());
    }
  };
  return hooks;
}

int reportOf(const RunReport& report) {
  if (!report.error.empty()) std::fprintf(stderr, "polycrack: %s\n", report.error.c_str());
  if (!report.notice.empty()) std::printf("%s\n", report.notice.c_str());
  return report.status;
}

}  // namespace

RunHooks quietRunHooks(const fs::path& dir, bool plots) {
  installSignalHandlers(true);
  const auto terminal = std::make_shared<Terminal>(true);
  RunHooks hooks = terminalHooks(*terminal, dir, plots);
  // onStart owns the Terminal that onRow and onEnd refer to: it lives as long as the hooks.
  hooks.onStart = [terminal](const TestRun& test, const Specimen*, int) {
    terminal->progress.setBaseline(test.progress(), test.counts().steps);
  };
  return hooks;
}

int checkConfig(const RunOptions& o) {
  SimulationParameters parameters;
  Specimen specimen;
  std::string error;
  RunRequest request;
  request.config = o.config;
  request.overrides = o.overrides;
  if (loadRunParameters(request, &parameters, &error) && parameters.specimen.dimensions == 3) {
    Specimen3D specimen3d;
    std::optional<Compression3DTest> test;
    if (!checkRunInput3D(request, parameters, &specimen3d, &test, &error)) {
      std::fprintf(stderr, "polycrack: %s\n", error.c_str());
      return kExitBadInput;
    }
    std::printf("%s: valid\n", o.config.c_str());
    printSpecimen3D(test->counts(), parameters);
    std::printf("%s", describeParameters(parameters).c_str());
    return kExitDone;
  }
  if (!checkRunInput(request, &parameters, &specimen, &error)) {
    std::fprintf(stderr, "polycrack: %s\n", error.c_str());
    return kExitBadInput;
  }
  std::printf("%s: valid\n", o.config.c_str());
  printSpecimen(specimen, parameters.bonds.model);
  std::printf("%s", describeParameters(parameters).c_str());
  return kExitDone;
}

namespace {

// `generate` of a 3D config: DIR/specimen.vtu (the polyhedra with their volume) and
// DIR/specimen_bonds.vtp (the bonds from centroid to centroid with the shared face's area).
int generateSpecimen3DFiles(const RunOptions& o, const SimulationParameters& parameters) {
  Specimen3D specimen;
  try {
    specimen = generateSpecimen3D(parameters.specimen);
  } catch (const SpecimenError& e) {
    std::fprintf(stderr, "polycrack: %s: %s\n", o.config.c_str(), e.what());
    return kExitBadInput;
  }
  const fs::path dir = outputDirectory(o);
  try {
    prepareOutputDirectory(dir, o.force);
  } catch (const OutputDirectoryError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  const CellComplex& cells = specimen.cells;
  const CellField volume{"volume", 1, specimen.volume};
  writePolyhedraVtu(dir / "specimen.vtu", {cells.vertices, cells.cellFaceBegin, cells.faceCornerBegin, cells.corners},
                    std::span<const CellField>(&volume, 1));
  const CellField area{"face_area", 1, specimen.bonds.area};
  writeLinesVtp(dir / "specimen_bonds.vtp", specimen.centroid, specimen.bonds.cellA, specimen.bonds.cellB,
                std::span<const CellField>(&area, 1));
  double total = 0.0;
  for (double v : specimen.volume) total += v;
  std::printf("specimen: %d particles (polyhedra, %.3g faces per particle), %zu bonds on shared faces; volume %.6g m^3 "
              "(outline %.6g m^3)\n",
              specimen.cellCount(), static_cast<double>(cells.faceCount()) / specimen.cellCount(),
              specimen.bonds.size(), total, specimen.outline.volume());
  std::printf("wrote %s/specimen.vtu and %s/specimen_bonds.vtp\n", dir.c_str(), dir.c_str());
  return kExitDone;
}

}  // namespace

int generateSpecimenFiles(const RunOptions& o) {
  SimulationParameters parameters;
  try {
    parameters = loadConfig(o.config, o.overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  if (parameters.specimen.dimensions == 3) return generateSpecimen3DFiles(o, parameters);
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
  printSpecimen(specimen, parameters.bonds.model);
  std::printf("wrote %s/vtk/specimen.vtp and %s/pictures/specimen.png\n", dir.c_str(), dir.c_str());
  return kExitDone;
}

int runLabTest(const RunOptions& o) {
  // From here on a signal stops the run cleanly (at step 0 if it comes during the set-up); bad
  // input still ends with status 2 and writes nothing.
  installSignalHandlers(o.quiet);
  const fs::path dir = outputDirectory(o);
  Terminal terminal(o.quiet);
  RunHooks hooks = terminalHooks(terminal, dir, !o.noPlots);
  hooks.onStart = [&o, &dir, &terminal](const TestRun& test, const Specimen* specimen, int threads) {
    terminal.progress.setBaseline(test.progress(), test.counts().steps);
    if (o.quiet) return;
    if (specimen != nullptr) {
      printSpecimen(*specimen, test.parameters().bonds.model);
    } else {
      printSpecimen3D(test.counts(), test.parameters());
    }
    std::printf("time step dt = %.4g s (safety factor %.3g), %d thread%s, output in %s/\n", test.counts().timeStep,
                test.parameters().run.timeStepSafety, threads, threads == 1 ? "" : "s", dir.c_str());
  };
  return reportOf(runConfig({o.config, dir, o.overrides, o.threads, o.force, {}}, hooks));
}

int resumeLabTest(const RunOptions& o) {
  installSignalHandlers(o.quiet);
  const fs::path dir = o.out;
  Terminal terminal(o.quiet);
  RunHooks hooks = terminalHooks(terminal, dir, !o.noPlots);
  hooks.onStart = [&o, &dir, &terminal](const TestRun& test, const Specimen*, int threads) {
    const TestCounts counts = test.counts();
    terminal.progress.setBaseline(test.progress(), counts.steps);
    if (o.quiet) return;
    std::printf("resuming %s at step %lld (t = %.6g s, %zu series rows, %zu broken bars), %d thread%s\n", dir.c_str(),
                static_cast<long long>(counts.steps), counts.time, test.series().rowCount(), counts.breaks, threads,
                threads == 1 ? "" : "s");
    std::fflush(stdout);
  };
  return reportOf(resumeRun(dir, o.threads, hooks));
}

}  // namespace polycrack::app

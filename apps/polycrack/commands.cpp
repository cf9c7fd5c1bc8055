#include "commands.hpp"

#include <omp.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>

#include "polycrack/io/atomic_file.hpp"
#include "polycrack/io/checkpoint.hpp"
#include "polycrack/io/config.hpp"
#include "polycrack/io/run_directory.hpp"
#include "polycrack/io/run_visuals.hpp"
#include "polycrack/run/run_session.hpp"
#include "polycrack/sim/compression_test.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"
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

int applyThreads(SimulationParameters& parameters, int threadsOption) {
  if (threadsOption > 0) parameters.run.threads = threadsOption;
  if (parameters.run.threads > 0) omp_set_num_threads(parameters.run.threads);
  return omp_get_max_threads();
}

namespace {

void printSpecimen(const Specimen& specimen, BondModel model) {
  const char* bonds = model == BondModel::Bar ? "bars" : (model == BondModel::Beam ? "beams" : "bond sites (no bonds)");
  std::printf("specimen: %zu particles (%zu sub-particles of split cells), %zu %s\n", specimen.particles.size(),
              specimen.subParticleCount, specimen.bonds.size(), bonds);
}

// The run of `run` and `resume`: the library's run policy (run/run_session) with this program's
// progress bar, stop flag (the signal handlers) and messages.
struct RunContext {
  fs::path dir;
  const SimulationParameters& parameters;
  const Specimen& specimen;
  CompressionTest& test;
  RunVisuals& visuals;
  bool quiet = false;
  bool plots = true;
  int threads = 1;
  double wallSecondsBefore = 0.0;  // of the runs before a resume [s]
};

int runToEnd(RunContext& c) {
  ProgressReporter progress(ProgressReporter::detectMode(c.quiet));
  progress.setBaseline(c.test.progress(), c.test.system().stepCount);
  RunControl control;
  control.stop = &gInterrupted;
  control.onRow = [&progress](const CompressionTest& test) {
    const SeriesRow& r = test.series().back();
    progress.update({test.progress(), r.displacement, r.load, r.brokenBars, r.step, test.system().particleCount()});
  };
  control.plots = c.plots;
  control.threads = c.threads;
  control.wallSecondsBefore = c.wallSecondsBefore;
  const RunOutcome outcome = polycrack::runToEnd(c.dir, c.parameters, c.specimen, c.test, c.visuals, control);
  progress.finish();

  const RunFigures& figures = outcome.figures;
  const fs::path checkpointFile = c.dir / kCheckpointFileName;
  if (outcome.status == kExitUnstable) {
    std::fprintf(stderr,
                 "polycrack: unstable simulation: %s (the last good state, step %lld, is in %s/ and in %s)\n",
                 figures.message.c_str(), static_cast<long long>(c.test.system().stepCount), c.dir.c_str(),
                 checkpointFile.c_str());
  }
  if (outcome.status == kExitInterrupted && !c.quiet) {
    std::fprintf(stderr, "polycrack: stopped at step %lld; checkpoint %s; continue with: polycrack resume %s\n",
                 static_cast<long long>(c.test.system().stepCount), checkpointFile.c_str(), c.dir.c_str());
  }
  if (!c.quiet) {
    const SeriesRow* peak = c.test.hasPeak() ? &c.test.peak() : nullptr;
    std::printf("end: %s after %lld steps, %.1f s (%.3g particle-steps/s)\n", figures.endReason.c_str(),
                static_cast<long long>(c.test.system().stepCount), figures.wallSeconds,
                static_cast<double>(c.test.system().stepCount) * c.test.system().particleCount() / figures.wallSeconds);
    if (peak != nullptr) {
      std::printf("peak: %.1f kN = %.2f MPa at longitudinal strain %.3g per mille; broken bars %zu at peak, %zu at end\n",
                  peak->load * 1e-3, peak->stress * 1e-6, -1e3 * peak->strainLong, peak->brokenBars,
                  c.test.system().breaks.size());
    }
    std::printf("outputs: %s/{summary.json,series.csv,breaks.csv,vtk/,pictures/}\n", c.dir.c_str());
  }
  return outcome.status;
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
  printSpecimen(specimen, parameters.bonds.model);
  std::printf("wrote %s/vtk/specimen.vtp and %s/pictures/specimen.png\n", dir.c_str(), dir.c_str());
  return kExitDone;
}

int runCompressionTest(const RunOptions& o) {
  SimulationParameters parameters;
  Specimen specimen;
  if (!loadInput(o, &parameters, &specimen)) return kExitBadInput;
  const int threads = applyThreads(parameters, o.threads);
  const fs::path dir = outputDirectory(o);
  try {
    prepareOutputDirectory(dir, o.force);
  } catch (const OutputDirectoryError& e) {
    std::error_code ec;
    const bool resumable = fs::exists(dir / kCheckpointFileName, ec) && !fs::exists(dir / "summary.json", ec);
    std::fprintf(stderr, "polycrack: %s%s%s\n", e.what(),
                 resumable ? "; to continue its interrupted run: polycrack resume " : "",
                 resumable ? dir.c_str() : "");
    return kExitBadInput;
  }
  // From here on a signal stops the run cleanly (at step 0 if it comes during the set-up).
  installSignalHandlers(o.quiet);
  writeFileAtomically(dir / "config.toml", parametersToToml(parameters));

  CompressionTest test(parameters, specimen);
  if (!o.quiet) {
    printSpecimen(specimen, parameters.bonds.model);
    std::printf("time step dt = %.4g s (safety factor %.3g), %d thread%s, output in %s/\n", test.system().timeStep,
                parameters.run.timeStepSafety, threads, threads == 1 ? "" : "s", dir.c_str());
  }
  RunVisuals visuals(dir, specimen, parameters);
  visuals.writeSpecimen(test.system());
  RunContext context{dir, parameters, specimen, test, visuals, o.quiet, !o.noPlots, threads, 0.0};
  return runToEnd(context);
}

int resumeCompressionTest(const RunOptions& o) {
  const fs::path dir = o.out;
  const fs::path file = dir / kCheckpointFileName;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    std::fprintf(stderr, "polycrack: %s: no such run directory\n", dir.c_str());
    return kExitBadInput;
  }
  if (!fs::exists(file, ec)) {
    std::fprintf(stderr, "polycrack: %s: no checkpoint to resume from (the run is complete, or it ran with "
                 "output.checkpoint_every = 0 and was not interrupted)\n", file.c_str());
    return kExitBadInput;
  }
  Checkpoint checkpoint;
  SimulationParameters parameters;
  Specimen specimen;
  try {
    checkpoint = readCheckpointFile(file);
    parameters = parseConfig(checkpoint.configToml, file.string() + " (its config)", {});
    specimen = generateSpecimen(parameters.specimen);
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  } catch (const SpecimenError& e) {
    std::fprintf(stderr, "polycrack: %s: %s\n", file.c_str(), e.what());
    return kExitBadInput;
  }
  const int threads = applyThreads(parameters, o.threads);
  CompressionTest test(parameters, specimen);
  CheckpointRunInfo info;
  try {
    info = restoreCheckpoint(checkpoint, test);
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  if (test.endReason() != EndReason::Running) {
    std::printf("%s: the run has already ended (%s at step %lld); nothing to resume\n", dir.c_str(),
                endReasonName(test.endReason()), static_cast<long long>(test.system().stepCount));
    return kExitDone;
  }
  for (const fs::path& d : {dir / "vtk", dir / "pictures"}) {
    fs::create_directories(d, ec);
    if (ec) {
      std::fprintf(stderr, "polycrack: cannot create output directory '%s': %s\n", d.c_str(), ec.message().c_str());
      return kExitBadInput;
    }
  }
  if (!o.quiet) {
    std::printf("resuming %s at step %lld (t = %.6g s, %zu series rows, %zu broken bars), %d thread%s\n", dir.c_str(),
                static_cast<long long>(test.system().stepCount), test.system().time, test.series().size(),
                test.system().breaks.size(), threads, threads == 1 ? "" : "s");
    std::fflush(stdout);
  }
  installSignalHandlers(o.quiet);
  RunVisuals visuals(dir, specimen, parameters);
  visuals.restoreFrames(std::move(info.frames));
  RunContext context{dir, parameters, specimen, test, visuals, o.quiet, !o.noPlots, threads, info.wallSeconds};
  return runToEnd(context);
}

}  // namespace polycrack::app

#include "ensemble.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "commands.hpp"
#include "polycrack/reports/ensemble_results.hpp"
#include "polycrack/run/ensemble_run.hpp"
#include "work_sharing.hpp"

namespace polycrack::app {
namespace fs = std::filesystem;
namespace {

const char* statusName(int status) {
  switch (status) {
    case kExitDone: return "done";
    case kExitFailure: return "output error";
    case kExitBadInput: return "bad input";
    case kExitUnstable: return "unstable";
    case kExitInterrupted: return "interrupted";
    default: return "failed";
  }
}

// A realisation's messages, on the process that ran it.
void printReport(const RealisationReport& report) {
  for (const std::string& line : report.messages) std::fprintf(stderr, "polycrack: %s\n", line.c_str());
  if (!report.notice.empty()) std::printf("%s\n", report.notice.c_str());
}

void printEnded(const RealisationRecord& r, std::size_t ended, std::size_t count) {
  std::printf("[%zu/%zu] %s: %s", ended, count, r.runName.c_str(), statusName(r.status));
  if (r.status == kExitDone || r.status == kExitUnstable) {
    std::printf(", %.0f particles, peak %.3f MPa at strain %.4g, %.0f broken bars", r.particles, 1e-6 * r.peakStress,
                r.strainAtPeak, r.brokenBarsFinal);
  }
  std::printf("\n");
  std::fflush(stdout);
}

void printForesight(const EnsembleOptions& o, const EnsemblePlan& plan, const EnsembleAggregates& aggregates) {
  for (std::size_t v = 0; v < aggregates.foresight.size(); ++v) {
    const ForesightStatistics& f = aggregates.foresight[v];
    const struct {
      const SampleStatistics& s;
      const char* what;
    } lines[] = {{f.lateralAny, "eps_xx predicting a broken bar"},
                 {f.principalAny, "eps_1 predicting a broken bar"},
                 {f.lateralMacro, "eps_xx predicting the macro-crack"},
                 {f.principalMacro, "eps_1 predicting the macro-crack"},
                 {f.emissionAny, "the AE density predicting a broken bar"},
                 {f.emissionMacro, "the AE density predicting the macro-crack"}};
    for (const auto& line : lines) {
      std::printf("foresight%s%s: AUC of %s at the end from %.2f x peak, over %zu realisations: mean %.3f, std "
                  "%.3f, min %.3f, max %.3f (0.5 = no foresight, 1 = perfect)\n",
                  plan.sweepKey.empty() ? "" : " ", plan.sweepValues[v].c_str(), line.what, o.foresightLoad,
                  line.s.count, line.s.mean, line.s.standardDeviation, line.s.min, line.s.max);
    }
  }
}

// Rank 0 after the realisations: the aggregates, the foresight study, the plots and the last
// line; the ensemble's status (130 when interrupted).
int finishEnsemble(const EnsembleOptions& o, const EnsemblePlan& plan, const EnsembleRequest& request,
                   std::size_t ended, bool interrupted) {
  const fs::path& dir = request.out;
  const std::size_t count = plan.realisations.size();
  const EnsembleAggregates aggregates = aggregateEnsemble(request, plan);
  if (!o.quiet) printForesight(o, plan, aggregates);
  std::size_t failed = 0;
  for (const RealisationRecord& r : plan.realisations) failed += r.status != kExitDone ? 1 : 0;
  if (interrupted) {
    std::fprintf(stderr, "polycrack: ensemble interrupted: %zu of %zu realisations ended; the same command "
                 "continues it\n", ended, count);
    return kExitInterrupted;
  }
  if (!o.noPlots) drawEnsemblePlots(dir);
  if (!o.quiet) {
    std::printf("ensemble: %zu realisations, %zu failed (status in realisations.csv); outputs: %s/{realisations.csv,"
                "statistics.csv,crack_probability.csv,crack_distances.csv,pictures/,runs/}\n", count, failed, dir.c_str());
  }
  return kExitDone;
}

}  // namespace

CLI::App* addEnsembleCommand(CLI::App& app, EnsembleOptions& o) {
  CLI::App* command = app.add_subcommand(
      "ensemble", "run CONFIG.toml for many seeds (x swept values), on MPI ranks under mpirun (docs/ensembles.md)");
  command->add_option("config", o.config, "TOML config (docs/config.md)")->required();
  command->add_option("--seeds", o.seeds, "seeds A-B (inclusive) or A: --set specimen.seed=k per realisation")->required();
  command->add_option("--sweep", o.sweep, "section.key=v1,v2,...: one set of realisations per value");
  command->add_option("--out", o.out, "ensemble directory: runs/<value>_seed<k>/, realisations.csv, statistics.csv, ...")
      ->required();
  command->add_option("--set", o.overrides, "override a key for every realisation: section.key=value (repeatable)");
  command->add_option("--threads", o.threads, "OpenMP threads per realisation (default: cores / processes per machine)")
      ->check(CLI::Range(1, 1024));
  command->add_option("--cell-size", o.cellSize, "cell of the crack-probability map [m] (default: specimen.particle_size)")
      ->check(CLI::PositiveNumber);
  command->add_option("--foresight-load", o.foresightLoad,
                      "foresight study: AUC of eps_xx at this fraction of the peak load predicting the bars broken "
                      "at the end (0 < F <= 1; default: none)")
      ->check(CLI::Range(1e-6, 1.0));
  command->add_flag("--quiet", o.quiet, "no progress output");
  command->add_flag("--no-plots", o.noPlots, "no matplotlib plots (scripts/plot_ensemble.py DIR draws them later)");
  return command;
}

int runEnsemble(const EnsembleOptions& o) {
  WorkSharing work;
  if (work.withoutMpiInJob()) {
    std::fprintf(stderr, "polycrack: ensemble: started by an MPI launcher with several processes, but this polycrack "
                 "was built without MPI (POLYCRACK_MPI=OFF): run it without mpirun, or rebuild with libopenmpi-dev\n");
    return kExitBadInput;
  }
  // Every rank validates the same input and so agrees on the plan; only rank 0 prints.
  EnsemblePlan plan;
  try {
    plan = makeEnsemblePlan(o.seeds, o.sweep);
  } catch (const EnsemblePlanError& e) {
    if (work.isRoot()) std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  EnsembleRequest request{o.config, o.out, o.overrides, o.threads, o.cellSize, o.foresightLoad};
  if (request.threads == 0 && work.size() > 1) {
    request.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, work.localSize()));
  }
  // A rank that cannot read the config or create the output directory (a path that only its
  // machine lacks) ends every rank, with the status and message of the lowest such rank.
  std::string error;
  int prepared = kExitDone;
  try {
    if (!prepareEnsemble(request, &error)) prepared = kExitBadInput;
  } catch (const std::exception& e) {
    prepared = kExitFailure;
    error = std::string("error: ") + e.what();
  }
  prepared = work.agree(prepared, &error);
  if (prepared != kExitDone) {
    if (work.isRoot()) std::fprintf(stderr, "polycrack: %s\n", error.c_str());
    return prepared;
  }
  const fs::path& dir = request.out;
  const std::size_t count = plan.realisations.size();
  if (work.isRoot() && !o.quiet) {
    std::printf("ensemble: %zu realisations (%zu seed%s x %zu value%s%s%s), %s, output in %s/\n", count,
                plan.seedCount(), plan.seedCount() == 1 ? "" : "s", plan.sweepValues.size(),
                plan.sweepValues.size() == 1 ? "" : "s", plan.sweepKey.empty() ? "" : " of ", plan.sweepKey.c_str(),
                work.describe().c_str(), dir.c_str());
    std::fflush(stdout);
  }

  // Each realisation as `polycrack run --quiet` would run it: the signal handlers' stop flag, the
  // message of an unstable run.
  RealisationHooks hooks;
  hooks.runHooks = [&o](const fs::path& runDir) { return quietRunHooks(runDir, !o.noPlots); };
  std::size_t ended = 0;
  bool interrupted = false;
  const auto task = [&](std::size_t i) {
    const RealisationReport report = runRealisation(request, plan, i, hooks);
    printReport(report);
    return report.status;
  };
  const auto done = [&](std::size_t i, int status) {
    recordRealisation(dir, plan, i, status);
    if (status == kExitInterrupted) interrupted = true;
    ++ended;
    if (!o.quiet) printEnded(plan.realisations[i], ended, count);
  };
  // The realisations, then rank 0's aggregation; a failure to write on rank 0 (realisations.csv,
  // the aggregates) ends every rank with its status, as does an interruption.
  int status = kExitDone;
  try {
    work.run(count, task, done, kExitInterrupted);
    if (work.isRoot()) status = finishEnsemble(o, plan, request, ended, interrupted);
  } catch (const std::exception& e) {
    status = kExitFailure;
    error = std::string("error: ") + e.what();
  }
  status = work.agree(status, &error);
  if (work.isRoot() && status == kExitFailure) std::fprintf(stderr, "polycrack: %s\n", error.c_str());
  return status;
}

}  // namespace polycrack::app

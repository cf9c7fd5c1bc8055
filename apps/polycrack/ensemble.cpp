#include "ensemble.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "polycrack/io/atomic_file.hpp"
#include "polycrack/io/checkpoint.hpp"
#include "polycrack/io/config.hpp"
#include "polycrack/io/config_keys.hpp"
#include "polycrack/io/csv_writer.hpp"
#include "polycrack/io/ensemble_results.hpp"
#include "polycrack/io/number_format.hpp"
#include "polycrack/sim/foresight.hpp"
#include "polycrack/specimen/generator.hpp"
#include "work_sharing.hpp"

namespace polycrack::app {
namespace fs = std::filesystem;
namespace {

struct Plan {
  std::string sweepKey;                  // empty without a sweep
  std::vector<std::string> sweepValues;  // {""} without a sweep
  std::vector<RealisationRecord> realisations;  // sweep value outer, seed inner
};

bool parseInteger(std::string_view text, std::int64_t* value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size() && *value >= 0;
}

// Validates --seeds and --sweep and builds the list of realisations; prints the one-line error.
bool makePlan(const EnsembleOptions& o, Plan* plan, bool report) {
  std::int64_t first = 0, last = 0;
  const std::size_t dash = o.seeds.find('-');
  const bool seedsOk = dash == std::string::npos
                           ? parseInteger(o.seeds, &first) && (last = first, true)
                           : parseInteger(std::string_view(o.seeds).substr(0, dash), &first) &&
                                 parseInteger(std::string_view(o.seeds).substr(dash + 1), &last) && first <= last;
  if (!seedsOk || last - first >= 1000000) {
    if (report) std::fprintf(stderr, "polycrack: --seeds %s: expected A-B (integers 0 <= A <= B, at most 10^6 seeds) or A\n",
                 o.seeds.c_str());
    return false;
  }
  plan->sweepValues = {std::string()};
  if (!o.sweep.empty()) {
    const std::size_t equals = o.sweep.find('=');
    plan->sweepKey = o.sweep.substr(0, equals);
    if (equals == std::string::npos || findConfigKey(plan->sweepKey) == nullptr || plan->sweepKey == "specimen.seed") {
      if (report) std::fprintf(stderr, "polycrack: --sweep %s: expected section.key=v1,v2,... with a key of docs/config.md "
                   "other than specimen.seed (the seeds come from --seeds)\n", o.sweep.c_str());
      return false;
    }
    plan->sweepValues.clear();
    std::string_view values = std::string_view(o.sweep).substr(equals + 1);
    while (true) {
      const std::size_t comma = values.find(',');
      const std::string_view value = values.substr(0, comma);
      if (value.empty() || std::find(plan->sweepValues.begin(), plan->sweepValues.end(), value) != plan->sweepValues.end()) {
        if (report) std::fprintf(stderr, "polycrack: --sweep %s: expected distinct, non-empty values separated by commas\n",
                     o.sweep.c_str());
        return false;
      }
      plan->sweepValues.emplace_back(value);
      if (comma == std::string_view::npos) break;
      values.remove_prefix(comma + 1);
    }
  }
  for (const std::string& value : plan->sweepValues) {
    for (std::int64_t seed = first; seed <= last; ++seed) {
      RealisationRecord r;
      r.seed = seed;
      r.sweepValue = value;
      r.runName = realisationRunName(value, seed);
      plan->realisations.push_back(std::move(r));
    }
  }
  return true;
}

std::vector<std::string> realisationOverrides(const EnsembleOptions& o, const Plan& plan, const RealisationRecord& r) {
  std::vector<std::string> overrides = o.overrides;
  if (!plan.sweepKey.empty()) overrides.push_back(plan.sweepKey + "=" + r.sweepValue);
  overrides.push_back("specimen.seed=" + std::to_string(r.seed));
  return overrides;
}

int statusOfEndReason(const std::string& endReason) {
  if (endReason == "unstable") return kExitUnstable;
  if (endReason == "interrupted") return kExitInterrupted;
  return kExitDone;
}

// The foresight study of a completed run directory, into DIR/foresight.json (kept when it holds
// the same load fraction). A failure is a warning: the realisation itself is done.
void ensureForesight(const fs::path& dir, double loadFraction, int threads) {
  try {
    std::ifstream existing(dir / "foresight.json");
    if (existing) {
      const nlohmann::json j = nlohmann::json::parse(existing, nullptr, false);
      if (j.is_object() && j.value("load_fraction", -1.0) == loadFraction) return;
    }
    const SimulationParameters parameters = loadConfig(dir / "config.toml", {});
    const Specimen specimen = generateSpecimen(parameters.specimen);
    RealisationRecord summary;
    std::string endReason;
    if (!readRealisationSummary(dir, &summary, &endReason)) throw std::runtime_error("no summary.json");
    const CsvTable breaks = readCsvTable(dir / "breaks.csv");
    const std::size_t bondColumn = breaks.columnIndex("bond");
    if (bondColumn == breaks.columnCount()) throw std::runtime_error("breaks.csv has no column bond");
    std::vector<std::uint32_t> broken;
    for (std::size_t r = 0; r < breaks.rowCount(); ++r) broken.push_back(static_cast<std::uint32_t>(breaks.value(r, bondColumn)));
    if (threads > 0) omp_set_num_threads(threads);
    const ForesightResult f = foresightStudy(parameters, specimen, summary.peakLoad, loadFraction, broken);
    nlohmann::json j;
    j["load_fraction"] = f.loadFraction;
    j["step"] = f.step;
    j["load_N"] = std::isfinite(f.load) ? nlohmann::json(f.load) : nlohmann::json(nullptr);
    j["particles"] = f.particles;
    j["positives"] = f.positives;
    j["auc_eps_xx"] = std::isfinite(f.auc) ? nlohmann::json(f.auc) : nlohmann::json(nullptr);
    writeFileAtomically(dir / "foresight.json", j.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "polycrack: warning: %s: foresight study failed: %s\n", dir.c_str(), e.what());
  }
}

// Makes one realisation's run directory complete: nothing to do when it holds the summary of an
// ended run; the interrupted run continued from its checkpoint; else the run, as `polycrack run`.
int runRealisation(const EnsembleOptions& o, const Plan& plan, const RealisationRecord& r, int threads) {
  const fs::path dir = fs::path(o.out) / "runs" / r.runName;
  try {
    RealisationRecord existing;
    std::string endReason;
    const bool hasSummary = readRealisationSummary(dir, &existing, &endReason);
    if (hasSummary && endReason != "interrupted") {
      const int status = statusOfEndReason(endReason);
      if (status == kExitDone && o.foresightLoad > 0.0) ensureForesight(dir, o.foresightLoad, threads);
      return status;
    }
    RunOptions run;
    run.config = o.config;
    run.out = dir.string();
    run.overrides = realisationOverrides(o, plan, r);
    run.threads = threads;
    run.quiet = true;
    run.force = true;  // a directory of this ensemble left by a killed run is started afresh
    run.noPlots = o.noPlots;
    std::error_code ec;
    const int status = fs::exists(dir / kCheckpointFileName, ec) ? resumeCompressionTest(run) : runCompressionTest(run);
    if (status == kExitDone && o.foresightLoad > 0.0) ensureForesight(dir, o.foresightLoad, threads);
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "polycrack: %s: error: %s\n", dir.c_str(), e.what());
    return kExitFailure;
  }
}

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

// The records that have a status, in plan order.
std::vector<RealisationRecord> finishedRecords(const Plan& plan) {
  std::vector<RealisationRecord> finished;
  for (const RealisationRecord& r : plan.realisations) {
    if (r.status >= 0) finished.push_back(r);
  }
  return finished;
}

// foresight.csv (one row per completed realisation) and foresight_statistics.csv (per swept value:
// the distribution of the AUC over the realisations that have one); the distribution printed.
void writeForesight(const EnsembleOptions& o, const Plan& plan, const std::vector<RealisationRecord>& finished) {
  const fs::path dir = o.out;
  const std::string key = plan.sweepKey.empty() ? "" : plan.sweepKey + ",";
  std::string rows = "seed," + key + "load_fraction,step,load_N,particles,positives,auc_eps_xx,run\n";
  std::string stats = key + "realisations,auc_mean,auc_std,auc_min,auc_max\n";
  const auto number = [](const nlohmann::json& j, const char* name) {
    const auto it = j.find(name);
    return it != j.end() && it->is_number() ? it->get<double>() : kNotAvailable;
  };
  for (const std::string& value : plan.sweepValues) {
    std::vector<double> aucs;
    for (const RealisationRecord& r : finished) {
      if (r.sweepValue != value || r.status != kExitDone) continue;
      std::ifstream in(dir / "runs" / r.runName / "foresight.json");
      const nlohmann::json j = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
      if (!j.is_object()) continue;
      rows += std::to_string(r.seed) + "," + (plan.sweepKey.empty() ? "" : value + ",");
      for (const char* name : {"load_fraction", "step", "load_N", "particles", "positives", "auc_eps_xx"}) {
        appendRoundTrip(rows, number(j, name));
        rows += ',';
      }
      rows += r.runName + "\n";
      if (std::isfinite(number(j, "auc_eps_xx"))) aucs.push_back(number(j, "auc_eps_xx"));
    }
    const SampleStatistics s = sampleStatistics(aucs);
    stats += (plan.sweepKey.empty() ? "" : value + ",") + std::to_string(s.count);
    for (const double v : {s.mean, s.standardDeviation, s.min, s.max}) {
      stats += ',';
      appendRoundTrip(stats, v);
    }
    stats += '\n';
    if (!o.quiet) {
      std::printf("foresight%s%s: AUC of eps_xx at %.2f x peak predicting a broken bar at the end, over %zu "
                  "realisations: mean %.3f, std %.3f, min %.3f, max %.3f (0.5 = no foresight, 1 = perfect)\n",
                  plan.sweepKey.empty() ? "" : " ", value.c_str(), o.foresightLoad, s.count, s.mean,
                  s.standardDeviation, s.min, s.max);
    }
  }
  writeFileAtomically(dir / "foresight.csv", rows);
  writeFileAtomically(dir / "foresight_statistics.csv", stats);
}

// statistics.csv, crack_probability.csv (realisations.csv is kept up to date as runs end).
void writeAggregates(const EnsembleOptions& o, const Plan& plan, double cellSize) {
  const fs::path dir = o.out;
  const std::vector<RealisationRecord> finished = finishedRecords(plan);
  writeFileAtomically(dir / "realisations.csv", realisationsCsv(finished, plan.sweepKey));
  writeFileAtomically(dir / "statistics.csv", statisticsCsv(finished, plan.sweepKey, plan.sweepValues));
  std::vector<CrackProbabilityMap> maps;
  for (const std::string& value : plan.sweepValues) {
    std::vector<fs::path> runs;
    for (const RealisationRecord& r : finished) {
      if (r.sweepValue == value && r.status == kExitDone) runs.push_back(dir / "runs" / r.runName);
    }
    CrackProbabilityMap map;
    try {
      std::vector<std::string> overrides = o.overrides;
      if (!plan.sweepKey.empty()) overrides.push_back(plan.sweepKey + "=" + value);
      const SimulationParameters p = loadConfig(o.config, overrides);
      double x0 = 0.0, y0 = 0.0, x1 = p.specimen.width, y1 = p.specimen.height;
      if (!p.specimen.outline.empty()) {
        x0 = x1 = p.specimen.outline.front().x;
        y0 = y1 = p.specimen.outline.front().y;
        for (const Vec2& v : p.specimen.outline) {
          x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
        }
      }
      if (!runs.empty()) map = crackProbability(runs, x0, y0, x1 - x0, y1 - y0, cellSize);
    } catch (const ConfigError&) {
      // An invalid swept value: its realisations failed with status 2; its map stays empty.
    }
    maps.push_back(std::move(map));
  }
  writeFileAtomically(dir / "crack_probability.csv", crackProbabilityCsv(maps, plan.sweepKey, plan.sweepValues));
  if (o.foresightLoad > 0.0) writeForesight(o, plan, finished);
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
  Plan plan;
  SimulationParameters base;
  if (!makePlan(o, &plan, work.isRoot())) return kExitBadInput;
  try {
    base = loadConfig(o.config, o.overrides);
  } catch (const ConfigError& e) {
    if (work.isRoot()) std::fprintf(stderr, "polycrack: %s\n", e.what());
    return kExitBadInput;
  }
  const fs::path dir = o.out;
  std::error_code ec;
  fs::create_directories(dir / "runs", ec);
  if (ec) {
    if (work.isRoot()) std::fprintf(stderr, "polycrack: cannot create '%s': %s\n", (dir / "runs").c_str(), ec.message().c_str());
    return kExitBadInput;
  }
  int threads = o.threads;
  if (threads == 0 && work.size() > 1) {
    threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, work.localSize()));
  }
  const double cellSize = o.cellSize > 0.0 ? o.cellSize : base.specimen.particleSize;
  const std::size_t count = plan.realisations.size();
  if (work.isRoot() && !o.quiet) {
    std::printf("ensemble: %zu realisations (%zu seed%s x %zu value%s%s%s), %s, output in %s/\n", count,
                count / plan.sweepValues.size(), count / plan.sweepValues.size() == 1 ? "" : "s",
                plan.sweepValues.size(), plan.sweepValues.size() == 1 ? "" : "s",
                plan.sweepKey.empty() ? "" : " of ", plan.sweepKey.c_str(), work.describe().c_str(), dir.c_str());
    std::fflush(stdout);
  }

  std::size_t ended = 0;
  bool interrupted = false;
  const auto task = [&](std::size_t i) { return runRealisation(o, plan, plan.realisations[i], threads); };
  const auto done = [&](std::size_t i, int status) {
    RealisationRecord& r = plan.realisations[i];
    r.status = status;
    std::string endReason;
    readRealisationSummary(dir / "runs" / r.runName, &r, &endReason);
    if (status == kExitInterrupted) interrupted = true;
    ++ended;
    writeFileAtomically(dir / "realisations.csv", realisationsCsv(finishedRecords(plan), plan.sweepKey));
    if (!o.quiet) {
      std::printf("[%zu/%zu] %s: %s", ended, count, r.runName.c_str(), statusName(status));
      if (status == kExitDone || status == kExitUnstable) {
        std::printf(", %.0f particles, peak %.3f MPa at strain %.4g, %.0f broken bars", r.particles,
                    1e-6 * r.peakStress, r.strainAtPeak, r.brokenBarsFinal);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  };
  work.run(count, task, done, kExitInterrupted);
  if (!work.isRoot()) return kExitDone;

  writeAggregates(o, plan, cellSize);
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
                "statistics.csv,crack_probability.csv,pictures/,runs/}\n", count, failed, dir.c_str());
  }
  return kExitDone;
}

}  // namespace polycrack::app

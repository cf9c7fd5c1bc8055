#pragma once
// An ensemble's realisations and aggregates (`polycrack ensemble`, docs/ensembles.md) as library
// calls, for every front end: the command line spreads the realisations over MPI ranks
// (apps/polycrack/work_sharing) and prints; a Python module may run them in order. Each
// realisation is a run of the config into DIR/runs/<name>/ through run/run_request, so its run
// directory is the one `polycrack run --set <swept key>=<value> --set specimen.seed=<k>` writes.
// Nothing here prints: messages come back as lines without a program prefix.
//
//   plan      = makeEnsemblePlan(seeds, sweep)               (run/ensemble_plan)
//   prepareEnsemble(request)                                  bad input: one line, status 2
//   for every i (anywhere):  runRealisation(request, plan, i, hooks)
//   as each ends (one place): recordRealisation(request.out, plan, i, status)
//   at the end:               aggregateEnsemble(request, plan)
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "polycrack/reports/ensemble_results.hpp"
#include "polycrack/run/ensemble_foresight.hpp"
#include "polycrack/run/ensemble_plan.hpp"
#include "polycrack/run/run_request.hpp"

namespace polycrack {

struct EnsembleRequest {
  std::filesystem::path config;        // the TOML config (docs/config.md)
  std::filesystem::path out;           // the ensemble directory DIR
  std::vector<std::string> overrides;  // "section.key=value" for every realisation (before the swept key and the seed)
  int threads = 0;                     // OpenMP threads per realisation; 0: run.threads of the config, else OpenMP's default
  double cellSize = 0.0;               // [m] cell of the crack-probability map, > 0; 0: specimen.particle_size of the config
  double foresightLoad = 0.0;          // F of the foresight study (run/ensemble_foresight), in (0, 1]; 0: none
};

// The refusal of a foresight load for a config of specimen.dimensions = 3 (status 2).
inline constexpr std::string_view kNoForesight3DMessage =
    "--foresight-load: the foresight study replays the plane model (its RVE strains, its crack analysis); "
    "specimen.dimensions = 3 has neither yet: run the 3D ensemble without --foresight-load";

// Validates the config with the request's overrides (a 3D config with a foresight load is
// refused: kNoForesight3DMessage) and creates DIR/runs/. Returns false with *error set to the one
// line to show (the config's message, or that DIR/runs cannot be created).
bool prepareEnsemble(const EnsembleRequest& request, std::string* error);

// DIR/runs/<run name>/ of a realisation.
std::filesystem::path realisationDirectory(const std::filesystem::path& ensembleDir, const RealisationRecord& realisation);

// Restart: the status of a realisation whose run directory holds the summary.json of an ended run
// (kRunDone, kRunUnstable); -1 when it is still to run: no summary (not started, partial files,
// bad input) or that of an interrupted run (it continues from its checkpoint).
int endedRealisationStatus(const std::filesystem::path& runDir);

struct RealisationHooks {
  // Called just before the realisation runs or resumes (not when restart skips it), with its run
  // directory: the hooks of that run (the stop flag, the plots, the message of an unstable run).
  // May be empty: no hooks.
  std::function<RunHooks(const std::filesystem::path& runDir)> runHooks;
};

struct RealisationReport {
  int status = kRunDone;              // the run's status (run/run_status.hpp)
  bool skipped = false;               // ended before (restart): not run again
  std::vector<std::string> messages;  // for stderr, in order: bad input, an error that stopped the run, warnings
  std::string notice;                 // for stdout: a resume with nothing to do
};

// Makes realisation `index` of the plan complete in its run directory: nothing to do when it holds
// the summary of an ended run; the interrupted run continued from its checkpoint.bin (as `polycrack
// resume`); else the run afresh (over partial files). With a foresight load, the study of a
// completed run, unless its foresight.json holds the same load fraction. Exceptions of the run
// (an output that cannot be written) end it with kRunOutputError and a message.
RealisationReport runRealisation(const EnsembleRequest& request, const EnsemblePlan& plan, std::size_t index,
                                 const RealisationHooks& hooks);

// After realisation `index` ended with `status` (wherever it ran): its record takes the status and
// the numbers of its summary.json, and DIR/realisations.csv is rewritten with every record that
// has a status.
void recordRealisation(const std::filesystem::path& ensembleDir, EnsemblePlan& plan, std::size_t index, int status);

// The records that have a status, in plan order.
std::vector<RealisationRecord> finishedRealisations(const EnsemblePlan& plan);

struct EnsembleAggregates {
  // With a foresight load: per swept value (in plan order), the AUCs of its completed realisations.
  std::vector<ForesightStatistics> foresight;
};

// Writes the aggregates of the realisations that have a status into DIR: realisations.csv,
// statistics.csv (with the crack scatter of each swept value), crack_probability.csv (a grid over
// the specimen's bounding box of each swept value; empty for a value the config refuses),
// crack_distances.csv (the pattern distance of every pair of completed realisations of the same
// swept value, on the same grid), and with a foresight load foresight.csv and
// foresight_statistics.csv. Throws ConfigError when the config with the request's overrides is
// invalid (prepareEnsemble refuses it first), and what the writers throw.
EnsembleAggregates aggregateEnsemble(const EnsembleRequest& request, const EnsemblePlan& plan);

}  // namespace polycrack

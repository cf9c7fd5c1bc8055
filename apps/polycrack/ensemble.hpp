#pragma once
// `polycrack ensemble CONFIG.toml --seeds A-B [--sweep section.key=v1,v2,...] --out DIR`: many
// realisations of one compression test (seed x swept value), spread over MPI ranks with dynamic
// work sharing (work_sharing.hpp), each in its own run directory DIR/runs/<value>_seed<k>/ made by
// the same code as `polycrack run`, then the aggregates in DIR and the pictures
// (scripts/plot_ensemble.py). The plan, the restart, the runs and the aggregation are the
// library's (run/ensemble_plan.hpp, run/ensemble_run.hpp); this program adds the options, the
// transport and the messages. docs/ensembles.md.
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace polycrack::app {

struct EnsembleOptions {
  std::string config;
  std::string seeds;                    // "A-B" (inclusive) or "A"
  std::string sweep;                    // "section.key=v1,v2,..." or empty
  std::string out;
  std::vector<std::string> overrides;   // --set for every realisation
  int threads = 0;                      // OpenMP threads per realisation; 0: cores / processes on the machine
  double cellSize = 0.0;                // [m] cell of the crack-probability map; 0: specimen.particle_size
  double foresightLoad = 0.0;           // F of the foresight study (studies/foresight.hpp); 0: none
  bool quiet = false;
  bool noPlots = false;
};

// Registers the subcommand and its options on `app` (main.cpp).
CLI::App* addEnsembleCommand(CLI::App& app, EnsembleOptions& options);

// Exit status: 0 when every realisation has a status (failed ones are recorded in
// realisations.csv), 2 bad input of the ensemble itself, 130 interrupted.
int runEnsemble(const EnsembleOptions& options);

}  // namespace polycrack::app

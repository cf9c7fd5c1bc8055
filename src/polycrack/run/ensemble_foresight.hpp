#pragma once
// The foresight study of an ensemble's realisations (`--foresight-load F`, studies/foresight.hpp,
// docs/ensembles.md) on their run directories: runs/<name>/foresight.json per completed
// realisation, and in DIR foresight.csv and foresight_statistics.csv.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "polycrack/run/realisation_record.hpp"
#include "polycrack/run/ensemble_plan.hpp"

namespace polycrack {

// The study of the completed run in `runDir` at `loadFraction` (0, 1], into runDir/foresight.json,
// unless that already holds the same load fraction; `threads` > 0 is the replay's thread count.
// Returns "" or the warning line (a failed study is a warning: the realisation itself is done).
std::string ensureForesight(const std::filesystem::path& runDir, double loadFraction, int threads);

// The AUC statistics of one swept value's realisations: eps_xx, eps_1 (the largest principal
// strain) and the AE density predicting any broken bar and the macro-crack (studies/foresight.hpp).
struct ForesightStatistics {
  SampleStatistics lateralAny, principalAny, lateralMacro, principalMacro, emissionAny, emissionMacro;
};

// foresight.csv (one row per completed realisation with a foresight.json: seed, [swept value,]
// load_fraction, step, load_N, particles, positives, positives_macro, auc_eps_xx, auc_eps_1,
// auc_eps_xx_macro, auc_eps_1_macro, auc_ae_density, auc_ae_density_macro, run) and
// foresight_statistics.csv (per swept value: [value,] realisations, auc_mean, auc_std, auc_min,
// auc_max of auc_eps_xx, then for each of auc_eps_1, auc_eps_xx_macro, auc_eps_1_macro,
// auc_ae_density, auc_ae_density_macro its _count, _mean, _std, _min, _max) in
// `ensembleDir`, from the records of `finished`. Returns the statistics per swept value, in plan
// order.
std::vector<ForesightStatistics> writeForesightTables(const std::filesystem::path& ensembleDir, const EnsemblePlan& plan,
                                                      std::span<const RealisationRecord> finished);

}  // namespace polycrack

#pragma once
// The foresight study of an ensemble (`polycrack ensemble --foresight-load F`, docs/ensembles.md):
// can the homogenised strain field before the peak tell where the bars will have broken at the
// end of the run?
//
//   replay the run (the same parameters and specimen give the same states, bit for bit) up to the
//     first series row whose load reaches F x the run's peak load (F < 1: before the peak);
//   score of particle p = its RVE strain eps_xx there (analysis/rve_fields; lateral extension,
//     positive; particles without an RVE value, and those with a bar broken already at that
//     row, are left out: the question is about breakage still to come);
//   label of p = 1 when one of p's bars is among the bars broken at the end of the run;
//   AUC of the score as a predictor of the label (analysis/roc).
// AUC 0.5: the strain field at F x peak says nothing about where the cracks will be; 1: every
// particle next to a later crack had a larger eps_xx than every particle that stays intact.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace polycrack {
struct SimulationParameters;
struct Specimen;

struct ForesightResult {
  double loadFraction = 0.0;   // F [-]
  std::int64_t step = -1;      // step of the series row that first reached F x peak; -1 when none did
  double load = std::numeric_limits<double>::quiet_NaN();  // load at that row [N]
  std::size_t particles = 0;   // particles with an RVE strain and no broken bar at that row
  std::size_t positives = 0;   // of those, with a bar broken at the end
  double auc = std::numeric_limits<double>::quiet_NaN();   // NaN without positives or negatives
};

// `peakLoad` [N] and `brokenBonds` (bond indices) from the original run's summary.json and
// breaks.csv; `loadFraction` in (0, 1].
ForesightResult foresightStudy(const SimulationParameters& parameters, const Specimen& specimen, double peakLoad,
                               double loadFraction, std::span<const std::uint32_t> brokenBonds);

}  // namespace polycrack

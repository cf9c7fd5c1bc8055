#pragma once
// The foresight study of an ensemble (`polycrack ensemble --foresight-load F`, docs/ensembles.md):
// can the homogenised strain field before the peak tell where the bars will have broken at the
// end of the run, and where the macro-crack will run?
//
//   replay the run (the same parameters and specimen give the same states, bit for bit) up to the
//     first series row whose load reaches F x the run's peak load (F < 1: before the peak);
//   scores of particle p there (analysis/rve_fields; particles without an RVE value, and
//     those with a bar broken already at that row, are left out: the question is about breakage
//     still to come):
//       eps_xx  its RVE strain across the load (lateral extension, positive);
//       eps_1   its largest principal RVE strain (eps_xx + eps_yy) / 2
//               + sqrt(((eps_xx - eps_yy) / 2)^2 + eps_xy^2), the tensile strain whatever its
//               direction (eps_xy the tensor component, docs/model.md section 7);
//   and a third, what a laboratory hears rather than sees:
//       ae_density  the AE density at p's centroid: the events of the breaks up to that row
//                   (analysis/emission, the test's own catalogue) located within the RVE radius r
//                   of p, over pi r^2 [events / m^2] (eventDensity);
//   two labels of p:
//       any     one of p's bars is among the bars broken at the end of the run;
//       macro   one of p's bars is a face of the largest crack at the end (the macro-crack,
//               analysis/cracks: the longest crack of the end state);
//   AUC of each score as a predictor of each label (analysis/roc).
// AUC 0.5: the strain field at F x peak says nothing about where the cracks will be; 1: every
// particle next to a later crack had a larger score than every particle that stays intact.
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
  std::size_t positivesMacro = 0;  // of those, on the largest crack at the end
  // AUCs, NaN without positives or negatives (the macro ones also without a macro-crack):
  double auc = std::numeric_limits<double>::quiet_NaN();                // eps_xx, label any
  double aucPrincipal = std::numeric_limits<double>::quiet_NaN();       // eps_1, label any
  double aucMacro = std::numeric_limits<double>::quiet_NaN();           // eps_xx, label macro
  double aucPrincipalMacro = std::numeric_limits<double>::quiet_NaN();  // eps_1, label macro
  double aucEmission = std::numeric_limits<double>::quiet_NaN();        // ae_density, label any
  double aucEmissionMacro = std::numeric_limits<double>::quiet_NaN();   // ae_density, label macro
};

// The largest principal strain eps_1 of a symmetric 2D strain tensor [-] (the formula above).
double largestPrincipalStrain(double strainXx, double strainYy, double strainXy);

// `peakLoad` [N], `brokenBonds` (bond indices) and `macroCrackBonds` (the bonds of the largest
// crack; may be empty: the macro AUCs are then NaN) from the original run's summary.json,
// breaks.csv and crack_faces.csv; `loadFraction` in (0, 1].
ForesightResult foresightStudy(const SimulationParameters& parameters, const Specimen& specimen, double peakLoad,
                               double loadFraction, std::span<const std::uint32_t> brokenBonds,
                               std::span<const std::uint32_t> macroCrackBonds);

}  // namespace polycrack

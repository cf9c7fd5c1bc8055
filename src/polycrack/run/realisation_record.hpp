#pragma once
// The realisations of an ensemble (`polycrack ensemble`, docs/ensembles.md) and their tables:
// realisations.csv (one row per realisation) and statistics.csv (per swept value: mean, standard
// deviation, coefficient of variation, min, max; analysis/ensemble_statistics).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "polycrack/analysis/ensemble_statistics.hpp"

namespace polycrack {

// One realisation: a seed and (with a sweep) one value of the swept key, its own run directory.
struct RealisationRecord {
  std::int64_t seed = 0;
  std::string sweepValue;  // the value's text as given on the command line; empty without a sweep
  std::string runName;     // directory under DIR/runs/
  int status = -1;         // exit status of the run (0 done, 1 output error, 2 bad input, 3 unstable, 130 interrupted)
  // From summary.json; NaN when the run wrote none (bad input).
  double particles = kNotAvailable;
  double peakLoad = kNotAvailable;        // [N]
  double peakStress = kNotAvailable;      // [Pa], positive in compression (channel stress_Pa)
  double strainAtPeak = kNotAvailable;    // [-], negative in compression
  double brokenBarsFinal = kNotAvailable;
};

// The run directory's name for a realisation: "<value>_seed<k>" (characters other than
// [A-Za-z0-9.+-] of the value replaced by '_'), or "seed<k>" without a sweep.
std::string realisationRunName(std::string_view sweepValue, std::int64_t seed);

// Reads DIR/summary.json into the record's numbers. Returns false (record unchanged) when there is
// no readable summary; *endReason gets its end_reason.
bool readRealisationSummary(const std::filesystem::path& runDir, RealisationRecord* record, std::string* endReason);

// realisations.csv: seed,[<sweep key>,]particles,peak_load_N,peak_stress_Pa,strain_at_peak,
// broken_bars_final,status,run. Numbers round-trip exact, "nan" where not available.
std::string realisationsCsv(std::span<const RealisationRecord> records, std::string_view sweepKey);

// statistics.csv, one row per swept value (in the order given; one row "" without a sweep), over
// the realisations with status 0: [<sweep key>,]realisations,failed,particles_mean, then for
// peak_stress_Pa, strain_at_peak, broken_bars_final each _mean,_std,_cv,_min,_max, then
// crack_pairs and crack_distance_m_mean,_std,_min,_max, crack_overlap_mean,_std,_min,_max from
// `scatter` (one per swept value, in the same order; NaN and 0 pairs where it is shorter).
std::string statisticsCsv(std::span<const RealisationRecord> records, std::string_view sweepKey,
                          std::span<const std::string> sweepValues, std::span<const CrackScatter> scatter = {});

}  // namespace polycrack

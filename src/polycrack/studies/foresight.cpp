#include "polycrack/studies/foresight.hpp"

#include <cmath>
#include <vector>

#include "polycrack/analysis/roc.hpp"
#include "polycrack/experiments/lab_test.hpp"

namespace polycrack {

ForesightResult foresightStudy(const SimulationParameters& parameters, const Specimen& specimen, double peakLoad,
                               double loadFraction, std::span<const std::uint32_t> brokenBonds) {
  ForesightResult result;
  result.loadFraction = loadFraction;
  LabTest test(parameters, specimen);
  // Loads are positive in compression (channel load_N, experiments/lab_test.hpp).
  const double threshold = loadFraction * peakLoad;
  const auto atThreshold = [&] { return !test.series().empty() && test.series().last(channel::kLoad) >= threshold; };
  bool reached = false;
  while (!reached && test.advance()) reached = atThreshold();
  reached = reached || atThreshold();
  if (!reached) return result;
  result.step = static_cast<std::int64_t>(test.series().last(channel::kStep));
  result.load = test.series().last(channel::kLoad);

  const System& system = test.system();
  std::vector<std::uint8_t> nextToCrack(system.particleCount(), 0);
  for (const std::uint32_t b : brokenBonds) {
    if (b >= system.bonds.size()) continue;
    nextToCrack[system.bonds.first[b]] = 1;
    nextToCrack[system.bonds.second[b]] = 1;
  }
  // Particles with a bar broken already at this row are cracked, not foreseen: left out.
  std::vector<std::uint8_t> crackedAlready(system.particleCount(), 0);
  for (std::size_t b = 0; b < system.bonds.size(); ++b) {
    if (system.bonds.broken[b] == 0) continue;
    crackedAlready[system.bonds.first[b]] = 1;
    crackedAlready[system.bonds.second[b]] = 1;
  }
  const RveFields& fields = test.fields();
  std::vector<double> scores;
  std::vector<std::uint8_t> labels;
  for (std::uint32_t p = 0; p < fields.size(); ++p) {
    if (!fields.hasValue(p) || !std::isfinite(fields.strainXx[p]) || crackedAlready[p] != 0) continue;
    scores.push_back(fields.strainXx[p]);
    labels.push_back(nextToCrack[p]);
    result.positives += nextToCrack[p];
  }
  result.particles = scores.size();
  result.auc = rocAuc(scores, labels);
  return result;
}

}  // namespace polycrack

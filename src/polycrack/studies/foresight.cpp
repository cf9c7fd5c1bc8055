#include "polycrack/studies/foresight.hpp"

#include <cmath>
#include <vector>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/analysis/roc.hpp"
#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/experiments/lab_test.hpp"

namespace polycrack {

double largestPrincipalStrain(double strainXx, double strainYy, double strainXy) {
  const double mean = 0.5 * (strainXx + strainYy);
  const double halfDifference = 0.5 * (strainXx - strainYy);
  return mean + std::hypot(halfDifference, strainXy);
}

namespace {

// 1 for both particles of each listed bond (indices beyond the bonds are ignored).
std::vector<std::uint8_t> particlesOfBonds(const System& system, std::span<const std::uint32_t> bonds) {
  std::vector<std::uint8_t> marked(system.particleCount(), 0);
  for (const std::uint32_t b : bonds) {
    if (b >= system.bonds.size()) continue;
    marked[system.bonds.first[b]] = 1;
    marked[system.bonds.second[b]] = 1;
  }
  return marked;
}

}  // namespace

ForesightResult foresightStudy(const SimulationParameters& parameters, const Specimen& specimen, double peakLoad,
                               double loadFraction, std::span<const std::uint32_t> brokenBonds,
                               std::span<const std::uint32_t> macroCrackBonds) {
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
  const std::vector<std::uint8_t> nextToCrack = particlesOfBonds(system, brokenBonds);
  const std::vector<std::uint8_t> onMacroCrack = particlesOfBonds(system, macroCrackBonds);
  // Particles with a bar broken already at this row are cracked, not foreseen: left out.
  std::vector<std::uint8_t> crackedAlready(system.particleCount(), 0);
  for (std::size_t b = 0; b < system.bonds.size(); ++b) {
    if (system.bonds.broken[b] == 0) continue;
    crackedAlready[system.bonds.first[b]] = 1;
    crackedAlready[system.bonds.second[b]] = 1;
  }
  const RveFields& fields = test.fields();
  std::vector<double> lateral, principal;
  std::vector<Vec2> centroids;
  std::vector<std::uint8_t> labels, macroLabels;
  for (std::uint32_t p = 0; p < fields.size(); ++p) {
    if (!fields.hasValue(p) || !std::isfinite(fields.strainXx[p]) || crackedAlready[p] != 0) continue;
    centroids.push_back(system.position[p]);
    lateral.push_back(fields.strainXx[p]);
    principal.push_back(largestPrincipalStrain(fields.strainXx[p], fields.strainYy[p], fields.strainXy[p]));
    labels.push_back(nextToCrack[p]);
    macroLabels.push_back(onMacroCrack[p]);
    result.positives += nextToCrack[p];
    result.positivesMacro += onMacroCrack[p];
  }
  std::vector<double> emissionDensity(centroids.size());
  eventDensity(test.emission().events(), centroids, rveRadius(parameters), emissionDensity);
  result.particles = lateral.size();
  result.auc = rocAuc(lateral, labels);
  result.aucPrincipal = rocAuc(principal, labels);
  result.aucEmission = rocAuc(emissionDensity, labels);
  if (!macroCrackBonds.empty()) {
    result.aucMacro = rocAuc(lateral, macroLabels);
    result.aucPrincipalMacro = rocAuc(principal, macroLabels);
    result.aucEmissionMacro = rocAuc(emissionDensity, macroLabels);
  }
  return result;
}

}  // namespace polycrack

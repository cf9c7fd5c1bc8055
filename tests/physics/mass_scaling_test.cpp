// One sliver must not set the step of the whole specimen (docs/model.md section 6): the
// distribution of the per-particle stability limits of the examples, and the mass scaling of
// the few particles below half the median (sim/time_step scaleLightParticles, run.mass_scaling).
// The distribution is printed (min, 0.1 %, 1 %, 5 %, median, as fractions of the median) for
// the paper's cube and the notched example, with Euler-Bernoulli and Timoshenko beams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "polycrack/config/config.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/time_step.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

// The per-particle limits [s], sorted.
std::vector<double> sortedLimits(const System& s) {
  std::vector<double> limits;
  for (const ParticleFrequencyBound& b : particleFrequencyBounds(s)) {
    limits.push_back(dampedVerletLimit(b.omegaSquared, b.dampingRate));
  }
  std::sort(limits.begin(), limits.end());
  return limits;
}

double quantile(const std::vector<double>& sorted, double q) {
  return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * static_cast<double>(sorted.size())))];
}

void printDistribution(const char* label, const std::vector<double>& sorted) {
  const double median = quantile(sorted, 0.5);
  std::printf("  %-28s median %.4g s; min %.3f, 0.1 %% %.3f, 1 %% %.3f, 5 %% %.3f of it\n", label, median,
              sorted.front() / median, quantile(sorted, 0.001) / median, quantile(sorted, 0.01) / median,
              quantile(sorted, 0.05) / median);
}

SimulationParameters example(const char* name, BeamTheory theory, double massScaling) {
  SimulationParameters p = loadConfig(std::string(POLYCRACK_SOURCE_DIR) + "/examples/" + name, {});
  p.bonds.beamTheory = theory;
  p.run.massScaling = massScaling;
  return p;
}

TEST(MassScaling, LiftsTheFewLightestParticlesToHalfTheMedianLimit) {
  for (const char* name : {"cube.toml", "notched.toml"}) {
    for (const BeamTheory theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
      const SimulationParameters own = example(name, theory, 0.0);
      const Specimen specimen = generateSpecimen(own.specimen);
      const System unscaled = buildSystem(specimen, own);
      System scaled = unscaled;
      const MassScaling m = scaleLightParticles(scaled, 0.5);
      const std::vector<double> before = sortedLimits(unscaled), after = sortedLimits(scaled);
      std::printf("%s, %s: %u particles; %zu mass-scaled (largest factor %.2f, %.3g %% mass added); limit %.4g -> %.4g s\n",
                  name, theory == BeamTheory::Timoshenko ? "Timoshenko" : "Euler-Bernoulli", unscaled.particleCount(),
                  m.particles, m.largestFactor, 100.0 * m.addedMass / m.totalMass, before.front(), after.front());
      printDistribution("own masses:", before);
      printDistribution("scaled:", after);
      EXPECT_GE(after.front(), (1.0 - 1e-9) * m.target);
      EXPECT_NEAR(m.target, 0.5 * quantile(before, 0.5), 1e-12 * m.target);
      EXPECT_LT(m.particles, unscaled.particleCount() / 20) << "the few, not the bulk";
      EXPECT_LT(m.addedMass, 0.01 * m.totalMass);
      // only the scaled particles change, each by one factor on mass and inertia (rho kept)
      for (std::uint32_t i = 0; i < unscaled.particleCount(); ++i) {
        if (scaled.mass[i] == unscaled.mass[i]) {
          EXPECT_EQ(scaled.inverseInertia[i], unscaled.inverseInertia[i]);
          continue;
        }
        EXPECT_GT(scaled.mass[i], unscaled.mass[i]);
        const double factor = scaled.mass[i] / unscaled.mass[i];
        EXPECT_NEAR(unscaled.inverseInertia[i] / scaled.inverseInertia[i], factor, 1e-12 * factor);
      }
      // buildSystem applies the same rule (run.mass_scaling)
      const System built = buildSystem(specimen, example(name, theory, 0.5));
      EXPECT_EQ(built.mass, scaled.mass);
      EXPECT_EQ(built.bonds.reducedMass, scaled.bonds.reducedMass);
    }
  }
}

TEST(MassScaling, OffLeavesTheMassesOfTheMaterial) {
  const SimulationParameters p = example("notched.toml", BeamTheory::Timoshenko, 0.0);
  const Specimen specimen = generateSpecimen(p.specimen);
  const System s = buildSystem(specimen, p);
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    const double own = p.material.density * signedArea(specimen.particles[i]) * p.specimen.thickness;
    EXPECT_NEAR(s.mass[i], own, 1e-12 * own);
  }
}

}  // namespace
}  // namespace polycrack

// The elastic stiffness of an unnotched beam in three-point bending (experiments/bending) against
// beam theory with shear (Timoshenko & Gere, Mechanics of Materials, sections 9.3 and 10.6): the
// mid-span deflection of the neutral axis relative to the neutral axis over the supports is
//   delta / P = S^3 / (48 E I) + S / (4 kappa G A),   I = d h^3 / 12, A = d h, kappa = 5/6,
//   G = E / (2 (1 + nu)),
// within 10 % (the tolerance), with E and nu of the same lattice measured independently
// in an elastic compression test of a square (stress over the band gauges' strain, and their
// ratio). The shear term is a quarter of the bending term at S / h = 3.2, so a beam without it
// (Euler-Bernoulli) would miss by about 20 %. The deflection is taken between particles, not from
// the nose's travel, which adds the indentation of the nose and the supports (as a laboratory
// measures it with a yoke on the beam's neutral axis, JCI-S-001). Measured: 0.96 on 3 mm particles.
// Slow (about 35 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "polycrack/analysis/linear_fit.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

// The default material with bonds that do not break: the elastic lattice.
SimulationParameters elasticMaterial() {
  SimulationParameters p;
  p.specimen.particleSize = 0.003;
  p.specimen.thickness = 0.05;
  p.bonds.maxStrain = 1.0;
  p.bonds.maxRotation = 1.0;
  p.output.every = 100;
  return p;
}

struct ElasticConstants {
  double youngsModulus = 0.0;  // E [Pa]
  double poissonRatio = 0.0;   // nu [-]
};

// Uniaxial compression of a 5 cm square to a strain of 3e-4, the fit over strains 1e-4 .. 3e-4.
ElasticConstants compressionModuli() {
  SimulationParameters p = elasticMaterial();
  p.specimen.width = p.specimen.height = 0.05;
  LabTest test(p, generateSpecimen(p.specimen));
  std::vector<double> strain, stress, ratio;
  while (test.advance()) {
    const double e = -test.series().last(channel::kStrainLong);
    if (e > 1e-4) {
      strain.push_back(e);
      stress.push_back(test.series().last(channel::kStress));
      ratio.push_back(test.series().last(channel::kStrainRatio));
    }
    if (e > 3e-4) break;
  }
  EXPECT_EQ(test.system().breaks.size(), 0u);
  ElasticConstants c;
  c.youngsModulus = fitLine(strain, stress).slope;
  for (double r : ratio) c.poissonRatio += r / static_cast<double>(ratio.size());
  return c;
}

// Mean vertical displacement [m] of the particles whose initial centroid lies within `radius` of `point`.
double meanDisplacementY(const System& s, const std::vector<std::uint32_t>& particles) {
  double sum = 0.0;
  for (std::uint32_t i : particles) sum += s.position[i].y - s.initialPosition[i].y;
  return sum / static_cast<double>(particles.size());
}

std::vector<std::uint32_t> particlesNear(const System& s, Vec2 point, double radius) {
  std::vector<std::uint32_t> near;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    if (length(s.initialPosition[i] - point) < radius) near.push_back(i);
  }
  return near;
}

TEST(BendingStiffness, UnnotchedBeamFollowsBeamTheoryWithShear) {
  const ElasticConstants c = compressionModuli();
  std::printf("elastic compression: E = %.4g GPa, nu = %.3f\n", 1e-9 * c.youngsModulus, c.poissonRatio);
  ASSERT_GT(c.youngsModulus, 0.0);

  SimulationParameters p = elasticMaterial();
  p.test.kind = TestKind::Bending;
  p.specimen.width = 0.2;
  p.specimen.height = 0.05;
  p.loading.span = 0.16;
  p.loading.velocity = 0.1;
  LabTest test(p, generateSpecimen(p.specimen));
  const System& s = test.system();
  const double a = p.specimen.particleSize, h = p.specimen.height, d = p.specimen.thickness, span = p.loading.span;
  const double xMid = 0.1, yAxis = 0.5 * h;
  const std::vector<std::uint32_t> mid = particlesNear(s, {xMid, yAxis}, a);
  const std::vector<std::uint32_t> left = particlesNear(s, {xMid - 0.5 * span, yAxis}, a);
  const std::vector<std::uint32_t> right = particlesNear(s, {xMid + 0.5 * span, yAxis}, a);
  ASSERT_FALSE(mid.empty() || left.empty() || right.empty());

  // Loaded to 4 kN (about half the cracking load of such a beam); the fit over 1.5-4 kN, above
  // the seating of the rollers.
  std::vector<double> deflection, load;
  while (test.advance()) {
    const double P = test.series().last(channel::kLoad);
    if (P > 1.5e3) {
      const double support = 0.5 * (meanDisplacementY(s, left) + meanDisplacementY(s, right));
      deflection.push_back(support - meanDisplacementY(s, mid));
      load.push_back(P);
    }
    if (P > 4e3) break;
  }
  ASSERT_EQ(test.endReason(), EndReason::Running);
  ASSERT_GE(load.size(), 5u);
  const double stiffness = fitLine(deflection, load).slope;  // [N/m]

  const double E = c.youngsModulus, G = E / (2.0 * (1.0 + c.poissonRatio));
  const double I = d * h * h * h / 12.0, A = d * h, kappa = 5.0 / 6.0;
  const double bending = span * span * span / (48.0 * E * I), shear = span / (4.0 * kappa * G * A);
  const double theory = 1.0 / (bending + shear);
  std::printf("beam: stiffness %.4g N/m, beam theory with shear %.4g N/m (ratio %.3f), without shear %.4g N/m\n",
              stiffness, theory, stiffness / theory, 1.0 / bending);
  EXPECT_NEAR(stiffness / theory, 1.0, 0.10);
}

}  // namespace
}  // namespace polycrack

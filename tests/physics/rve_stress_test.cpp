// Patch test of the RVE stress (paper eq. 5, docs/model.md section 7): a specimen under uniaxial
// compression at rest carries the uniform stress sigma_yy = -load / (width * thickness), so the
// mean RVE stress of the interior particles must equal it. This fixes the prefactor of eq. 5:
// 1 / V with the symmetrised sum, V = A_S d (analysis/rve_fields.hpp); the paper's printed
// 1 / (2 pi r^2 d) with an unsymmetrised sum would give half the applied stress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/experiments/compression.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

// Kinetic quench (dynamic relaxation): a particle that moves against its force loses its
// velocity; the elastic state is untouched, the time step too. Far faster than the contact and
// bar damping, which hardly damp the specimen's long-wave modes.
void quench(System& s) {
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    if (dot(s.velocity[i], s.force[i]) < 0.0) s.velocity[i] = {};
    if (s.angularVelocity[i] * s.torque[i] < 0.0) s.angularVelocity[i] = 0.0;
  }
}

TEST(RveStress, UniaxialCompressionAtRestGivesTheAppliedStressInTheInterior) {
  // 6 cm square of 3 mm bars (400 particles), RVE radius 4 a = 12 mm: 144 interior particles.
  SimulationParameters p;
  p.specimen.width = 0.06;
  p.specimen.height = 0.06;
  p.specimen.particleSize = 0.003;
  p.specimen.seed = 3;
  // The bar material this test was written and measured with (the defaults before the
  // calibration, docs/model.md): the patch test is about the RVE average, not the material. With
  // the default beams the RVE average still matches (0.997 of the applied stress), but the
  // relaxation (quench criterion met after 4000 steps) leaves the two platen loads 1.01 % apart,
  // just over the 1 % this test allows for "at rest".
  p.bonds.model = BondModel::Bar;
  p.bonds.stiffness = 3.0e10;
  p.material.contactStiffness = 3.0e10;
  p.material.normalDamping = 1.0e5;
  p.material.tangentialDamping = 1.0e5;
  p.bonds.damping = 1.0e5;
  p.loading.velocity = 0.5;  // fast loading, then held and relaxed
  p.output.every = 50;
  const Specimen specimen = generateSpecimen(p.specimen);
  LabTest test(p, specimen);

  // Load to a platen travel of 0.4 per mille of the height (24 um). Measured once with these
  // parameters at the standard 0.1 m/s, the peak of this specimen is 283 kN at 117 um, so the
  // load held here (about 59 kN) is about 20 % of the peak, in the elastic branch.
  const double travel = 4e-4 * p.specimen.height;
  while (test.advance() && test.series().last(channel::kDisplacement) < travel) {
  }
  ASSERT_EQ(test.endReason(), EndReason::Running);
  System& s = test.system();
  const std::size_t upper = test.bodyIndex(CompressionExperiment::kUpperPlaten);
  const std::size_t lower = test.bodyIndex(CompressionExperiment::kLowerPlaten);
  s.bodies[upper].control.kind = BodyControlKind::Fixed;  // hold the platen
  s.bodies[upper].velocity = {};

  // Hold and relax until the kinetic energy is below 1e-6 of the work done on the specimen
  // (blocks of 100 steps, at most 5000 steps; about 1000 are needed).
  const double work = 0.5 * s.bodies[upper].reaction.y * travel;
  int blocks = 0;
  for (; blocks < 50 && !(kineticEnergy(s) < 1e-6 * work && blocks > 0); ++blocks) {
    for (int n = 0; n < 100; ++n) {
      step(s);
      quench(s);
    }
  }
  ASSERT_LT(kineticEnergy(s), 1e-6 * work) << "not at rest after " << blocks * 100 << " steps";
  EXPECT_EQ(s.breaks.size(), 0u) << "the patch test must stay elastic";
  const double load = s.bodies[upper].reaction.y;
  const double loadLower = -s.bodies[lower].reaction.y;
  ASSERT_GT(load, 0.0);
  EXPECT_NEAR(loadLower / load, 1.0, 0.01) << "both platens carry the same load at rest";

  RveAnalysis rve(s, specimen.outline, rveRadius(p));
  RveFields fields;
  rve.evaluate(s, &fields);
  double sxx = 0.0, syy = 0.0, syyCircle = 0.0;
  std::size_t count = 0;
  for (std::uint32_t i = 0; i < fields.size(); ++i) {
    if (!fields.hasValue(i)) continue;
    sxx += fields.stressXx[i];
    syy += fields.stressYy[i];
    // The same sum over pi r^2 d instead of A_S d (for the record, not asserted).
    syyCircle += fields.stressYy[i] * fields.setArea[i] / (M_PI * rve.radius() * rve.radius());
    ++count;
  }
  ASSERT_GE(count, 100u);
  sxx /= static_cast<double>(count);
  syy /= static_cast<double>(count);
  syyCircle /= static_cast<double>(count);
  // Compression negative: sigma_yy = -load / (width * thickness).
  const double applied = -load / (p.specimen.width * p.specimen.thickness);
  std::printf("load %.4g N after %d relaxation steps; interior mean sigma_yy / applied = %.4f "
              "(with pi r^2 d: %.4f), sigma_xx / sigma_yy = %.4f, %zu particles\n",
              load, blocks * 100, syy / applied, syyCircle / applied, sxx / syy, count);
  EXPECT_NEAR(syy / applied, 1.0, 0.05);
  EXPECT_LT(std::abs(sxx), 0.05 * std::abs(syy));
}

}  // namespace
}  // namespace polycrack

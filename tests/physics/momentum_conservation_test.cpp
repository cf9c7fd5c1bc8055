// A free bonded lattice keeps its linear and angular momentum (docs/model.md sections 3, 4, 6).
// No bodies, no damping, no gravity: every force of the step is internal (bonds and contacts,
// each written once and applied to both particles with opposite signs), and each bond's and
// contact's forces and couples have no net torque about any point. Velocity Verlet then keeps
//   P = sum m v   and   L = sum (m x cross v + theta omega)   (about the origin)
// to rounding: a kick adds dt/2 sum F = 0 to P and dt/2 sum (x cross F + tau) = 0 to L, and the
// drift x += dt v leaves x cross v unchanged. Tolerance: 1e-10 of sum m |v| and of
// sum (m |x cross v| + theta |omega|) at the start, over 10^4 steps.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/time_step.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

using testing::angularMomentum;
using testing::linearMomentum;

constexpr int kSteps = 10'000;
constexpr double kTolerance = 1e-10;  // relative, see the file comment

// A 4 cm x 4 cm lattice of 4 mm particles (about 100) with the default material, undamped.
SimulationParameters freeLatticeParameters(BeamTheory theory) {
  SimulationParameters p;
  p.bonds.beamTheory = theory;
  p.specimen.width = 0.04;
  p.specimen.height = 0.04;
  p.specimen.particleSize = 0.004;
  p.specimen.seed = 5;
  p.material.normalDamping = 0.0;
  p.material.tangentialDamping = 0.0;
  p.bonds.damping = 0.0;
  return p;
}

// Random velocities and spins from a seeded stream on top of a rigid motion: translation V and
// rotation Omega about the origin (v = V + Omega perp(x), omega = Omega), so that the lattice
// turns by about 0.2 rad during the run and the co-rotational frames of the bonds turn with it.
void launch(System& s, std::uint64_t seed, double randomSpeed) {
  Rng rng(seed);
  const Vec2 translation{3.0, -2.0};  // m/s
  const double spin = 200.0;          // rad/s
  const double size = 0.004;          // m, for the random spins
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    const Vec2 random{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    s.velocity[i] = translation + spin * perp(s.position[i]) + randomSpeed * random;
    s.angularVelocity[i] = spin + randomSpeed / size * rng.uniform(-1.0, 1.0);
  }
}

struct MomentumDrift {
  double linear = 0.0;   // largest |P(t) - P(0)| / sum m |v| [-]
  double angular = 0.0;  // largest |L(t) - L(0)| / sum (m |x cross v| + theta |omega|) [-]
};

MomentumDrift runFree(System& s) {
  double linearScale = 0.0, angularScale = 0.0;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    linearScale += s.mass[i] * length(s.velocity[i]);
    angularScale += s.mass[i] * std::abs(cross(s.position[i], s.velocity[i])) +
                    std::abs(s.angularVelocity[i]) / s.inverseInertia[i];
  }
  const Vec2 p0 = linearMomentum(s);
  const double l0 = angularMomentum(s);
  MomentumDrift drift;
  computeForces(s);
  for (int n = 0; n < kSteps; ++n) {
    step(s);
    drift.linear = std::max(drift.linear, length(linearMomentum(s) - p0) / linearScale);
    drift.angular = std::max(drift.angular, std::abs(angularMomentum(s) - l0) / angularScale);
  }
  return drift;
}

class MomentumConservation : public ::testing::TestWithParam<BeamTheory> {};

TEST_P(MomentumConservation, FreeBondedLatticeKeepsLinearAndAngularMomentum) {
  const SimulationParameters p = freeLatticeParameters(GetParam());
  System s = buildSystem(generateSpecimen(p.specimen), p);
  ASSERT_TRUE(s.bodies.empty());
  s.timeStep = stableTimeStep(s, p.run.timeStepSafety);
  launch(s, 11, 0.5);
  const MomentumDrift drift = runFree(s);
  EXPECT_LT(drift.linear, kTolerance);
  EXPECT_LT(drift.angular, kTolerance);
  EXPECT_EQ(s.bonds.brokenCount(), 0u) << "this variant keeps its bonds";
  std::printf("intact lattice: %u particles, %zu bonds, relative drift P %.2e, L %.2e\n", s.particleCount(),
              s.bonds.size(), drift.linear, drift.angular);
}

TEST_P(MomentumConservation, HoldsWhileBondsBreak) {
  // Small break strain and rotation: the random motion breaks bonds during the run, the
  // fragments meet through contacts.
  SimulationParameters p = freeLatticeParameters(GetParam());
  p.bonds.maxStrain = 3.0e-4;
  p.bonds.maxRotation = 3.0e-4;
  System s = buildSystem(generateSpecimen(p.specimen), p);
  s.timeStep = stableTimeStep(s, p.run.timeStepSafety);
  launch(s, 12, 0.5);
  const MomentumDrift drift = runFree(s);
  EXPECT_LT(drift.linear, kTolerance);
  EXPECT_LT(drift.angular, kTolerance);
  EXPECT_GT(s.bonds.brokenCount(), s.bonds.size() / 10) << "bonds must break during the run";
  ASSERT_FALSE(s.breaks.empty());
  EXPECT_GT(s.breaks.back().step, s.breaks.front().step + kSteps / 10) << "the breaks spread over the run";
  std::printf("breaking lattice: %zu of %zu bonds broke, relative drift P %.2e, L %.2e\n", s.bonds.brokenCount(),
              s.bonds.size(), drift.linear, drift.angular);
}

INSTANTIATE_TEST_SUITE_P(BeamTheories, MomentumConservation,
                         ::testing::Values(BeamTheory::EulerBernoulli, BeamTheory::Timoshenko),
                         [](const ::testing::TestParamInfo<BeamTheory>& info) {
                           return info.param == BeamTheory::Timoshenko ? "Timoshenko" : "EulerBernoulli";
                         });

}  // namespace
}  // namespace polycrack

// What a break releases (BondBreak::energy, force, chord; docs/emission.md): a bar pulled apart
// and a beam twisted apart, against the closed forms of their stored energy and the moment
// tensor of the released force (analysis/emission).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/sim/step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kSide = 0.01;       // a [m]
constexpr double kThickness = 0.1;   // d [m]
constexpr double kModulus = 30.0e9;  // E_b [Pa]
constexpr double kDensity = 2400.0;  // kg/m^3

void makeKinematic(System& s, std::uint32_t i, Vec2 velocity, double angularVelocity) {
  s.inverseMass[i] = 0.0;
  s.inverseInertia[i] = 0.0;
  s.velocity[i] = velocity;
  s.angularVelocity[i] = angularVelocity;
}

System twoSquares(BondModel model, Vec2 direction) {
  System s;
  s.thickness = kThickness;
  s.contactLaw = {0.0, kThickness, 0.0, 0.0, 0.0};  // contacts off: the bond alone
  s.bondLaw.model = model;
  s.bondLaw.maxStrain = 0.003;
  s.bondLaw.maxRotation = 0.003;
  s.bondLaw.damping = 0.0;
  addParticle(s, testing::rectangle({0.0, 0.0}, kSide, kSide), kDensity);
  addParticle(s, testing::rectangle(kSide * direction, kSide, kSide), kDensity);
  addBond(s, 0, 1, kSide, kModulus);  // Euler-Bernoulli (no shear flexibility)
  s.timeStep = 1.0e-5;
  return s;
}

// Steps until the bond breaks; returns the bond's force slot of the step before.
Vec2 stepToBreak(System& s) {
  computeForces(s);
  Vec2 before{};
  for (int n = 0; n < 100000 && s.breaks.empty(); ++n) {
    before = s.bonds.forceOnFirst[0];
    step(s);
  }
  return before;
}

// A bar along 30 degrees pulled apart: it releases 1/2 k (L - L0)^2 and the tension N e it
// carried; its moment tensor is the opening dipole N L e e^T (principal values N L and 0), tensile.
TEST(BreakSource, BarPulledApartReleasesItsStrainEnergyAsAnOpeningDipole) {
  const Vec2 e{std::cos(std::numbers::pi / 6.0), std::sin(std::numbers::pi / 6.0)};
  System s = twoSquares(BondModel::Bar, e);
  makeKinematic(s, 0, {}, 0.0);
  makeKinematic(s, 1, 1.0e-3 * e, 0.0);
  const Vec2 forceBefore = stepToBreak(s);
  ASSERT_EQ(s.breaks.size(), 1u);
  const BondBreak& k = s.breaks[0];
  const double stiffness = kModulus * kSide * kThickness / kSide;
  const double L = length(s.position[1] - s.position[0]);
  EXPECT_EQ(k.chord, s.position[1] - s.position[0]);
  EXPECT_NEAR(k.energy, 0.5 * stiffness * (L - kSide) * (L - kSide), 1e-12 * k.energy);
  EXPECT_EQ(k.force, forceBefore) << "the force of the last evaluation before the break";
  const double N = length(k.force);
  EXPECT_NEAR(dot(k.force, e), N, 1e-12 * N) << "a bar's force is axial, tension pulls the first particle along e";
  const MomentTensor2 m = breakMomentTensor(k.force, k.chord);
  double m1 = 0.0, m2 = 0.0;
  principalMoments(m, &m1, &m2);
  EXPECT_NEAR(m1, N * L, 1e-9 * N * L);
  EXPECT_NEAR(m2, 0.0, 1e-9 * N * L);
  EXPECT_NEAR(m.xx, N * L * e.x * e.x, 1e-9 * N * L);
  EXPECT_NEAR(m.xy, N * L * e.x * e.y, 1e-9 * N * L);
  EXPECT_NEAR(scalarMoment(m), N * L / std::sqrt(2.0), 1e-9 * N * L);
  EXPECT_NEAR(shearRatio(m), 0.0, 1e-9);
  EXPECT_EQ(sourceType(m), SourceType::Tensile);
}

// A beam whose second end turns at a fixed chord: it breaks at th_max and releases the bending
// energy 2 E I th^2 / L0 of an end rotation th (the other end clamped), and the shear pair
// f perp(e), f = 6 E I th / L0^2 (with the end moments, whose antisymmetric part the symmetric
// tensor drops): a double couple (principal values +- f L / 2), shear.
TEST(BreakSource, BeamTwistedApartReleasesItsBendingEnergyAsADoubleCouple) {
  System s = twoSquares(BondModel::Beam, {1.0, 0.0});
  makeKinematic(s, 0, {}, 0.0);
  makeKinematic(s, 1, {}, 0.1);  // 0.1 rad/s
  const Vec2 forceBefore = stepToBreak(s);
  ASSERT_EQ(s.breaks.size(), 1u);
  const BondBreak& k = s.breaks[0];
  const double secondMoment = kThickness * kSide * kSide * kSide / 12.0;
  const double theta = s.angle[1];
  EXPECT_GE(theta, s.bondLaw.maxRotation);
  EXPECT_NEAR(k.energy, 2.0 * kModulus * secondMoment * theta * theta / kSide, 1e-12 * k.energy);
  EXPECT_EQ(k.force, forceBefore);
  const double thetaBefore = theta - 0.1 * s.timeStep;  // the last evaluation's rotation
  const double f = 6.0 * kModulus * secondMoment * thetaBefore / (kSide * kSide);
  EXPECT_NEAR(std::abs(k.force.x), 0.0, 1e-9 * f);
  EXPECT_NEAR(std::abs(k.force.y), f, 1e-9 * f);
  const MomentTensor2 m = breakMomentTensor(k.force, k.chord);
  double m1 = 0.0, m2 = 0.0;
  principalMoments(m, &m1, &m2);
  EXPECT_NEAR(m1, 0.5 * f * kSide, 1e-9 * f * kSide);
  EXPECT_NEAR(m2, -0.5 * f * kSide, 1e-9 * f * kSide);
  EXPECT_NEAR(scalarMoment(m), 0.5 * f * kSide, 1e-9 * f * kSide);
  EXPECT_NEAR(shearRatio(m), 1.0, 1e-9);
  EXPECT_EQ(sourceType(m), SourceType::Shear);
}

}  // namespace
}  // namespace polycrack

// The Timoshenko beam element against its closed forms (docs/model.md section 3; CALFEM's beam2t,
// Przemieniecki 1968 section 5.6): a single bond between two particles, one end held, the
// other displaced or rotated by a small amount, the slot forces read after one force evaluation (computeForces).
// With b = E I / L, Phi = 12 E I / (kappa G A L^2):
//   transverse end stiffness (rotations held)   12 E I / (L^3 (1 + Phi))
//   end-rotation stiffness (positions held)     (4 + Phi) E I / ((1 + Phi) L)
//   the moment carried over to the far end      (2 - Phi) / (4 + Phi) of it
//   and the shear pair of the rotation           6 E I / ((1 + Phi) L^2) per radian
// Phi -> 0 is the Euler-Bernoulli element, bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/time_step.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kLength = 0.01;      // L [m]
constexpr double kThickness = 0.1;    // d [m]
constexpr double kModulus = 30.0e9;   // E_b [Pa]
constexpr double kDensity = 2400.0;   // kg/m^3
constexpr double kPoisson = 0.2;      // nu_b [-]
constexpr double kShearFactor = 5.0 / 6.0;  // kappa [-]

double shearFlexibility() {
  BondParameters p;
  p.beamTheory = BeamTheory::Timoshenko;
  p.poissonRatio = kPoisson;
  p.shearFactor = kShearFactor;
  return beamShearFlexibility(p);
}

// Two particles at (0, 0) and (L, 0) joined by one beam of shared edge h.
System twoParticleBeam(double h, double flexibility) {
  System s;
  s.thickness = kThickness;
  s.bondLaw.model = BondModel::Beam;
  s.bondLaw.maxStrain = 1.0;
  s.bondLaw.maxRotation = 1.0;
  s.bondLaw.damping = 0.0;
  addParticle(s, testing::rectangle({0.0, 0.0}, kLength, h), kDensity);
  addParticle(s, testing::rectangle({kLength, 0.0}, kLength, h), kDensity);
  addBond(s, 0, 1, h, kModulus, flexibility);
  return s;
}

struct Section {
  double EI = 0.0;   // [N m^2]
  double phi = 0.0;  // [-]
};

Section section(double h) {
  const double area = h * kThickness;
  const double secondMoment = kThickness * h * h * h / 12.0;
  const double shearModulus = kModulus / (2.0 * (1.0 + kPoisson));
  return {kModulus * secondMoment, 12.0 * kModulus * secondMoment / (kShearFactor * shearModulus * area * kLength * kLength)};
}

TEST(TimoshenkoBeam, ShearParameterIsTwelveEIOverKappaGAL2) {
  for (const double h : {0.2 * kLength, kLength, 2.0 * kLength}) {
    const System s = twoParticleBeam(h, shearFlexibility());
    const double expected = section(h).phi;
    EXPECT_NEAR(s.bonds.shearParameter[0], expected, 1e-14 * expected) << "h / L = " << h / kLength;
    // about 2.9 (h / L)^2 for nu 0.2 and kappa 5/6
    EXPECT_NEAR(s.bonds.shearParameter[0], 2.88 * (h / kLength) * (h / kLength), 1e-12);
  }
  EXPECT_EQ(twoParticleBeam(kLength, 0.0).bonds.shearParameter[0], 0.0);
}

TEST(TimoshenkoBeam, TransverseEndStiffnessIs12EIOverL3OnePlusPhi) {
  // The far end moved across the bond by v, both rotations held at zero: the chord turns by
  // psi = v / L, th_i = th_j = -psi, and the shear force on the far end is -12 E I v / (L^3 (1 + Phi)).
  const double v = 1.0e-7 * kLength;
  for (const double h : {0.2 * kLength, kLength, 2.0 * kLength}) {
    System s = twoParticleBeam(h, shearFlexibility());
    s.position[1].y += v;
    computeForces(s);
    ASSERT_EQ(s.bonds.broken[0], 0);
    const Section c = section(h);
    const double expected = 12.0 * c.EI / (kLength * kLength * kLength * (1.0 + c.phi));
    const Vec2 onSecond = -s.bonds.forceOnFirst[0];
    EXPECT_NEAR(-onSecond.y / v, expected, 1e-6 * expected) << "h / L = " << h / kLength;
    // and the reference frame's moment balance: tau_i + tau_j + L f = 0 (no net torque)
    const double netTorque = s.bonds.torqueFirst[0] + s.bonds.torqueSecond[0] +
                             cross(s.position[1] - s.position[0], onSecond);
    EXPECT_NEAR(netTorque, 0.0, 1e-15 * std::abs(s.bonds.torqueFirst[0]));
  }
}

TEST(TimoshenkoBeam, EndRotationStiffnessAndCarryOver) {
  const double phi = 1.0e-6;  // rad
  for (const double h : {0.2 * kLength, kLength, 2.0 * kLength}) {
    System s = twoParticleBeam(h, shearFlexibility());
    s.angle[1] = phi;
    computeForces(s);
    ASSERT_EQ(s.bonds.broken[0], 0);
    const Section c = section(h);
    const double rotational = (4.0 + c.phi) * c.EI / ((1.0 + c.phi) * kLength);
    EXPECT_NEAR(-s.bonds.torqueSecond[0] / phi, rotational, 1e-12 * rotational) << "h / L = " << h / kLength;
    EXPECT_NEAR(s.bonds.torqueFirst[0] / s.bonds.torqueSecond[0], (2.0 - c.phi) / (4.0 + c.phi), 1e-12);
    const double shear = 6.0 * c.EI / ((1.0 + c.phi) * kLength * kLength);
    EXPECT_NEAR(-s.bonds.forceOnFirst[0].y / phi, shear, 1e-12 * shear);  // +f perp(e) on the far end
  }
}

TEST(TimoshenkoBeam, PhiZeroIsEulerBernoulli) {
  // Closed forms of the Euler-Bernoulli element: 12 E I / L^3, 4 E I / L, carry-over 1/2.
  const double h = kLength;
  const Section c = section(h);
  System s = twoParticleBeam(h, 0.0);
  s.angle[1] = 1.0e-6;
  computeForces(s);
  ASSERT_EQ(s.bonds.broken[0], 0);
  EXPECT_NEAR(-s.bonds.torqueSecond[0] / 1.0e-6, 4.0 * c.EI / kLength, 1e-12 * c.EI / kLength);
  EXPECT_NEAR(s.bonds.torqueFirst[0] / s.bonds.torqueSecond[0], 0.5, 1e-12);
}

// A generated lattice in motion with the given shear flexibility (E / (kappa G)).
System movingLattice(double flexibility) {
  SimulationParameters p;
  p.specimen.width = p.specimen.height = 0.03;
  p.specimen.particleSize = 0.004;
  p.bonds.model = BondModel::None;
  const Specimen specimen = generateSpecimen(p.specimen);
  System s = buildSystem(specimen, p);
  s.bondLaw.model = BondModel::Beam;  // with the default break rule, which the motion stays below
  for (const BondSite& site : specimen.bonds) addBond(s, site.i, site.j, site.sharedEdgeLength, p.bonds.stiffness, flexibility);
  s.timeStep = 2.0e-8;
  Rng rng(3);
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    s.velocity[i] = {rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)};
    s.angularVelocity[i] = rng.uniform(-100.0, 100.0);
  }
  return s;
}

TEST(TimoshenkoBeam, VanishingPhiGivesTheEulerBernoulliRunBitForBit) {
  // Phi = 1e-18 (h / L0)^2 leaves 4 + Phi, 2 - Phi and 1 + Phi at 4, 2 and 1 in double precision:
  // the same run, to the last bit, as Phi = 0; Phi = 1e-9 (h / L0)^2 moves it by about 1e-9.
  System eulerBernoulli = movingLattice(0.0);
  System vanishing = movingLattice(1.0e-18);
  System small = movingLattice(1.0e-9);
  for (System* s : {&eulerBernoulli, &vanishing, &small}) {
    computeForces(*s);
    for (int n = 0; n < 2000; ++n) step(*s);
  }
  EXPECT_EQ(eulerBernoulli.bonds.brokenCount(), 0u);
  double smallDifference = 0.0, scale = 0.0;
  for (std::uint32_t i = 0; i < eulerBernoulli.particleCount(); ++i) {
    EXPECT_EQ(vanishing.position[i].x, eulerBernoulli.position[i].x);
    EXPECT_EQ(vanishing.position[i].y, eulerBernoulli.position[i].y);
    EXPECT_EQ(vanishing.angle[i], eulerBernoulli.angle[i]);
    smallDifference = std::max(smallDifference, length(small.position[i] - eulerBernoulli.position[i]));
    scale = std::max(scale, length(eulerBernoulli.position[i] - eulerBernoulli.initialPosition[i]));
  }
  EXPECT_LT(smallDifference, 1e-6 * scale);
}

}  // namespace
}  // namespace polycrack

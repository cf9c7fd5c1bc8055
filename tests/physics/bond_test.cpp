// Bars and beams against closed forms (docs/model.md section 3).
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/force/bond_forces.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/time_step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kSide = 0.01;        // a [m]
constexpr double kThickness = 0.1;    // d [m]
constexpr double kModulus = 30.0e9;   // E_b [Pa]
constexpr double kDensity = 2400.0;   // kg/m^3

// Particle i becomes kinematic: it keeps its prescribed velocity whatever the forces.
void makeKinematic(System& s, std::uint32_t i, Vec2 velocity) {
  s.inverseMass[i] = 0.0;
  s.inverseInertia[i] = 0.0;
  s.velocity[i] = velocity;
}

System emptySystem(BondModel model) {
  System s;
  s.thickness = kThickness;
  // Contacts off: these tests isolate the bond elements (squares that share an edge would
  // otherwise touch at their corners when the lattice bends).
  s.contactLaw = {0.0, kThickness, 0.0, 0.0, 0.0};
  s.bondLaw.model = model;
  s.bondLaw.maxStrain = 0.003;
  s.bondLaw.damping = 0.0;  // undamped: the closed forms below are for the elastic element
  return s;
}

TEST(Bar, ForceIsAxialStiffnessTimesElongationAndBreaksAtFirstStepPastMaxStrain) {
  System s = emptySystem(BondModel::Bar);
  addParticle(s, testing::rectangle({0.0, 0.0}, kSide, kSide), kDensity);
  addParticle(s, testing::rectangle({kSide, 0.0}, kSide, kSide), kDensity);
  addBond(s, 0, 1, kSide, kModulus);
  makeKinematic(s, 0, {});
  makeKinematic(s, 1, {1.0e-3, 0.0});  // pulled slowly: 1 mm/s
  s.timeStep = 1.0e-5;
  const double stiffness = kModulus * kSide * kThickness / kSide;  // E A / L0
  computeForces(s);
  double previousStrain = 0.0;
  bool broke = false;
  for (int n = 0; n < 10000 && !broke; ++n) {
    step(s);
    const double elongation = length(s.position[1] - s.position[0]) - kSide;
    const double strain = elongation / kSide;
    if (s.bonds.broken[0]) {
      broke = true;
      EXPECT_GT(strain, s.bondLaw.maxStrain);
      EXPECT_LE(previousStrain, s.bondLaw.maxStrain) << "must break at the first step past max_strain";
      ASSERT_EQ(s.breaks.size(), 1u);
      EXPECT_EQ(s.breaks[0].step, s.stepCount);
      EXPECT_EQ(s.force[1].x, 0.0) << "a broken bar carries no force";
    } else {
      EXPECT_NEAR(s.force[1].x, -stiffness * elongation, 0.005 * stiffness * elongation + 1e-9);
    }
    previousStrain = strain;
  }
  EXPECT_TRUE(broke);
}

// nx x ny regular lattice of squares with bonds between edge neighbours; shearFlexibility
// E / (kappa G) of Timoshenko beams (0: Euler-Bernoulli).
System squareLattice(int nx, int ny, BondModel model, double shearFlexibility = 0.0) {
  System s = emptySystem(model);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) addParticle(s, testing::rectangle({x * kSide, y * kSide}, kSide, kSide), kDensity);
  }
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const auto id = static_cast<std::uint32_t>(y * nx + x);
      if (x + 1 < nx) addBond(s, id, id + 1, kSide, kModulus, shearFlexibility);
      if (y + 1 < ny) addBond(s, id, id + static_cast<std::uint32_t>(nx), kSide, kModulus, shearFlexibility);
    }
  }
  return s;
}

TEST(BarLattice, UniaxialTensionGivesClosedFormModulus) {
  // Square lattice of bars, side a: a row carries sigma a d = k_b * strain * a with
  // k_b = E_b a d / a, so E_eff = E_b exactly (the vertical bars are unloaded, no lateral
  // contraction). Left column fixed, right column pulled to strain 1e-4 by a slow ramp (80
  // periods of the lowest mode), then held; within 2 %.
  const int nx = 8, ny = 5;
  System s = squareLattice(nx, ny, BondModel::Bar);
  s.bondLaw.damping = 2.0e4;  // 1/s, settles the axial ringing
  s.timeStep = stableTimeStep(s, 0.2);
  const double width = (nx - 1) * kSide;  // centroid to centroid
  const double targetStrain = 1.0e-4;
  const double rampTime = 2.0e-3;          // s
  const double pullSpeed = targetStrain * width / rampTime;
  for (int y = 0; y < ny; ++y) {
    makeKinematic(s, static_cast<std::uint32_t>(y * nx), {});
    makeKinematic(s, static_cast<std::uint32_t>(y * nx + nx - 1), {pullSpeed, 0.0});
  }
  computeForces(s);
  while (s.time < rampTime) step(s);
  for (int y = 0; y < ny; ++y) s.velocity[static_cast<std::size_t>(y * nx + nx - 1)] = {};
  while (s.time < 2.0 * rampTime) step(s);
  double pull = 0.0;  // force the lattice exerts on the right column, -x
  for (int y = 0; y < ny; ++y) pull -= s.force[static_cast<std::size_t>(y * nx + nx - 1)].x;
  const double strain = (s.position[nx - 1].x - s.position[0].x - width) / width;
  const double stress = pull / (ny * kSide * kThickness);
  EXPECT_NEAR(strain, targetStrain, 1e-3 * targetStrain);
  EXPECT_NEAR(stress / strain, kModulus, 0.02 * kModulus);
}

struct TipResponse {
  double deflection = 0.0;  // downwards [m]
  double rotation = 0.0;    // clockwise [rad]
};

// A row of n bonded squares (beams), the first clamped (kinematic, no rotation), a tip load P
// [N] on the last, ramped over 40 periods of the first bending mode (quasi-static); the tip's
// deflection and rotation averaged over 4 more periods.
TipResponse loadedCantilever(int n, double shearFlexibility, double P) {
  System s = squareLattice(n, 1, BondModel::Beam, shearFlexibility);
  s.bondLaw.maxRotation = 1.0;   // rad: no breaking in this test
  s.bondLaw.maxStrain = 1.0;
  s.timeStep = stableTimeStep(s, 0.2);
  makeKinematic(s, 0, {});
  const double L = (n - 1) * kSide;
  const double EI = kModulus * kThickness * std::pow(kSide, 3) / 12.0;
  const double lineMass = kDensity * kSide * kThickness;
  const double period = 2.0 * M_PI / (1.875 * 1.875 * std::sqrt(EI / (lineMass * std::pow(L, 4))));
  computeForces(s);
  const double ramp = 40.0 * period;
  while (s.time < ramp) {
    s.externalForce[n - 1] = {0.0, -P * s.time / ramp};
    step(s);
  }
  s.externalForce[n - 1] = {0.0, -P};
  TipResponse tip;
  int samples = 0;
  while (s.time < ramp + 4.0 * period) {
    step(s);
    tip.deflection -= s.position[n - 1].y - s.initialPosition[n - 1].y;
    tip.rotation -= s.angle[n - 1];
    ++samples;
  }
  tip.deflection /= samples;
  tip.rotation /= samples;
  return tip;
}

TEST(Beam, CantileverDeflectsAsBeamTheory) {
  // Euler-Bernoulli gives w = P L^3 / (3 E I) at the tip and the tip rotation P L^2 / (2 E I),
  // with L = (n - 1) a and E I = E_b d a^3 / 12. The frame elements are exact for nodal loads,
  // so the chain must match within 5 %.
  const int n = 10;
  const double L = (n - 1) * kSide;
  const double EI = kModulus * kThickness * std::pow(kSide, 3) / 12.0;
  const double P = 1.0e-3 * 3.0 * EI / (L * L);  // tip deflection 1e-3 L: geometrically linear
  const TipResponse tip = loadedCantilever(n, 0.0, P);
  const double expected = P * L * L * L / (3.0 * EI);
  EXPECT_NEAR(tip.deflection, expected, 0.05 * expected);
  const double expectedRotation = P * L * L / (2.0 * EI);
  EXPECT_NEAR(tip.rotation, expectedRotation, 0.05 * expectedRotation);
}

TEST(Beam, DeepTimoshenkoCantileverAddsTheShearDeflection) {
  // A deep cantilever (3 squares, L = 2 a = 2 h) of Timoshenko beams: the tip deflects by
  // P L^3 / (3 E I) + P L / (kappa G A) (Timoshenko 1921), the shear term 18 % of the bending
  // term here (3 E I / (kappa G A L^2) = Phi_a / 16 with Phi_a = 2.88 of one element), while the
  // tip's cross-section turns by the bending part P L^2 / (2 E I) only. The Timoshenko elements
  // are exact for nodal loads: within 2 %. The Euler-Bernoulli chain misses the shear term.
  const int n = 3;
  const double L = (n - 1) * kSide;
  const double nu = 0.2, kappa = 5.0 / 6.0;
  const double EI = kModulus * kThickness * std::pow(kSide, 3) / 12.0;
  const double kappaGA = kappa * kModulus / (2.0 * (1.0 + nu)) * kSide * kThickness;
  const double P = 1.0e-3 * 3.0 * EI / (L * L);
  const TipResponse tip = loadedCantilever(n, 2.0 * (1.0 + nu) / kappa, P);
  const double bending = P * L * L * L / (3.0 * EI), shear = P * L / kappaGA;
  EXPECT_NEAR(shear / bending, 0.18, 1e-12);
  EXPECT_NEAR(tip.deflection, bending + shear, 0.02 * (bending + shear));
  const double expectedRotation = P * L * L / (2.0 * EI);
  EXPECT_NEAR(tip.rotation, expectedRotation, 0.02 * expectedRotation);
  const TipResponse rigid = loadedCantilever(n, 0.0, P);
  EXPECT_NEAR(rigid.deflection, bending, 0.02 * bending);
}

}  // namespace
}  // namespace polycrack

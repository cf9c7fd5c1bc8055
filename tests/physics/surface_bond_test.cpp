// The beam with the bond failure surface (force/surface_bond.hpp) in the System, one bond between
// two squares driven through prescribed end positions and rotations (evaluateBond, as the step's
// sweep runs it), against the law's closed forms (docs/model.md section 3, "The bond failure
// surface"): in pure tension the force softens as (1 - d) k_a (L - L0) with
// d = 1 - exp(-(lambda - 1) / m) / lambda, lambda = E eps / f_t, and the work to the break per face
// area is G_F; under compression and shear the bond holds to the Mohr-Coulomb limit of its less
// compressed fibre; a softening bond breaks, and counts as broken for the crack analysis, exactly
// when bondCountsAsBroken.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/force/bond_forces.hpp"
#include "polycrack/sim/time_step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kSide = 0.01;        // a = h = L0 [m]
constexpr double kThickness = 0.1;    // d [m]
constexpr double kModulus = 30.0e9;   // E_b [Pa]
constexpr double kDensity = 2400.0;   // [kg/m^3]
constexpr double kArea = kSide * kThickness;  // A = h d [m^2]

BondFailureParameters surfaceParameters() {
  BondFailureParameters p;  // f_t 3 MPa, s 8.1 MPa, mu 0.2, sigma_c 150 MPa, G_F 100 N/m, alpha 0.24
  return p;
}

// Two squares side by side, one Euler-Bernoulli beam (Phi = 0) with the surface between them;
// no contact, no damping, no velocity (the closed forms are the elastic element's).
System twoParticles(const BondFailureParameters& surface = surfaceParameters()) {
  System s;
  s.thickness = kThickness;
  s.contactLaw = {0.0, kThickness, 0.0, 0.0, 0.0};
  s.bondLaw.model = BondModel::Beam;
  s.bondLaw.damping = 0.0;
  s.bondLaw.failure = BondFailure::Surface;
  s.bondLaw.surface = bondFailureConstants(surface);
  addParticle(s, testing::rectangle({0.0, 0.0}, kSide, kSide), kDensity);
  addParticle(s, testing::rectangle({kSide, 0.0}, kSide, kSide), kDensity);
  addBond(s, 0, 1, kSide, kModulus);
  return s;
}

// Places the second particle at x = L0 (1 + strain) on the chord's line and turns both by theta
// [rad] (end rotations th_i = th_j = theta against the unturned chord), then evaluates the bond.
bool evaluateAt(System& s, double strain, double theta = 0.0) {
  s.position[0] = {0.5 * kSide, 0.5 * kSide};
  s.position[1] = {0.5 * kSide + kSide * (1.0 + strain), 0.5 * kSide};
  s.angle[0] = s.angle[1] = theta;
  return evaluateBond<SurfaceBond>(s, 0);
}

BondFailureState stateOf(const System& s) { return {s.bonds.lawState[0], s.bonds.lawState[1]}; }

TEST(SurfaceBond, IsTheKindOfBeamsWithTheSurfaceAndStartsIntactInsideIt) {
  const System s = twoParticles();
  EXPECT_EQ(bondKindOf(s.bondLaw), BondKind::SurfaceBeam);
  ASSERT_EQ(s.bonds.lawState.size(), 2u);
  EXPECT_EQ(s.bonds.lawState[0], 0.0) << "d";
  EXPECT_EQ(s.bonds.lawState[1], 1.0) << "lambda_max";
  ASSERT_EQ(s.bonds.lawConstants.size(), SurfaceBond::kConstantColumns);
  EXPECT_EQ(s.bonds.lawConstants[0], kModulus);
  System paper = s;
  paper.bondLaw.failure = BondFailure::Paper;
  EXPECT_EQ(bondKindOf(paper.bondLaw), BondKind::TimoshenkoBeam) << "the paper's rule stays the default kind";
}

// Pure tension, strain raised in 20,000 steps of eps_0 / 100 until the bond breaks: every force
// on the closed form, the break at the first strain past eps_0 (1 + m ln(1 / r_b)), and the work
// W = sum of F d(elongation) per face area equal to G_F within 2 % (the closed form of the work to
// the break is G_F (1 - r_b m / (1/2 + m)), 0.990 G_F here).
TEST(SurfaceBond, TensionSoftensAlongTheClosedFormAndDissipatesTheFractureEnergy) {
  System s = twoParticles();
  const BondFailureParameters p = surfaceParameters();
  const double peakStrain = p.tensileStrength / kModulus;                           // eps_0
  const double characteristicLength = 2.0 * kModulus * p.fractureEnergy / (p.tensileStrength * p.tensileStrength);
  const double ductility = 0.5 * (characteristicLength / kSide - 1.0);              // m
  ASSERT_GT(ductility, 1.0) << "L0 well below l_ch: a softening bond, strengths unreduced";
  const double breakStrain = peakStrain * (1.0 + ductility * std::log(1.0 / p.brokenResidual));
  const double axialStiffness = kModulus * kArea / kSide;                           // k_a = E A / L0
  const double increment = peakStrain / 100.0;
  double work = 0.0, previousForce = 0.0, previousStrain = 0.0;
  bool broke = false;
  for (int n = 1; n <= 1000000 && !broke; ++n) {
    const double strain = n * increment;
    broke = evaluateAt(s, strain);
    EXPECT_EQ(broke, bondCountsAsBroken(stateOf(s), s.bondLaw.surface)) << "the flag is the law's criterion";
    const double loadingRatio = kModulus * strain / p.tensileStrength;
    if (broke) {
      EXPECT_GE(strain, breakStrain * (1.0 - 1e-9));
      EXPECT_LT(previousStrain, breakStrain * (1.0 + 1e-9)) << "breaks at the first strain past the criterion";
      EXPECT_TRUE(s.bonds.broken[0] && s.bonds.justBroken[0]);
      EXPECT_EQ(s.bonds.forceOnFirst[0].x, 0.0) << "a broken bond carries nothing";
      // what the break releases: the secant energy (1 - d) 1/2 k_a (L - L0)^2
      const double damage = softeningDamage(loadingRatio, ductility);
      const double elongation = strain * kSide;
      EXPECT_NEAR(s.bonds.breakEnergy[0], (1.0 - damage) * 0.5 * axialStiffness * elongation * elongation,
                  1e-9 * 0.5 * axialStiffness * elongation * elongation);
      break;
    }
    const double damage = loadingRatio > 1.0 ? 1.0 - std::exp(-(loadingRatio - 1.0) / ductility) / loadingRatio : 0.0;
    const double expected = (1.0 - damage) * axialStiffness * strain * kSide;
    const double force = s.bonds.forceOnFirst[0].x;  // on the first particle, towards the second
    ASSERT_NEAR(force, expected, 1e-9 * axialStiffness * peakStrain * kSide) << "strain " << strain;
    EXPECT_EQ(s.bonds.forceOnFirst[0].y, 0.0);
    EXPECT_NEAR(stateOf(s).damage, damage, 1e-9);
    work += 0.5 * (force + previousForce) * increment * kSide;
    previousForce = force;
    previousStrain = strain;
  }
  ASSERT_TRUE(broke);
  work += 0.5 * previousForce * increment * kSide;  // the last interval, to the break (force 0)
  const double expectedWork = p.fractureEnergy * (1.0 - p.brokenResidual * ductility / (0.5 + ductility));
  EXPECT_NEAR(work / kArea, p.fractureEnergy, 0.02 * p.fractureEnergy) << "W / A against G_F";
  EXPECT_NEAR(work / kArea, expectedWork, 0.002 * p.fractureEnergy) << "W / A against the truncated closed form";
  recordBreaks(s);
  ASSERT_EQ(s.breaks.size(), 1u) << "one break record for the crack analysis";
  EXPECT_EQ(s.breaks[0].bond, 0u);
  EXPECT_EQ(s.bonds.brokenCount(), 1u);
}

// Unloading after softening follows the secant (force (1 - d) k_a (L - L0) with d frozen) and
// reloading to the history's strain does not damage further.
TEST(SurfaceBond, UnloadsAndReloadsOnTheSecant) {
  System s = twoParticles();
  const double peakStrain = surfaceParameters().tensileStrength / kModulus;
  for (int n = 1; n <= 400; ++n) ASSERT_FALSE(evaluateAt(s, n * peakStrain / 100.0));
  const BondFailureState softened = stateOf(s);
  ASSERT_GT(softened.damage, 0.0);
  const double axialStiffness = kModulus * kArea / kSide;
  for (double fraction : {0.5, 0.0, -0.5, 0.75, 1.0}) {
    ASSERT_FALSE(evaluateAt(s, fraction * 4.0 * peakStrain));
    EXPECT_EQ(stateOf(s).damage, softened.damage) << fraction;
    EXPECT_EQ(stateOf(s).maxLoadingRatio, softened.maxLoadingRatio) << fraction;
    const double strain = fraction * 4.0 * peakStrain;
    EXPECT_NEAR(s.bonds.forceOnFirst[0].x, (1.0 - softened.damage) * axialStiffness * strain * kSide,
                1e-9 * axialStiffness * peakStrain * kSide)
        << fraction;
  }
}

// Compression eps_N < 0 with the shear of equal end rotations theta (th_i = th_j): for Phi = 0,
// h = L0, the face's strains are eps_T = h^2 2 theta / (2 alpha L0^2) = theta / alpha and
// eps_B = (h / (2 L0)) 6 theta = 3 theta, and with both fibres in compression the less compressed
// one, eps_N + 3 theta, governs Mohr-Coulomb: alpha E eps_T - mu E |eps_N + 3 theta| = s at
//   theta* = (s / E - mu eps_N) / (1 + 3 mu).
// The bond is intact and undamaged at 0.999 theta*, and beyond its surface at 1.001 theta* with
// the closed form's ratio; theta* rises with the compression (the paper's rule has no pressure).
TEST(SurfaceBond, CompressionAndShearHoldToTheMohrCoulombLimit) {
  const BondFailureParameters p = surfaceParameters();
  const double mu = p.frictionSlope;
  double previousLimit = 0.0;
  for (double normal : {-1.5e-3, -2.5e-3}) {
    SCOPED_TRACE("eps_N = " + std::to_string(normal));
    const double limit = (p.shearStrength / kModulus - mu * normal) / (1.0 + 3.0 * mu);
    ASSERT_LT(normal + 3.0 * limit, 0.0) << "both fibres in compression";
    ASSERT_LT(kModulus * (3.0 * limit - normal), p.compressiveStrength) << "below the cap";
    EXPECT_GT(limit, previousLimit) << "the shear limit rises with the compression";
    previousLimit = limit;

    System below = twoParticles();
    ASSERT_FALSE(evaluateAt(below, normal, 0.999 * limit));
    EXPECT_EQ(stateOf(below).damage, 0.0);
    EXPECT_EQ(stateOf(below).maxLoadingRatio, 1.0);
    // the undamaged element: its shear pair and end moments are those of the paper's beam
    System paper = below;
    paper.bondLaw.failure = BondFailure::Paper;
    paper.bondLaw.maxStrain = paper.bondLaw.maxRotation = 1.0;
    ASSERT_FALSE(evaluateBond<TimoshenkoBond>(paper, 0));
    EXPECT_EQ(below.bonds.forceOnFirst[0].x, paper.bonds.forceOnFirst[0].x);
    EXPECT_EQ(below.bonds.forceOnFirst[0].y, paper.bonds.forceOnFirst[0].y);
    EXPECT_EQ(below.bonds.torqueFirst[0], paper.bonds.torqueFirst[0]);

    System beyond = twoParticles();
    const double theta = 1.001 * limit;
    ASSERT_FALSE(evaluateAt(beyond, normal, theta));
    const double ratio = (p.stiffnessRatio * kModulus * theta / p.stiffnessRatio -
                          mu * kModulus * std::abs(normal + 3.0 * theta)) / p.shearStrength;
    EXPECT_NEAR(stateOf(beyond).maxLoadingRatio, ratio, 1e-9);
    EXPECT_GT(ratio, 1.0);
    EXPECT_GT(stateOf(beyond).damage, 0.0);
  }
}

// Tension, bending and shear together (end rotations growing with the strain): at every step
// the bond is flagged broken exactly when its state counts as broken (bondCountsAsBroken), it
// breaks once, and its break record is what the crack analysis reads (analysis/cracks takes the
// records and the broken flags).
TEST(SurfaceBond, ASofteningBondIsBrokenExactlyWhenItCountsAsBroken) {
  System s = twoParticles();
  const double peakStrain = surfaceParameters().tensileStrength / kModulus;
  BondFailureState before{};
  bool broke = false;
  int steps = 0;
  for (int n = 1; n <= 200000 && !broke; ++n, ++steps) {
    const double strain = n * peakStrain / 50.0;
    broke = evaluateAt(s, strain, 0.2 * strain);
    const BondFailureState after = stateOf(s);
    EXPECT_EQ(broke, bondCountsAsBroken(after, s.bondLaw.surface)) << "step " << n;
    EXPECT_EQ(s.bonds.broken[0] != 0, broke);
    EXPECT_GE(after.damage, before.damage) << "d never decreases";
    EXPECT_FALSE(bondCountsAsBroken(before, s.bondLaw.surface)) << "an intact bond carried more than r_b";
    before = after;
  }
  ASSERT_TRUE(broke);
  EXPECT_GT(steps, 100) << "it softened before it broke";
  recordBreaks(s);
  ASSERT_EQ(s.breaks.size(), 1u);
  EXPECT_DOUBLE_EQ(s.breaks[0].strain, s.bonds.strain[0]);
}

// The time-step bound takes the undamaged element: the rows of the surface kind are the paper's
// beam's, so softening never raises the stable step above the bound.
TEST(SurfaceBond, TimeStepBoundIsTheUndamagedBeams) {
  System surface = twoParticles();
  System paper = surface;
  paper.bondLaw.failure = BondFailure::Paper;
  paper.bonds.lawState.clear();
  paper.bonds.lawConstants.clear();
  EXPECT_EQ(stableTimeStep(surface, 0.5), stableTimeStep(paper, 0.5));
}

}  // namespace
}  // namespace polycrack

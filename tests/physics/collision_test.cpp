// Two-particle collisions: conservation laws and restitution against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/sim/step.hpp"
#include "polycrack/model/system.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

using testing::angularMomentum;
using testing::linearMomentum;
using testing::rectangle;
using testing::regularPolygon;

constexpr double kDensity = 2400.0;   // kg/m^3
constexpr double kThickness = 0.1;    // m
constexpr double kSide = 0.01;        // m
constexpr double kStiffness = 1.0e9;  // Pa

// Two equal squares of side a, face to face with a gap, approaching at +-v along x.
System headOnSquares(double gammaN, double v) {
  System s;
  s.thickness = kThickness;
  s.contactLaw = {kStiffness, kThickness, gammaN, 0.0, 0.0};
  addParticle(s, rectangle({-0.51 * kSide, 0.0}, kSide, kSide), kDensity);
  addParticle(s, rectangle({0.51 * kSide, 0.0}, kSide, kSide), kDensity);
  s.velocity[0] = {v, 0.0};
  s.velocity[1] = {-v, 0.0};
  return s;
}

// Face-on contact of aligned squares: A = a * delta exactly, so the law is a linear spring
// k_eff = k d a / l (l = 2 r, r = a / sqrt(pi)) between masses m_red = m / 2: no linearisation
// is needed. omega_0 = sqrt(k_eff / m_red).
double contactFrequency(const System& s) {
  const double l = 2.0 * s.equivalentRadius[0];
  const double kEff = kStiffness * kThickness * kSide / l;
  return std::sqrt(kEff / (0.5 * s.mass[0]));
}

// Runs until the squares have separated again (relative velocity outward and no contact).
void collide(System& s) {
  computeForces(s);
  for (int n = 0; n < 1000000; ++n) {
    step(s);
    const bool separating = s.velocity[1].x - s.velocity[0].x > 0.0;
    if (separating && s.workspace().contacts.activeCount == 0 && s.stepCount > 10) return;
  }
  FAIL() << "no separation";
}

TEST(Collision, ElasticEnergyErrorShrinksAsTimeStepSquared) {
  // Without damping the contact is conservative; Verlet's energy error after the collision is
  // O((omega_0 dt)^2). Assert |dE/E| <= 0.2 (omega_0 dt)^2 for three time steps; the bound
  // shrinks fourfold each halving.
  for (const double stepsPerRadian : {5.0, 10.0, 20.0}) {
    System s = headOnSquares(0.0, 0.5);
    const double omega = contactFrequency(s);
    s.timeStep = 1.0 / (omega * stepsPerRadian);
    const double before = kineticEnergy(s);
    collide(s);
    const double relativeError = std::abs(kineticEnergy(s) - before) / before;
    const double bound = 0.2 * std::pow(omega * s.timeStep, 2);
    EXPECT_LE(relativeError, bound) << "omega dt = " << omega * s.timeStep;
  }
}

TEST(Collision, RestitutionMatchesDampedOscillator) {
  // Linear damped oscillator m_red x'' + m_red gamma_n x' + k_eff x = 0 (the contact law with
  // F_n unclipped), zeta = gamma_n / (2 omega_0): the contact ends at x = 0 after half a damped
  // period, with restitution e = exp(-zeta pi / sqrt(1 - zeta^2)). Within 2 %.
  for (const double zeta : {0.05, 0.2, 0.5}) {
    System probe = headOnSquares(0.0, 0.5);
    const double omega = contactFrequency(probe);
    System s = headOnSquares(2.0 * zeta * omega, 0.5);
    s.timeStep = 1.0 / (omega * 50.0);
    collide(s);
    const double e = (s.velocity[1].x - s.velocity[0].x) / 1.0;
    const double expected = std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(e, expected, 0.02 * expected) << "zeta = " << zeta;
  }
}

TEST(Collision, ObliqueSpinningCollisionConservesMomentum) {
  // Hexagon and pentagon, off-centre impact, spin, damping and friction: the pair forces are
  // equal and opposite at one point, so linear and angular momentum are conserved by every kick
  // and drift of Verlet to round-off (relative 1e-12 of the momentum scale).
  System s;
  s.thickness = kThickness;
  s.contactLaw = {kStiffness, kThickness, 2.0e4, 5.0e4, 0.5};
  addParticle(s, regularPolygon(6, kSide, {-0.011, 0.003}, 0.2), kDensity);
  addParticle(s, regularPolygon(5, kSide, {0.011, -0.002}, 0.9), kDensity);
  s.velocity[0] = {1.0, 0.2};
  s.velocity[1] = {-0.8, 0.1};
  s.angularVelocity[0] = 50.0;
  s.angularVelocity[1] = -30.0;
  s.timeStep = 2.0e-7;
  const Vec2 p0 = linearMomentum(s);
  const double l0 = angularMomentum(s);
  const double pScale = s.mass[0] * 1.0;
  const double lScale = std::abs(l0) + s.mass[0] * 1.0 * 0.01;
  const double before = kineticEnergy(s);
  computeForces(s);
  std::size_t contactSteps = 0;
  for (int n = 0; n < 20000; ++n) {
    step(s);
    contactSteps += s.workspace().contacts.activeCount;
  }
  ASSERT_GT(contactSteps, 10u) << "the particles must actually collide";
  EXPECT_NEAR(linearMomentum(s).x, p0.x, 1e-12 * pScale);
  EXPECT_NEAR(linearMomentum(s).y, p0.y, 1e-12 * pScale);
  EXPECT_NEAR(angularMomentum(s), l0, 1e-12 * lScale);
  // Energy bounds from the conservation laws alone: damping and friction only dissipate (Verlet's
  // energy error at omega_0 dt of about 0.01 is orders below the dissipation), so the kinetic
  // energy after the impact is below the energy before it; and it cannot fall below the energy of
  // the centre of mass, |P|^2 / (2 M), which the conserved momentum keeps (here 0.0552 J before,
  // 0.0080 J after, 0.0026 J the centre of mass's).
  const double after = kineticEnergy(s);
  const double centreOfMass = 0.5 * lengthSquared(p0) / (s.mass[0] + s.mass[1]);
  EXPECT_LT(after, before);
  EXPECT_GE(after, centreOfMass);
}

}  // namespace
}  // namespace polycrack

// The tangential spring of the platen contacts (force/contact_law.hpp shearSpringForce,
// Cundall & Strack 1979) against its closed forms: while it sticks, xi = sum v_t dt and
// F_t = -k_s d xi - m gamma_t v_t; once |F_t| would pass mu |F_n| the force stays on the Coulomb
// limit and xi is reset to match it; reversing the motion unloads it elastically; the history
// keeps its length when the normal turns. And the time step that accounts for the spring.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/force/contact_law.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/sim/time_step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kStiffness = 1.0e9;       // k [Pa]
constexpr double kThickness = 0.1;         // d [m]
constexpr double kShearStiffness = 1.0e9;  // k_s [Pa]: k_s d = 1e8 N/m
constexpr double kMass = 0.01;             // m_red [kg]
constexpr double kGammaT = 50.0;           // [1/s]
constexpr double kLength = 0.002;          // l [m]
constexpr double kNormalForce = 1000.0;    // [N]
constexpr double kFriction = 0.5;          // mu: cap 500 N
constexpr double kTimeStep = 1.0e-6;       // [s]
constexpr double kSpeed = 1.0e-3;          // tangential speed [m/s]

ContactLaw law() { return {kStiffness, kThickness, 0.0, kGammaT, kFriction}; }
double area() { return kNormalForce * kLength / (kStiffness * kThickness); }  // F_n = k d A / l

Vec2 stepSpring(ShearSpring* spring, Vec2 normal, Vec2 velocity, double friction = kFriction) {
  return shearSpringForce(law(), kShearStiffness, area(), normal, kLength, kMass, velocity, friction, kTimeStep, spring);
}

TEST(ShearSpring, SticksWithTheSpringForceOfTheAccumulatedDisplacement) {
  ShearSpring spring;
  Vec2 f{};
  const int steps = 100;
  for (int n = 0; n < steps; ++n) f = stepSpring(&spring, {0.0, 1.0}, {kSpeed, 0.0});
  const double xi = steps * kTimeStep * kSpeed;  // 1e-7 m
  EXPECT_NEAR(spring.elongation.x, xi, 1e-12 * xi);
  EXPECT_EQ(spring.elongation.y, 0.0);
  const double expected = -(kShearStiffness * kThickness * xi + kMass * kGammaT * kSpeed);  // -10.0005 N
  EXPECT_NEAR(f.x, expected, 1e-12 * std::abs(expected));
  EXPECT_NEAR(f.y, kNormalForce, 1e-12 * kNormalForce);
}

TEST(ShearSpring, SlidesOnTheCoulombLimitAndUnloadsElastically) {
  ShearSpring spring;
  Vec2 f{};
  // The spring reaches mu F_n = 500 N at xi = 5e-6 m, after 5000 steps: go to 6000.
  for (int n = 0; n < 6000; ++n) f = stepSpring(&spring, {0.0, 1.0}, {kSpeed, 0.0});
  const double cap = kFriction * kNormalForce;
  EXPECT_NEAR(f.x, -cap, 1e-12 * cap);
  const double viscous = kMass * kGammaT * kSpeed;
  EXPECT_NEAR(spring.elongation.x, (cap - viscous) / (kShearStiffness * kThickness), 1e-12 * 5e-6);
  // Reverse: the spring unloads from the limit, F_t = -k_s d xi - m gamma_t v_t inside the cone.
  const double xiBefore = spring.elongation.x;
  f = stepSpring(&spring, {0.0, 1.0}, {-kSpeed, 0.0});
  const double xiAfter = xiBefore - kTimeStep * kSpeed;
  EXPECT_NEAR(spring.elongation.x, xiAfter, 1e-12 * xiAfter);
  const double unloaded = -kShearStiffness * kThickness * xiAfter + viscous;
  EXPECT_NEAR(f.x, unloaded, 1e-12 * cap);
  EXPECT_LT(std::abs(f.x), cap);
}

TEST(ShearSpring, NoFrictionNoTangentialForce) {
  ShearSpring spring;
  Vec2 f{};
  for (int n = 0; n < 10; ++n) f = stepSpring(&spring, {0.0, 1.0}, {kSpeed, 0.0}, 0.0);
  EXPECT_EQ(f.x, 0.0);
  EXPECT_NEAR(f.y, kNormalForce, 1e-12 * kNormalForce);
}

TEST(ShearSpring, HistoryTurnsWithTheNormalAndKeepsItsLength) {
  ShearSpring spring{{2.0e-7, 0.0}};
  const double theta = 0.1;  // rad
  const Vec2 normal{std::sin(theta), std::cos(theta)};
  const Vec2 f = stepSpring(&spring, normal, {0.0, 0.0});
  EXPECT_NEAR(dot(spring.elongation, normal), 0.0, 1e-15 * 2.0e-7);
  EXPECT_NEAR(length(spring.elongation), 2.0e-7, 1e-12 * 2.0e-7);
  EXPECT_GT(spring.elongation.x, 0.0);  // turned, not flipped
  EXPECT_NEAR(dot(f, perp(normal)), -kShearStiffness * kThickness * dot(spring.elongation, perp(normal)), 1e-9);
}

TEST(ShearSpring, TimeStepCountsTheSpringOnTheFreeBody) {
  // One square of side a, no bonds, no normal stiffness: only the platens' tangential springs
  // k_s d set the bound (sim/time_step.hpp), one on each of its four free edges, at the edge's
  // midpoint. In the coordinates (x, y, s = rho phi), rho^2 = a^2 / 6, an edge's spring has the
  // direction (t, (a / 2) / rho): the x row holds the springs of the two edges along x, 2 k_s d
  // (their couplings to s cancel); the s row 4 k_s d (a / 2)^2 / rho^2 = 6 k_s d, the largest:
  // dt = c 2 / sqrt(6 k_s d / m).
  System s;
  s.thickness = kThickness;
  s.contactLaw = {0.0, kThickness, 0.0, 0.0, kFriction};
  addParticle(s, testing::rectangle({0.0, 0.0}, 0.01, 0.01), 2400.0);
  Body w = testing::wall(testing::rectangle({0.0, -0.05}, 1.0, 0.1), kFriction);
  w.shearStiffness = kShearStiffness;
  s.bodies.push_back(w);
  const double m = 2400.0 * 1e-4 * kThickness;
  const double expected = 0.5 * 2.0 / std::sqrt(6.0 * kShearStiffness * kThickness / m);
  EXPECT_NEAR(stableTimeStep(s, 0.5), expected, 1e-9 * expected);
  s.bodies[0].shearStiffness = 0.0;
  EXPECT_TRUE(std::isinf(stableTimeStep(s, 0.5)));  // nothing else is stiff
}

}  // namespace
}  // namespace polycrack

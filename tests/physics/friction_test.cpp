// A square on a tilted fixed platen: the viscous, Coulomb-capped tangential law of Kohring et al.
// (docs/model.md section 4) has no static friction, so
//   tan(alpha) < mu: the square creeps at the terminal speed v = g sin(alpha) / gamma_t
//                    (m gamma_t v = m g sin(alpha), m_red = m against a platen);
//   tan(alpha) > mu: once m gamma_t v exceeds mu m g cos(alpha) it slides with the Coulomb
//                    acceleration a = g (sin(alpha) - mu cos(alpha)).
// With the platen's tangential spring (Body::shearStiffness, Cundall-Strack) the square sticks
// below the friction angle (no creep), and slides with the same Coulomb acceleration above it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "polycrack/sim/step.hpp"
#include "polycrack/sim/time_step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kGravity = 9.81;      // m/s^2
constexpr double kSide = 0.01;         // m
constexpr double kGammaT = 100.0;      // 1/s

struct Slope {
  System system;
  Vec2 downhill;  // unit vector along the slope, downwards
};

// The slope frame (x' along the slope, y' normal to it) maps to the world by a rotation of
// -alpha, so that gravity (0, -g) has the downhill component g sin(alpha).
Slope makeSlope(double alphaRad, double mu, double shearStiffness = 0.0) {
  const Rotation toWorld = Rotation::fromAngle(-alphaRad);
  const auto map = [&](const ConvexPolygon& local) {
    ConvexPolygon p;
    for (int i = 0; i < local.count; ++i) p.push(toWorld.apply(local[i]));
    return p;
  };
  Slope slope;
  System& s = slope.system;
  s.thickness = 0.1;
  const double k = 1.0e8;
  // Normal damping near critical (zeta = 0.5) for the face-on contact k_eff = k d a / (2 r).
  const double m = 2400.0 * kSide * kSide * s.thickness;
  const double kEff = k * s.thickness * kSide / (2.0 * kSide / std::sqrt(M_PI));
  const double gammaN = 2.0 * 0.5 * std::sqrt(kEff / m);
  s.contactLaw = {k, s.thickness, gammaN, kGammaT, mu};
  s.gravity = {0.0, -kGravity};
  // Start at the static overlap depth delta = m g cos(alpha) / k_eff.
  const double depth = m * kGravity * std::cos(alphaRad) / kEff;
  addParticle(s, map(testing::rectangle({0.0, kSide / 2 - depth}, kSide, kSide)), 2400.0);
  s.bodies.push_back(testing::wall(map(testing::rectangle({0.0, -0.05}, 2.0, 0.1)), mu));
  s.bodies.back().shearStiffness = shearStiffness;
  s.timeStep = stableTimeStep(s, 0.2);
  slope.downhill = toWorld.apply({1.0, 0.0});
  return slope;
}

double downhillSpeedAfter(Slope& slope, double seconds) {
  System& s = slope.system;
  computeForces(s);
  const auto steps = static_cast<std::int64_t>(seconds / s.timeStep);
  for (std::int64_t n = 0; n < steps; ++n) step(s);
  return dot(s.velocity[0], slope.downhill);
}

TEST(Friction, CreepsAtViscousTerminalSpeedBelowFrictionAngle) {
  const double alpha = 10.0 * M_PI / 180.0;  // tan = 0.18 < mu = 0.5
  Slope slope = makeSlope(alpha, 0.5);
  // Ten relaxation times 1/gamma_t: the transient is exp(-10) of the terminal speed.
  const double v = downhillSpeedAfter(slope, 10.0 / kGammaT);
  const double expected = kGravity * std::sin(alpha) / kGammaT;
  EXPECT_NEAR(v, expected, 0.02 * expected);
}

// Downhill acceleration between 0.05 s and 0.1 s of sliding [m/s^2], and the speed at 0.05 s.
double slidingAcceleration(Slope& slope, double* speedAtStart) {
  const double v1 = downhillSpeedAfter(slope, 0.05);
  const double t1 = slope.system.time;
  const double v2 = downhillSpeedAfter(slope, 0.05);
  const double t2 = slope.system.time;
  *speedAtStart = v1;
  return (v2 - v1) / (t2 - t1);
}

TEST(Friction, SlidesWithCoulombAccelerationAboveFrictionAngle) {
  const double alpha = 30.0 * M_PI / 180.0;  // tan = 0.58 > mu = 0.2
  const double mu = 0.2;
  Slope slope = makeSlope(alpha, mu);
  double v1 = 0.0;
  const double acceleration = slidingAcceleration(slope, &v1);
  const double expected = kGravity * (std::sin(alpha) - mu * std::cos(alpha));
  EXPECT_NEAR(acceleration, expected, 0.02 * expected);
  // Coulomb regime reached: the speed is far above the creep speed mu g cos(alpha) / gamma_t.
  EXPECT_GT(v1, 2.0 * mu * kGravity * std::cos(alpha) / kGammaT);
}

constexpr double kShearStiffness = 1.0e8;  // k_s [Pa], as the normal k: k_s d = 1e7 N/m

TEST(Friction, TangentialSpringSticksBelowFrictionAngle) {
  const double alpha = 10.0 * M_PI / 180.0;  // tan = 0.18 < mu = 0.5
  Slope slope = makeSlope(alpha, 0.5, kShearStiffness);
  const System& s = slope.system;
  const Vec2 start = s.position[0];
  const double creep = kGravity * std::sin(alpha) / kGammaT;  // the viscous law's speed, 0.017 m/s
  // The square rests on the spring, whose force m g sin(alpha) needs only xi = 4e-9 m; it keeps
  // rocking about its force point (a mode the single-point contact law does not damp) with an
  // amplitude of about 1e-7 m. Over 0.1 s the viscous law creeps 1.7 mm: here the square stays
  // within 1 um of its start, and its mean speed over the second half is below 1e-3 of the creep.
  double farthest = 0.0;
  for (int window = 0; window < 10; ++window) {
    (void)downhillSpeedAfter(slope, 0.01);
    farthest = std::max(farthest, std::abs(dot(s.position[0] - start, slope.downhill)));
  }
  EXPECT_LT(farthest, 1e-6);
  const Vec2 half = s.position[0];
  const double t0 = s.time;
  (void)downhillSpeedAfter(slope, 0.05);
  const double meanSpeed = dot(s.position[0] - half, slope.downhill) / (s.time - t0);
  EXPECT_LT(std::abs(meanSpeed), 1e-3 * creep);
}

TEST(Friction, TangentialSpringSlidesWithCoulombAccelerationAboveFrictionAngle) {
  const double alpha = 30.0 * M_PI / 180.0;  // tan = 0.58 > mu = 0.2
  const double mu = 0.2;
  Slope slope = makeSlope(alpha, mu, kShearStiffness);
  double v1 = 0.0;
  const double acceleration = slidingAcceleration(slope, &v1);
  const double expected = kGravity * (std::sin(alpha) - mu * std::cos(alpha));
  EXPECT_NEAR(acceleration, expected, 0.02 * expected);
}

}  // namespace
}  // namespace polycrack

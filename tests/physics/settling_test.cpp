// A few hundred polygons settle under gravity in a container of fixed rigid walls (frictionless
// side walls, a frictional floor). Vertical balance: floor reaction = weight - d(P_y)/dt, so once
// the pile has come to rest the floor carries the whole weight. Within 1 %, averaged over 0.1 s
// (individual steps ring by about 1 %).
// Note: the viscous tangential law has no static friction, so the pile never freezes completely:
// it keeps compacting by slow creep. "At rest" is asserted as a kinetic energy below 1e-3 of the
// peak and a vertical momentum below 1 % of the free-fall scale M sqrt(2 g h).
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/sim/step.hpp"
#include "polycrack/sim/time_step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

TEST(Settling, FloorReactionEqualsWeightAtRest) {
  constexpr int kColumns = 15, kRows = 20;
  constexpr double kSpacing = 0.012;   // m
  constexpr double kRadius = 0.005;    // m
  constexpr double kGravity = 9.81;    // m/s^2
  const double width = kColumns * kSpacing;
  System s;
  s.thickness = 0.1;
  s.gravity = {0.0, -kGravity};
  // Soft contacts (k = 1e7 Pa) keep the step large; strong damping brings the pile to rest.
  s.contactLaw = {1.0e7, s.thickness, 3000.0, 3000.0, 0.5};
  Rng rng(42);
  for (int row = 0; row < kRows; ++row) {
    for (int col = 0; col < kColumns; ++col) {
      const Vec2 c{(col + 0.5) * kSpacing, (row + 0.5) * kSpacing * 1.02};
      const int vertices = 5 + static_cast<int>(rng.uniform(0.0, 4.0));
      addParticle(s, testing::randomConvexPolygon(rng, vertices, kRadius, c), 2400.0);
    }
  }
  const double floorFriction = 0.5;
  s.bodies.push_back(testing::wall(testing::rectangle({width / 2, -0.05}, width + 0.2, 0.1), floorFriction));
  s.bodies.push_back(testing::wall(testing::rectangle({-0.05, 0.2}, 0.1, 0.6), 0.0));
  s.bodies.push_back(testing::wall(testing::rectangle({width + 0.05, 0.2}, 0.1, 0.6), 0.0));
  s.timeStep = stableTimeStep(s, 0.3);
  double weight = 0.0;
  for (double m : s.mass) weight += m * kGravity;

  double totalMass = 0.0;
  for (double m : s.mass) totalMass += m;
  const double height = kRows * kSpacing;
  computeForces(s);
  double peakKinetic = 0.0;
  const double settleTime = 0.6;  // s
  while (s.time < settleTime) {
    step(s);
    peakKinetic = std::max(peakKinetic, kineticEnergy(s));
  }
  double sum = 0.0;
  int samples = 0;
  while (s.time < settleTime + 0.1) {
    step(s);
    sum += s.bodies[0].reaction.y;
    ++samples;
  }
  const double floorLoad = -sum / samples;  // the particles push the floor down
  EXPECT_LT(kineticEnergy(s), 1e-3 * peakKinetic) << "the pile must have come to rest";
  EXPECT_LT(std::abs(testing::linearMomentum(s).y), 0.01 * totalMass * std::sqrt(2.0 * kGravity * height));
  EXPECT_NEAR(floorLoad, weight, 0.01 * weight);
  // The pile has settled onto the floor: every particle is below its starting height.
  double top = 0.0;
  for (const Vec2& x : s.position) top = std::max(top, x.y);
  EXPECT_LT(top, kRows * kSpacing * 1.02);
}

}  // namespace
}  // namespace polycrack

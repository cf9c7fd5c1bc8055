// The per-bond strength factor s_k of the break rule (force/bar_bond, force/frame_bond; docs/model.md section 10):
// a bar breaks past s_k eps_max, a beam at (eps / (s_k eps_max))^2 + |th| / (s_k th_max) >= 1.
#include <gtest/gtest.h>

#include "polycrack/force/bond_forces.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/sim/step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kSide = 0.01;  // a [m]

// Two squares side by side with one bond; the second moved by `strain` x a along x and turned by
// `rotation` [rad], then the bond evaluated once. Returns whether it broke.
bool breaksAt(BondModel model, double strengthFactor, double strain, double rotation) {
  System s;
  s.thickness = 0.1;
  s.bondLaw.model = model;
  s.bondLaw.maxStrain = 0.003;
  s.bondLaw.maxRotation = 0.004;
  s.bondLaw.damping = 0.0;
  addParticle(s, testing::rectangle({0.0, 0.0}, kSide, kSide), 2400.0);
  addParticle(s, testing::rectangle({kSide, 0.0}, kSide, kSide), 2400.0);
  addBond(s, 0, 1, kSide, 30e9, model == BondModel::Beam ? 2.4 : 0.0);
  s.bonds.strengthFactor[0] = strengthFactor;
  s.position[1].x += strain * kSide;
  s.angle[1] = rotation;
  computeForces(s);
  return s.bonds.broken[0] != 0;
}

TEST(forceBondStrength, BarBreaksPastItsOwnStrain) {
  // s = 0.25: eps_k = 7.5e-4; 1e-6 relative either side of it.
  EXPECT_FALSE(breaksAt(BondModel::Bar, 0.25, 7.5e-4 * (1 - 1e-6), 0.0));
  EXPECT_TRUE(breaksAt(BondModel::Bar, 0.25, 7.5e-4 * (1 + 1e-6), 0.0));
  EXPECT_FALSE(breaksAt(BondModel::Bar, 1.8, 0.003 * 1.8 * (1 - 1e-6), 0.0));
  EXPECT_TRUE(breaksAt(BondModel::Bar, 1.8, 0.003 * 1.8 * (1 + 1e-6), 0.0));
}

TEST(forceBondStrength, BeamBreakRuleScalesBothTerms) {
  // Rotation alone: |th| >= s th_max (s = 0.5: 2e-3 rad).
  EXPECT_FALSE(breaksAt(BondModel::Beam, 0.5, 0.0, 2e-3 * (1 - 1e-6)));
  EXPECT_TRUE(breaksAt(BondModel::Beam, 0.5, 0.0, 2e-3 * (1 + 1e-6)));
  // Strain and rotation: (eps / (s eps_max))^2 + th / (s th_max) = 0.5^2 + 0.75 = 1 at
  // eps = 0.5 s eps_max, th = 0.75 s th_max; 1e-4 relative either side.
  const double s = 0.5, eps = 0.5 * s * 0.003, th = 0.75 * s * 0.004;
  EXPECT_FALSE(breaksAt(BondModel::Beam, s, eps * (1 - 1e-4), th * (1 - 1e-4)));
  EXPECT_TRUE(breaksAt(BondModel::Beam, s, eps * (1 + 1e-4), th * (1 + 1e-4)));
}

}  // namespace
}  // namespace polycrack

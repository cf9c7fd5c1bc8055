// A free bonded 3D specimen (generateSpecimen3D, 216 cells) with random velocities and spins,
// advanced by the 3D rigid-body step (integrate/rigid_rotation: Verlet and NO_SQUISH) under the 3D
// bonds' forces (force3d/bond_laws3d): the linear and angular momentum hold to 1e-10 relative over
// 10^4 steps, intact and while bonds break (issue 36 section 1's test).
//
// Why they hold: the drift keeps x x m v and each body's world angular momentum exactly, and a
// kick changes the total angular momentum by h sum (x_i x F_i + tau_i), which is zero for every
// bond (one force pair at one point, opposite couples); the total momentum changes by h sum F_i = 0.
// What is left is rounding, growing like a random walk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "polycrack/core/rng.hpp"
#include "polycrack/force3d/stiffness_rows3d.hpp"
#include "support/bonded_specimen3d.hpp"

namespace polycrack {
namespace {

using testing::BondedSpecimen3D;

struct Momenta {
  Vec3 linear, angular;
  double linearScale = 0.0, angularScale = 0.0;  // sums of the magnitudes of the terms
};

Momenta momenta(const BondedSpecimen3D& b) {
  Momenta m;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const Vec3 p = b.mass[k] * b.velocity[k];
    const Vec3 orbital = cross(b.position[k], p);
    const Vec3 spin = worldAngularMomentum(b.orientation[k], b.rotationMomentum[k]);
    m.linear += p;
    m.angular += orbital + spin;
    m.linearScale += length(p);
    m.angularScale += length(orbital) + length(spin);
  }
  return m;
}

// The bonds' forces and torques on every body; a bond that reaches the break rule breaks for good
// (in bond order) and carries nothing from then on. Returns the bonds broken now.
int evaluateBonds(BondedSpecimen3D* b, double strainLimit, double rotationLimit) {
  for (std::size_t k = 0; k < b->size(); ++k) b->force[k] = b->torque[k] = {};
  int broken = 0;
  for (std::size_t k = 0; k < b->bonds.size(); ++k) {
    if (b->broken[k]) continue;
    const std::size_t i = b->first[k], j = b->second[k];
    BondForces3D f;
    BondDeformation3D g;
    evaluateBond3D(b->bonds[k], 0.0, b->end(i), b->end(j), &f, &g);
    if (bondReachesBreakRule3D(g, strainLimit, rotationLimit, rotationLimit)) {
      b->broken[k] = 1;
      ++broken;
      continue;
    }
    b->force[i] -= f.forceOnJ;
    b->force[j] += f.forceOnJ;
    b->torque[i] += f.torqueOnI;
    b->torque[j] += f.torqueOnJ;
  }
  return broken;
}

struct RunResult {
  double linearDrift = 0.0, angularDrift = 0.0;  // relative to the scales at the start
  std::size_t broken = 0, bonds = 0;
  double energyChange = 0.0;  // relative, intact runs
};

RunResult run(BondLaw3DKind kind, double strainLimit, double rotationLimit) {
  const Specimen3D s = generateSpecimen3D(testing::boxSpecimen3D(0.03, 0.03, 0.03, 0.005, 4));
  BondMaterial3D material;
  material.modulus = 30e9;
  material.shearRatio = 0.25;
  material.poissonRatio = 0.2;
  BondedSpecimen3D b = testing::bondedSpecimen3D(s, 2400.0, kind, material);
  // random velocities (0.1 m/s) and spins (20 rad/s), about the specimen's centre
  Rng rng(17);
  for (std::size_t k = 0; k < b.size(); ++k) {
    b.velocity[k] = 0.1 * Vec3{rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5};
    const Vec3 omega = 20.0 * Vec3{rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5};
    const Vec3 body = rotateInverse(b.orientation[k], omega);
    const Vec3 s = b.inversePrincipalInertia[k];
    b.rotationMomentum[k] = rotationMomentumOf(b.orientation[k], {body.x / s.x, body.y / s.y, body.z / s.z});
  }
  // dt a quarter of the 3D bound's limit
  const RigidInertia3D inertia{b.position.data(), b.orientation.data(), b.inverseMass.data(),
                               b.inversePrincipalInertia.data()};
  FrequencyRows3D rows(b.size());
  for (std::size_t k = 0; k < b.bonds.size(); ++k)
    addBondRows3D(b.bonds[k], 0.0, b.first[k], b.second[k], inertia, &rows);
  const double dt = 0.25 * stabilityLimit3D(frequencyBounds3D(rows));

  auto energy = [&]() {
    double e = 0.0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      e += 0.5 * b.mass[k] * lengthSquared(b.velocity[k]) +
           rotationalKineticEnergy(b.orientation[k], b.rotationMomentum[k], b.inversePrincipalInertia[k]);
    }
    return e;
  };
  const double energy0 = energy();
  const Momenta start = momenta(b);
  evaluateBonds(&b, strainLimit, rotationLimit);
  RunResult out;
  const RigidBodyArrays arrays = b.arrays();
  for (int step = 0; step < 10000; ++step) {
    rigidHalfKickAndDrift(arrays, 0, b.size(), dt, {});
    evaluateBonds(&b, strainLimit, rotationLimit);
    rigidHalfKick(arrays, 0, b.size(), dt, {});
  }
  const Momenta end = momenta(b);
  out.linearDrift = length(end.linear - start.linear) / start.linearScale;
  out.angularDrift = length(end.angular - start.angular) / start.angularScale;
  for (std::uint8_t x : b.broken) out.broken += x;
  out.bonds = b.bonds.size();
  out.energyChange = (energy() - energy0) / energy0;
  std::printf(
      "%s, %zu cells, %zu bonds, dt %.3g s: %zu broken; momentum drift %.2g, angular %.2g (relative); "
      "kinetic energy %+.3f of the start\n",
      std::string(bondLaw3DKindName(kind)).c_str(), b.size(), out.bonds, dt, out.broken, out.linearDrift,
      out.angularDrift, out.energyChange);
  return out;
}

TEST(Momentum3D, FreeBondedSpecimenIntact) {
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    const RunResult r = run(kind, 1.0, 1.0);
    EXPECT_EQ(r.broken, 0u);
    EXPECT_LT(r.linearDrift, 1e-10);
    EXPECT_LT(r.angularDrift, 1e-10);
  }
}

// Limits low enough that the random motion breaks a part of the bonds during the run.
TEST(Momentum3D, FreeBondedSpecimenWhileBondsBreak) {
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    const RunResult r = run(kind, 1e-5, 1e-4);
    EXPECT_GT(r.broken, r.bonds / 20);
    EXPECT_LT(r.broken, r.bonds);
    EXPECT_LT(r.linearDrift, 1e-10);
    EXPECT_LT(r.angularDrift, 1e-10);
  }
}

}  // namespace
}  // namespace polycrack

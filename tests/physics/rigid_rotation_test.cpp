// The rigid-body step in 3D (integrate/rigid_rotation: velocity Verlet for the centroid, NO_SQUISH
// for the orientation) against closed forms: the torque-free asymmetric body keeps its energy
// (bounded error, O(dt^2)) and its world angular momentum (to rounding); the symmetric top
// precesses as Euler's equations solve; a rotation about a principal axis is exact; the steps
// retrace under p -> -p, v -> -v; a constant torque on a sphere and a constant force give the
// closed forms; the quaternion's norm without renormalisation; a range split changes no bit.
#include "polycrack/integrate/rigid_rotation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>
#include <vector>

#include "polycrack/core/quaternion.hpp"

namespace polycrack {
namespace {

// One rigid body and its arrays of length one.
struct OneBody {
  Vec3 position, velocity;
  Quaternion orientation, momentum;
  Vec3 force, torque;
  double inverseMass = 1.0;
  Vec3 inverseInertia{1.0, 1.0, 1.0};

  OneBody(Vec3 principalInertia, Quaternion q, Vec3 bodyOmega) {
    inverseInertia = {1.0 / principalInertia.x, 1.0 / principalInertia.y, 1.0 / principalInertia.z};
    orientation = q;
    momentum = rotationMomentumOf(q, {principalInertia.x * bodyOmega.x, principalInertia.y * bodyOmega.y,
                                      principalInertia.z * bodyOmega.z});
  }
  RigidBodyArrays arrays() {
    return {&position, &velocity, &orientation, &momentum, &force, &torque, &inverseMass, &inverseInertia};
  }
  double rotationalEnergy() const { return rotationalKineticEnergy(orientation, momentum, inverseInertia); }
  Vec3 angularMomentum() const { return worldAngularMomentum(orientation, momentum); }
  Vec3 bodyOmega() const {
    const Vec3 l = bodyAngularMomentum(orientation, momentum);
    return {l.x * inverseInertia.x, l.y * inverseInertia.y, l.z * inverseInertia.z};
  }
};

// One velocity-Verlet step: half kick and drift, the forces at the new state, half kick.
void step(OneBody* b, double dt, const std::function<void(OneBody*)>& forces = {}) {
  const RigidBodyArrays a = b->arrays();
  rigidHalfKickAndDrift(a, 0, 1, dt, {});
  if (forces) forces(b);
  rigidHalfKick(a, 0, 1, dt, {});
}

// The angle of the rotation that takes b to a [rad] (2 asin |(b* a)_vec|; either sign of q).
double rotationAngleBetween(const Quaternion& a, const Quaternion& b) {
  return 2.0 * std::asin(std::min(1.0, length((conjugate(b) * a).vector())));
}

const Quaternion kTurned = quaternionFromAxisAngle(normalized(Vec3{0.3, -0.5, 0.8}), 1.1);

struct FreeRotorErrors {
  double energyFirstHalf = 0.0, energySecondHalf = 0.0;  // max |E - E0| / E0 over each half
  double momentum = 0.0;                                 // max |L - L0| / |L0|
};

FreeRotorErrors runAsymmetric(double dt, long steps) {
  OneBody b({1.0, 2.0, 3.0}, kTurned, {0.8, -0.6, 1.1});
  const double e0 = b.rotationalEnergy();
  const Vec3 l0 = b.angularMomentum();
  FreeRotorErrors err;
  for (long n = 1; n <= steps; ++n) {
    step(&b, dt);
    const double de = std::abs(b.rotationalEnergy() - e0) / e0;
    (n <= steps / 2 ? err.energyFirstHalf : err.energySecondHalf) =
        std::max(n <= steps / 2 ? err.energyFirstHalf : err.energySecondHalf, de);
    err.momentum = std::max(err.momentum, length(b.angularMomentum() - l0) / length(l0));
  }
  return err;
}

// I = (1, 2, 3) kg m^2, omega_b = (0.8, -0.6, 1.1) rad/s (no principal axis, |omega| about 1.5
// rad/s, the motion a tumbling about axis 3), 10^5 steps of dt = 0.01 s (T = 1000 s, about 200
// turns), then dt/2 over the same time.
TEST(RigidRotation, TorqueFreeAsymmetricBodyKeepsEnergyAndAngularMomentum) {
  const FreeRotorErrors coarse = runAsymmetric(0.01, 100000);
  const FreeRotorErrors fine = runAsymmetric(0.005, 200000);
  std::printf(
      "energy error dt=0.01: first half %.3e, second half %.3e; dt=0.005: %.3e, %.3e; |dL|/|L| %.3e, %.3e\n",
      coarse.energyFirstHalf, coarse.energySecondHalf, fine.energyFirstHalf, fine.energySecondHalf,
      coarse.momentum, fine.momentum);
  // Bounded, not growing: the method is the exact flow of a modified Hamiltonian H + O(dt^2)
  // (backward error analysis; Hairer, Lubich and Wanner, "Geometric Numerical Integration",
  // ch. IX), so the energy error oscillates and its maximum over the second half is that of
  // the first (at most 1.5 times it, for the oscillation's sampling).
  EXPECT_LE(coarse.energySecondHalf, 1.5 * coarse.energyFirstHalf);
  EXPECT_LE(fine.energySecondHalf, 1.5 * fine.energyFirstHalf);
  // Its size: the modified Hamiltonian differs by (omega dt)^2 of H at most (omega dt = 0.015).
  const double omegaDt = 1.5 * 0.01;
  EXPECT_LE(coarse.energyFirstHalf, omegaDt * omegaDt);
  // Second order: halving dt divides the error by 4 (3.6 to 4.4).
  const double ratio = std::max(coarse.energyFirstHalf, coarse.energySecondHalf) /
                       std::max(fine.energyFirstHalf, fine.energySecondHalf);
  EXPECT_GT(ratio, 3.6);
  EXPECT_LT(ratio, 4.4);
  // The world angular momentum is kept by every sub-rotation exactly (see rigid_rotation.hpp),
  // so only rounding is left: 1e-16 per step at most, 2e-11 over 2 10^5 steps (a random walk
  // stays far below).
  EXPECT_LE(coarse.momentum, 1e-11);
  EXPECT_LE(fine.momentum, 2e-11);
}

// The symmetric top I_1 = I_2 = 1, I_3 = 2 kg m^2 (Landau and Lifshitz, Mechanics, sections 33 and
// 36): omega_b,perp turns about the symmetry axis at Omega = (I_3 - I_1) / I_1 omega_3, and the
// orientation is q(t) = rot(L/|L|, |L| t / I_1) q0 rot(e_3, -Omega t) (the symmetry axis precesses
// about L at |L| / I_1, and the body turns about it at -Omega relative to that).
double symmetricTopError(double dt, long steps, double* omegaErrorOut) {
  const double i1 = 1.0, i3 = 2.0, w3 = 1.2, wPerp = 0.5;
  OneBody b({i1, i1, i3}, kTurned, {wPerp, 0.0, w3});
  const Vec3 l = b.angularMomentum();
  const double omegaBody = (i3 - i1) / i1 * w3, precession = length(l) / i1;
  double maxAngle = 0.0, maxOmega = 0.0;
  for (long n = 1; n <= steps; ++n) {
    step(&b, dt);
    const double t = n * dt;
    const Vec3 w = b.bodyOmega();
    maxOmega = std::max(
        maxOmega, length(w - Vec3{wPerp * std::cos(omegaBody * t), wPerp * std::sin(omegaBody * t), w3}));
    const Quaternion exact = quaternionFromAxisAngle(normalized(l), precession * t) * kTurned *
                             quaternionFromAxisAngle({0, 0, 1}, -omegaBody * t);
    maxAngle = std::max(maxAngle, rotationAngleBetween(b.orientation, exact));
  }
  *omegaErrorOut = maxOmega;
  return maxAngle;
}

TEST(RigidRotation, SymmetricTopPrecessesAsTheClosedForm) {
  // 10^4 steps of dt = 0.01 s (T = 100 s: about 20 precessions at |L|/I_1 = 2.45 rad/s).
  double omegaCoarse = 0.0, omegaFine = 0.0;
  const double coarse = symmetricTopError(0.01, 10000, &omegaCoarse);
  const double fine = symmetricTopError(0.005, 20000, &omegaFine);
  std::printf(
      "symmetric top: orientation error %.3e rad (dt=0.01), %.3e rad (dt=0.005); body omega error %.3e, %.3e "
      "rad/s\n",
      coarse, fine, omegaCoarse, omegaFine);
  // The tolerance: the scheme is the exact flow of H + dt^2 H_2 with |H_2| of order omega^2 H / 12
  // (the double brackets of the Strang splitting), so each frequency is off by a relative
  // (omega dt)^2 / 12 at most and the phase by (omega dt)^2 omega T / 12; with omega the largest
  // frequency, |L| / I_1 = 2.45 rad/s: (2.45 dt)^2 2.45 T / 12 = 0.012 rad (measured 1.3e-3), and
  // for omega_b, whose error is the phase's times |omega_b,perp| = 0.5 rad/s, half of it.
  const double w = 2.45, t = 100.0;
  const double phaseBound = (w * 0.01) * (w * 0.01) * w * t / 12.0;
  EXPECT_LE(coarse, phaseBound);
  EXPECT_LE(omegaCoarse, 0.5 * phaseBound);
  // Second order: halving dt divides the error by 4.
  EXPECT_GT(coarse / fine, 3.6);
  EXPECT_LT(coarse / fine, 4.4);
}

// omega along a principal axis: the rotors about the other two axes turn by zeta = 0 (the body
// momentum has no component there), the one about the axis by omega dt exactly, so q(t) =
// q0 rot(e_k, omega t) to rounding. The rounding of |p| and |q| random-walks the rotors' zeta by
// about 20 operations times eps sqrt(n) at step n (eps = 2^-52), so the phase by about
// 20 eps omega dt N^{3/2} over N steps (8.9e-12 rad for N = 10^4 steps of omega dt = 2e-3; measured 1e-14 for
// I = 1 and 2, 1.8e-12 for I = 3, whose inverse is inexact). Two steps: dt = 1e-3 s (zeta = 5e-4, the Taylor
// branch of cosAndSin) and dt = 0.05 s (zeta = 0.025 and 0.05, the library's sin and cos).
TEST(RigidRotation, RotationAboutAPrincipalAxisIsExact) {
  const double omega = 2.0;
  for (const auto& [dt, steps] : {std::pair{1e-3, 10000L}, std::pair{0.05, 400L}}) {
    const double tolerance = 20.0 * 0x1.0p-52 * omega * dt * std::pow(static_cast<double>(steps), 1.5);
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 e;
      (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = 1.0;
      OneBody b({1.0, 2.0, 3.0}, kTurned, omega * e);
      double maxAngle = 0.0;
      for (long n = 1; n <= steps; ++n) {
        step(&b, dt);
        maxAngle = std::max(maxAngle, rotationAngleBetween(b.orientation, kTurned * quaternionFromAxisAngle(
                                                                                        e, omega * n * dt)));
      }
      std::printf("principal axis %d, dt %g s: orientation error %.3e rad after %g rad (tolerance %.1e)\n",
                  axis + 1, dt, maxAngle, omega * dt * steps, tolerance);
      EXPECT_LE(maxAngle, tolerance);
      EXPECT_LE(length(b.bodyOmega() - omega * e), 1e-12 * omega);
    }
  }
}

// The rotors' cos and sin: within an ulp of the library's on both sides of the Taylor branch's
// bound 2^-7 (and equal to them beyond it).
TEST(RigidRotation, CosAndSinMatchTheLibrary) {
  for (int k = -20000; k <= 20000; ++k) {
    const double zeta = k * (0x1.0p-7 / 10000.0) + 1e-9;  // up to twice the bound
    double c = 0.0, s = 0.0;
    cosAndSin(zeta, &c, &s);
    ASSERT_LE(std::abs(c - std::cos(zeta)), 0x1.0p-52 * std::abs(std::cos(zeta))) << zeta;
    ASSERT_LE(std::abs(s - std::sin(zeta)), 0x1.0p-52 * std::abs(std::sin(zeta))) << zeta;
  }
}

// A heavy asymmetric body on a spring: F = -k x, and the potential U = -kappa (e . z) of a
// body-fixed unit vector e (a top in a field), torque tau = kappa e x z. 2000 steps forward, the
// velocity and the momentum turned, 2000 back: the start again, to 1e-12 (rounding, about
// 1e-16 per step, the motion's sensitivity over 2 s of order 10).
TEST(RigidRotation, StepsRetraceUnderMomentumReversal) {
  OneBody b({1.0, 2.0, 3.0}, kTurned, {0.8, -0.6, 1.1});
  b.inverseMass = 0.5;
  b.position = {0.1, -0.2, 0.3};
  b.velocity = {0.5, 0.2, -0.1};
  const Vec3 eBody = normalized(Vec3{0.3, -0.2, 0.9});
  const auto forces = [&](OneBody* s) {
    s->force = -3.0 * s->position;
    s->torque = 2.0 * cross(rotate(s->orientation, eBody), Vec3{0, 0, 1});
  };
  forces(&b);
  const OneBody start = b;
  const double dt = 1e-3;
  for (int n = 0; n < 2000; ++n) step(&b, dt, forces);
  EXPECT_GT(length(b.position - start.position), 0.1);  // it went somewhere
  b.velocity = -b.velocity;
  b.momentum = -b.momentum;
  for (int n = 0; n < 2000; ++n) step(&b, dt, forces);
  const double dx = length(b.position - start.position), dv = length(b.velocity + start.velocity);
  const double dq = rotationAngleBetween(b.orientation, start.orientation);
  const double dp = norm(b.momentum + start.momentum);
  std::printf("reversal: |dx| %.3e m, |dv| %.3e m/s, dq %.3e rad, |dp| %.3e\n", dx, dv, dq, dp);
  EXPECT_LE(dx, 1e-12);
  EXPECT_LE(dv, 1e-12);
  EXPECT_LE(dq, 1e-12);
  EXPECT_LE(dp, 1e-12);
}

// A sphere (I_1 = I_2 = I_3 = 0.4 kg m^2) from rest under a constant world torque: L = T t, so
// omega = T t / I, exactly but for rounding (each kick adds dt T to L exactly in exact arithmetic,
// the rotations keep L: 10^4 steps of a few ulps, 1e-12 relative).
TEST(RigidRotation, ConstantTorqueOnASphereGivesLinearSpin) {
  const double inertia = 0.4, dt = 1e-3;
  OneBody b({inertia, inertia, inertia}, kTurned, {0, 0, 0});
  b.torque = {0.1, -0.2, 0.3};
  for (long n = 1; n <= 10000; ++n) {
    step(&b, dt);
    if (n % 1000 != 0) continue;
    const Vec3 expected = (n * dt / inertia) * b.torque;
    const Vec3 omegaWorld = (1.0 / inertia) * b.angularMomentum();
    EXPECT_LE(length(omegaWorld - expected), 1e-12 * length(expected)) << n;
    EXPECT_LE(length(rotate(b.orientation, b.bodyOmega()) - expected), 1e-12 * length(expected)) << n;
  }
}

// Constant force, no torque: velocity Verlet integrates a constant acceleration exactly, x = x0 +
// v0 t + F t^2 / (2 m), to rounding: the velocity is a sum of 2 10^4 half kicks, each rounded
// (2e4 eps = 2.2e-12 of its scale at worst), the position a sum of their drifts (measured below
// 1e-13 of the travel's scale).
TEST(RigidRotation, ConstantForceGivesTheParabola) {
  OneBody b({1, 1, 1}, kTurned, {0, 0, 0});
  b.inverseMass = 1.0 / 2.0;
  b.position = {1.0, -2.0, 0.5};
  b.velocity = {0.3, 0.1, -0.7};
  b.force = {1.0, -2.0, 0.5};
  const Vec3 x0 = b.position, v0 = b.velocity, a = b.inverseMass * b.force;
  const double dt = 1e-3;
  for (long n = 1; n <= 10000; ++n) {
    step(&b, dt);
    const double t = n * dt;
    const Vec3 expected = x0 + t * v0 + (0.5 * t * t) * a;
    const double scale = length(x0) + t * length(v0) + 0.5 * t * t * length(a);
    ASSERT_LE(length(b.position - expected), 1e-13 * scale) << n;
    ASSERT_LE(length(b.velocity - (v0 + t * a)), 2.2e-12 * (length(v0) + t * length(a))) << n;
  }
  EXPECT_EQ(b.orientation, kTurned);  // no spin: the rotors turn by zeta = 0
}

// |q| in floating point: each rotor keeps it in exact arithmetic; 10^5 free-rotor steps without
// the renormalisation drift by a random walk of rounding (measured: printed), kept below 1e-12;
// with it (driftRigidParticle) |q| = 1 within 2 ulps at every step.
TEST(RigidRotation, QuaternionNormDriftWithoutRenormalisation) {
  OneBody b({1.0, 2.0, 3.0}, kTurned, {0.8, -0.6, 1.1});
  Quaternion q = b.orientation, p = b.momentum;
  double maxDrift = 0.0, maxNormalised = 0.0;
  for (long n = 0; n < 100000; ++n) {
    freeRotorStep(0.01, b.inverseInertia, &q, &p);
    maxDrift = std::max(maxDrift, std::abs(norm(q) - 1.0));
    step(&b, 0.01);
    maxNormalised = std::max(maxNormalised, std::abs(norm(b.orientation) - 1.0));
  }
  std::printf("| |q| - 1 | over 10^5 steps: %.3e without renormalisation, %.3e with\n", maxDrift,
              maxNormalised);
  EXPECT_LE(maxDrift, 1e-12);
  EXPECT_LE(maxNormalised, 4.5e-16);
}

// Many bodies advanced as [0, n) or as [0, k) and [k, n) (two threads' ranges): the same bits.
TEST(RigidRotation, RangeSplitChangesNoBit) {
  const std::size_t n = 37;
  std::vector<Vec3> x(n), v(n), f(n), tau(n), invI(n);
  std::vector<Quaternion> q(n), p(n);
  std::vector<double> invM(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i);
    x[i] = {s, 0.5 * s, -s};
    v[i] = {0.1 * s, -0.2, 0.3};
    f[i] = {1.0, s, -0.5 * s};
    tau[i] = {0.2, -0.1 * s, 0.05};
    invI[i] = {1.0 / (1 + s), 0.5, 1.0 / (2 + 0.1 * s)};
    invM[i] = 1.0 / (1 + s);
    q[i] = quaternionFromAxisAngle(normalized(Vec3{1, s, 2}), 0.1 * s);
    p[i] = rotationMomentumOf(q[i], {0.3, -0.1 * s, 1.0});
  }
  auto x2 = x, v2 = v;
  auto q2 = q, p2 = p;
  const RigidBodyArrays whole{x.data(), v.data(),   q.data(),    p.data(),
                              f.data(), tau.data(), invM.data(), invI.data()};
  const RigidBodyArrays split{x2.data(), v2.data(),  q2.data(),   p2.data(),
                              f.data(),  tau.data(), invM.data(), invI.data()};
  const Vec3 g{0, -9.81, 0};
  for (int s = 0; s < 100; ++s) {
    rigidHalfKickAndDrift(whole, 0, n, 1e-3, g);
    rigidHalfKick(whole, 0, n, 1e-3, g);
    rigidHalfKickAndDrift(split, 0, 11, 1e-3, g);
    rigidHalfKickAndDrift(split, 11, n, 1e-3, g);
    rigidHalfKick(split, 11, n, 1e-3, g);
    rigidHalfKick(split, 0, 11, 1e-3, g);
  }
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(x[i], x2[i]);
    EXPECT_EQ(v[i], v2[i]);
    EXPECT_EQ(q[i], q2[i]);
    EXPECT_EQ(p[i], p2[i]);
  }
}

}  // namespace
}  // namespace polycrack

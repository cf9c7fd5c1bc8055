#pragma once
// The time step of rigid bodies in 3D, six degrees of freedom (docs/model.md, "Time integration
// in 3D"): the centroid by velocity Stoermer-Verlet as in 2D (integrate/verlet.hpp), the
// orientation by the NO_SQUISH splitting of Miller, Eleftheriou, Pattnaik, Ndirango, Newns and
// Martyna, "Symplectic quaternion scheme for biophysical molecular dynamics", J. Chem. Phys. 116,
// 8649 (2002) (the scheme of LAMMPS's fix rigid/nve and HOOMD-blue's NVE integrator).
//
// State of particle i: the centroid x and velocity v (world frame), the unit quaternion q that
// maps the body's principal frame to the world (v_world = rotate(q, v_body)), and the conjugate
// momentum of q, p = 2 S(q) (0, L_b) = 2 q (0, L_b), with L_b = I omega_b
// the angular momentum in the principal frame, I = diag(I_1, I_2, I_3). The kinetic energy of
// the rotation is sum_k (p . P_k q)^2 / (8 I_k) = sum_k L_b,k^2 / (2 I_k), where P_k q = q e_k
// (e_1, e_2, e_3 = i, j, k): P_1 q = (-q1, q0, q3, -q2), P_2 q = (-q2, -q3, q0, q1),
// P_3 q = (-q3, q2, -q1, q0) (Miller et al. section II).
//
// One step of dt (the order of velocity Verlet):
//   half kick  v += dt/2 (F/m + g);  p += dt/2 2 S(q) (0, tau_b) = dt (0, tau) q   (tau_b = q* tau q
//              the torque in the principal frame, tau the world torque about the centroid)
//   drift      x += dt v;  (q, p) <- R_3(dt/2) R_2(dt/2) R_1(dt) R_2(dt/2) R_3(dt/2) (q, p)
//   forces     F, tau at the new positions and orientations
//   half kick  as above.
// R_k(t) is the exact flow of the free rotor's part H_k = (p . P_k q)^2 / (8 I_k), a rotation
// about the body axis k by the angle 2 zeta (Miller et al. section II):
//   zeta = t (p . P_k q) / (4 I_k),   q <- cos(zeta) q + sin(zeta) P_k q,
//                                     p <- cos(zeta) p + sin(zeta) P_k p.
// Every piece is the exact flow of a part of the Hamiltonian, so the composition is symplectic,
// and it is a palindrome, so it is time-reversible (p -> -p, v -> -v retraces the steps);
// each R_k keeps H_k, L_b,k, |q|, p . q and the world angular momentum L = (p q*)_vec / 2
// exactly (a function of the body-frame momentum is invariant under rotations of the world,
// Noether), so a torque-free body keeps L to rounding and its energy to O(dt^2), bounded.
//
// The quaternion keeps |q| = 1 in exact arithmetic (P_k q is orthogonal to q and of the same
// length). In floating point each rotor scales q and p alike by sqrt(c^2 + s^2) = 1 + O(1e-16),
// and for a steady spin the same zeta recurs every step, so the rounding of cos and sin is the
// same every step: unrenormalised, |q| and |p| drift linearly (about 5e-14 in 10^5 steps,
// tests/physics/rigid_rotation_test.cpp), zeta with |p| |q|, and the phase quadratically (1e-11
// rad in 10^4 steps of a principal-axis spin). So the drift scales q and p by the same 1/|q|
// after the rotations: q is a rotation to rounding at every step, and L_b = (q* p)_vec /
// (2 |q|^2) keeps its value (the factor undoes exactly what the rotors' rounding did to both).
//
// Plain arrays by particle index (structure of arrays); each function advances the particles
// [first, last) and writes only theirs, so a parallel loop over contiguous ranges gives the same
// bits for any split. Nothing is allocated.
#include <cmath>
#include <cstddef>

#include "polycrack/core/quaternion.hpp"
#include "polycrack/core/vec3.hpp"

namespace polycrack {

// Views of the per-particle arrays of rigid bodies (none owned).
struct RigidBodyArrays {
  Vec3* position = nullptr;                       // centroid, world frame [m]
  Vec3* velocity = nullptr;                       // of the centroid [m/s]
  Quaternion* orientation = nullptr;              // unit q, principal frame -> world
  Quaternion* rotationMomentum = nullptr;         // p = 2 q (0, L_b) [kg m^2/s]
  const Vec3* force = nullptr;                    // world frame [N]
  const Vec3* torque = nullptr;                   // world frame, about the centroid [N m]
  const double* inverseMass = nullptr;            // 1/m [1/kg]; 0: infinite mass
  const Vec3* inversePrincipalInertia = nullptr;  // 1/I_k [1/(kg m^2)]; 0: no rotation about k
};

// p = 2 q (0, L_b) of the body-frame angular momentum L_b = I omega_b [kg m^2/s].
constexpr Quaternion rotationMomentumOf(const Quaternion& q, Vec3 bodyAngularMomentum) {
  return 2.0 * (q * pureQuaternion(bodyAngularMomentum));
}
// L_b = (q* p)_vec / 2 [kg m^2/s], the angular momentum in the principal frame.
constexpr Vec3 bodyAngularMomentum(const Quaternion& q, const Quaternion& p) {
  return 0.5 * (conjugate(q) * p).vector();
}
// L = q L_b q* = (p q*)_vec / 2 [kg m^2/s], the angular momentum in the world frame.
constexpr Vec3 worldAngularMomentum(const Quaternion& q, const Quaternion& p) {
  return 0.5 * (p * conjugate(q)).vector();
}
// sum_k L_b,k^2 / (2 I_k) [J].
constexpr double rotationalKineticEnergy(const Quaternion& q, const Quaternion& p,
                                         Vec3 inversePrincipalInertia) {
  const Vec3 l = bodyAngularMomentum(q, p);
  return 0.5 * (l.x * l.x * inversePrincipalInertia.x + l.y * l.y * inversePrincipalInertia.y +
                l.z * l.z * inversePrincipalInertia.z);
}

// P_k a = a e_k for the axis k = 1, 2, 3 (Miller et al. section II).
constexpr Quaternion permuteAbout(int axis, const Quaternion& a) {
  if (axis == 1) return {-a.x, a.w, a.z, -a.y};
  if (axis == 2) return {-a.y, -a.z, a.w, a.x};
  return {-a.z, a.y, -a.x, a.w};
}

// cos(zeta) and sin(zeta). A particle of the engine turns by |zeta| = |omega_k| dt / 2 << 1 in a
// step (about 1e-6 rad), where the Taylor polynomials to zeta^6 and zeta^5 are correctly rounded
// but for the last bit: for |zeta| < 2^-7 the first terms left out, zeta^8 / 8! and zeta^7 / 7!,
// are below 2^-55 of the result. They cost about a tenth of the library's sin and cos and give
// the same bits on every platform; larger angles take std::cos and std::sin.
inline void cosAndSin(double zeta, double* c, double* s) {
  if (std::abs(zeta) < 0x1.0p-7) {
    const double z2 = zeta * zeta;
    *c = 1.0 - z2 * (1.0 / 2.0 - z2 * (1.0 / 24.0 - z2 * (1.0 / 720.0)));
    *s = zeta * (1.0 - z2 * (1.0 / 6.0 - z2 * (1.0 / 120.0)));
  } else {
    *c = std::cos(zeta);
    *s = std::sin(zeta);
  }
}

// R_k(t): the exact free rotation about body axis k for the time t [s] (see above).
inline void freeRotationAbout(int axis, double t_s, double inverseInertia, Quaternion* q, Quaternion* p) {
  const Quaternion pq = permuteAbout(axis, *q);
  const Quaternion pp = permuteAbout(axis, *p);
  const double zeta = 0.25 * t_s * inverseInertia * dot(*p, pq);
  double c = 0.0, s = 0.0;
  cosAndSin(zeta, &c, &s);
  *q = c * *q + s * pq;
  *p = c * *p + s * pp;
}

// The free rotor's step R_3(dt/2) R_2(dt/2) R_1(dt) R_2(dt/2) R_3(dt/2) (Miller et al. section II),
// without the renormalisation of q.
inline void freeRotorStep(double dt_s, Vec3 inversePrincipalInertia, Quaternion* q, Quaternion* p) {
  const double h = 0.5 * dt_s;
  freeRotationAbout(3, h, inversePrincipalInertia.z, q, p);
  freeRotationAbout(2, h, inversePrincipalInertia.y, q, p);
  freeRotationAbout(1, dt_s, inversePrincipalInertia.x, q, p);
  freeRotationAbout(2, h, inversePrincipalInertia.y, q, p);
  freeRotationAbout(3, h, inversePrincipalInertia.z, q, p);
}

// v += h (F/m + g), p += 2 h (0, tau) q for particle i [h in s, gravity in m/s^2].
inline void kickRigidParticle(const RigidBodyArrays& b, std::size_t i, double h_s, Vec3 gravity) {
  b.velocity[i] += h_s * (b.inverseMass[i] * b.force[i] + gravity);
  b.rotationMomentum[i] =
      b.rotationMomentum[i] + (2.0 * h_s) * (pureQuaternion(b.torque[i]) * b.orientation[i]);
}

// x += dt v, the free rotor's step, q and p scaled by 1/|q|, for particle i [dt in s].
inline void driftRigidParticle(const RigidBodyArrays& b, std::size_t i, double dt_s) {
  b.position[i] += dt_s * b.velocity[i];
  Quaternion& q = b.orientation[i];
  Quaternion& p = b.rotationMomentum[i];
  freeRotorStep(dt_s, b.inversePrincipalInertia[i], &q, &p);
  const double scale = 1.0 / norm(q);
  q = scale * q;
  p = scale * p;
}

// The first half kick and the drift of the particles [first, last) in one pass (a particle's
// drift reads only its own new momenta) [dt in s, gravity in m/s^2].
void rigidHalfKickAndDrift(const RigidBodyArrays& bodies, std::size_t first, std::size_t last, double dt_s,
                           Vec3 gravity);
// The second half kick of the particles [first, last), after the forces at the new positions.
void rigidHalfKick(const RigidBodyArrays& bodies, std::size_t first, std::size_t last, double dt_s,
                   Vec3 gravity);

}  // namespace polycrack

#pragma once
// The overlap-volume contact law of two rigid polyhedra, the 3D form of the paper's eq. 4
// (docs/model.md section 12, "Contact in 3D"; YADE's Polyhedra, Elias 2014):
//   F_n = ( k V / l  -  m_red gamma_n v_n ) n
//   F_t = -k_s xi - m_red gamma_t v_t,  |F_t| capped at mu |F_n|    (xi the tangential spring)
// on b, at the overlap's centroid c, n the contact plane's normal from a to b (the overlap's
// area vector, geometry3d/polyhedron_overlap.hpp), v the velocity of b's material point at c
// relative to a's, v_n = v . n, v_t = v - v_n n. For an extruded prism of thickness d (one layer of
// plane cells) V = A d and the law is the plane one, k d A / l, per unit thickness.
// k_s = 0 is the paper's viscous, Coulomb-capped tangential law (Kohring et al. 1995: no
// static friction); k_s > 0 the Cundall-Strack spring of the platens (section 4's extension),
// whose elongation xi is a 3-vector kept in the contact plane from step to step.
// As in the plane law, F_n is not clipped at zero. Plain values in, plain values out; nothing is
// allocated.
#include <cmath>

#include "polycrack/core/vec3.hpp"

namespace polycrack {

// The constants of the law (SI units).
struct ContactLaw3D {
  double stiffness = 0.0;          // k [Pa]: F_n = k V / l
  double normalDamping = 0.0;      // gamma_n [1/s]
  double tangentialDamping = 0.0;  // gamma_t [1/s]
  double shearStiffness = 0.0;     // k_s [N/m] of the tangential spring; 0: no spring (the paper's law)
};

// The history of one contact with a tangential spring: its elastic tangential displacement.
struct ShearSpring3D {
  Vec3 elongation{};  // xi [m], in the contact plane
};

// The motion of a body at one instant: its centroid, velocity and angular velocity (world).
struct BodyMotion3D {
  Vec3 position{};         // [m]
  Vec3 velocity{};         // [m/s]
  Vec3 angularVelocity{};  // [rad/s]
};

// Equal and opposite forces on a pair at one point, with the torques about each centroid.
struct PairForce3D {
  Vec3 forceOnB{};   // [N]; a gets -forceOnB
  Vec3 torqueOnA{};  // [N m], about a's centroid
  Vec3 torqueOnB{};  // [N m], about b's centroid
};

// The radius of the sphere of a cell's volume, (3 V / (4 pi))^(1/3) [m] (the 3D counterpart of
// the plane's sqrt(area / pi)), and the characteristic length l = r_a + r_b of section 4, kept in
// one function; against a rig body (a platen) the particle is mirrored: l = 2 r_a.
inline double equivalentRadius3D(double volume_m3) { return std::cbrt(3.0 * volume_m3 / (4.0 * M_PI)); }
inline double characteristicLength3D(double radiusA, double radiusB) { return radiusA + radiusB; }
inline double characteristicLengthBody3D(double radiusA) { return 2.0 * radiusA; }

// The velocity of b's material point at `point` relative to a's [m/s].
inline Vec3 relativeVelocityAt(const BodyMotion3D& a, const BodyMotion3D& b, Vec3 point) {
  return (b.velocity + cross(b.angularVelocity, point - b.position)) -
         (a.velocity + cross(a.angularVelocity, point - a.position));
}

// The force on b [N] for an overlap of volume V [m^3] with unit normal n (from a to b),
// characteristic length l [m], reduced mass [kg], velocity of b relative to a at the force point
// [m/s], friction coefficient mu and time step dt [s] (the spring's only). With k_s > 0, per call
// (LAMMPS gran/hooke/history; Cundall and Strack 1979):
//   xi <- (xi projected into the current contact plane, its length kept) + v_t dt
//   F_t = -k_s xi - m_red gamma_t v_t
//   if |F_t| > mu |F_n|:  F_t <- F_t mu |F_n| / |F_t|,  xi <- -(F_t + m_red gamma_t v_t) / k_s
// so that the spring turns with the contact plane and the contact sticks until the spring reaches
// the Coulomb limit, then slides on it. With k_s = 0 the spring is not touched (spring may be null).
inline Vec3 contactForce3D(const ContactLaw3D& law, double volume_m3, Vec3 normal,
                           double characteristicLength, double reducedMass, Vec3 relativeVelocity,
                           double friction, double timeStep, ShearSpring3D* spring) {
  // normal: elastic overlap term and viscous damping
  const double vn = dot(relativeVelocity, normal);
  const double fn = law.stiffness * volume_m3 / characteristicLength - reducedMass * law.normalDamping * vn;
  // tangential: viscous (and the spring), capped by Coulomb friction
  const Vec3 tangentialVelocity = relativeVelocity - vn * normal;
  const Vec3 viscous = (reducedMass * law.tangentialDamping) * tangentialVelocity;
  Vec3 ft = -viscous;
  Vec3 xi{};
  if (law.shearStiffness > 0.0) {
    xi = spring->elongation;
    const double oldLength = length(xi);
    xi -= dot(xi, normal) * normal;
    const double projectedLength = length(xi);
    if (projectedLength > 0.0) xi *= oldLength / projectedLength;
    xi += timeStep * tangentialVelocity;
    ft -= law.shearStiffness * xi;
  }
  const double ftLength = length(ft);
  const double cap = friction * std::abs(fn);
  if (ftLength > cap) {
    ft *= cap / ftLength;  // ftLength > cap >= 0
    if (law.shearStiffness > 0.0) xi = -(1.0 / law.shearStiffness) * (ft + viscous);
  }
  if (law.shearStiffness > 0.0) spring->elongation = xi;
  return fn * normal + ft;
}

// The contact of two particles a and b: the force of contactForce3D on b at the overlap's
// centroid c, -F on a, and their torques (c - x_a) x (-F), (c - x_b) x F, so that the pair's
// total torque about any point is zero (both forces act at c).
inline PairForce3D contactPair3D(const ContactLaw3D& law, double volume_m3, Vec3 centroid, Vec3 normal,
                                 double characteristicLength, double reducedMass, const BodyMotion3D& a,
                                 const BodyMotion3D& b, double friction, double timeStep,
                                 ShearSpring3D* spring) {
  const Vec3 relative = relativeVelocityAt(a, b, centroid);
  const Vec3 f = contactForce3D(law, volume_m3, normal, characteristicLength, reducedMass, relative, friction,
                                timeStep, spring);
  PairForce3D out;
  out.forceOnB = f;
  out.torqueOnA = cross(centroid - a.position, -f);
  out.torqueOnB = cross(centroid - b.position, f);
  return out;
}

// The contact of particle a with a rig body (a platen: infinite mass, translating with
// bodyVelocity, no rotation): the reduced mass is a's mass, l = 2 r_a (characteristicLengthBody3D),
// the normal from a to the body. Returns the force on the particle [N] and its torque about the
// particle's centroid through *torqueOnParticle; the body's reaction is the opposite force.
inline Vec3 bodyContact3D(const ContactLaw3D& law, double volume_m3, Vec3 centroid, Vec3 normal,
                          double characteristicLength, double particleMass, const BodyMotion3D& particle,
                          Vec3 bodyVelocity, double friction, double timeStep, ShearSpring3D* spring,
                          Vec3* torqueOnParticle) {
  const BodyMotion3D body{centroid, bodyVelocity, {}};
  const Vec3 relative = relativeVelocityAt(particle, body, centroid);
  const Vec3 onBody = contactForce3D(law, volume_m3, normal, characteristicLength, particleMass, relative,
                                     friction, timeStep, spring);
  *torqueOnParticle = cross(centroid - particle.position, -onBody);
  return -onBody;
}

}  // namespace polycrack

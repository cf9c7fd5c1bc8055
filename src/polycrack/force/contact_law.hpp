#pragma once
// Overlap-area contact law, docs/model.md section 4 and paper eq. 4 (Kohring et al. 1995,
// Tillemans & Herrmann 1995, D'Addetta et al. 2002):
//   F_n = ( k d A / l  -  m_red gamma_n v_n ) n
//   F_t = -sign(v_t) min( m_red gamma_t |v_t| , mu |F_n| ) t
// n from p to q, t = perp(n), v_n and v_t the components of the velocity of q relative to p at
// the force point, m_red = m_p m_q / (m_p + m_q) (the particle mass against a rig body).
// As in the paper, F_n is not clipped at zero: while a pair separates quickly the damping term
// may make it slightly attractive (the contact ends when the overlap area vanishes).
// No tangential spring: the law has no static friction (docs/model.md). The platens may add one
// (shearSpringForce below, docs/model.md's "extension, off by default").
#include "polycrack/core/vec2.hpp"
#include "polycrack/model/contact_law.hpp"

namespace polycrack {

// Characteristic contact length l [m] (docs/model.md's choice, kept in this one function):
// l = r_p + r_q with r = sqrt(area / pi), so that k d A / l reads as "stiffness times overlap
// depth over centre distance". Against a rig body the body is mirrored: l = 2 r_p.
inline double characteristicLength(double radiusP, double radiusQ) { return radiusP + radiusQ; }
inline double characteristicLengthBody(double radiusP) { return 2.0 * radiusP; }

// Force on q [N] for an overlap of area A [m^2], normal n, characteristic length l [m], reduced
// mass [kg], velocity of q relative to p at the force point [m/s], and friction coefficient.
inline Vec2 contactForce(const ContactLaw& law, double area, Vec2 normal, double characteristicLength,
                         double reducedMass, Vec2 relativeVelocity, double friction) {
  // normal: elastic overlap term and viscous damping
  const double vn = dot(relativeVelocity, normal);
  const double fn = law.stiffness * law.thickness * area / characteristicLength -
                    reducedMass * law.normalDamping * vn;
  // tangential: viscous, capped by Coulomb friction
  const Vec2 tangent = perp(normal);
  const double vt = dot(relativeVelocity, tangent);
  const double viscous = reducedMass * law.tangentialDamping * (vt < 0.0 ? -vt : vt);
  const double cap = friction * (fn < 0.0 ? -fn : fn);
  const double ftMagnitude = viscous < cap ? viscous : cap;
  const double ft = vt > 0.0 ? -ftMagnitude : (vt < 0.0 ? ftMagnitude : 0.0);
  return fn * normal + ft * tangent;
}

// The same normal force as contactForce, with a tangential spring in place of the purely viscous
// tangential law (Cundall & Strack 1979; the sliding correction as in LAMMPS gran/hooke/history):
//   xi    <- (xi rotated into the current tangent line, |xi| kept) + v_t dt
//   F_t    = -k_s d xi - m_red gamma_t v_t          (v_t = tangential relative velocity, a vector)
//   if |F_t| > mu |F_n|:  F_t <- F_t mu |F_n| / |F_t|,  xi <- -(F_t + m_red gamma_t v_t) / (k_s d)
// so the contact sticks (static friction) until the spring force reaches the Coulomb limit, then
// slides with F_t = mu |F_n|. shearStiffness k_s [Pa] (k_s d is the spring's stiffness [N/m]),
// timeStep dt [s]; *spring holds xi before the step on entry and after it on return.
inline Vec2 shearSpringForce(const ContactLaw& law, double shearStiffness, double area, Vec2 normal,
                             double characteristicLength, double reducedMass, Vec2 relativeVelocity, double friction,
                             double timeStep, ShearSpring* spring) {
  const double vn = dot(relativeVelocity, normal);
  const double fn = law.stiffness * law.thickness * area / characteristicLength -
                    reducedMass * law.normalDamping * vn;
  const Vec2 tangentialVelocity = relativeVelocity - vn * normal;
  // rotate the old elongation into the current tangent line, keeping its length
  Vec2 xi = spring->elongation;
  const double oldLength = length(xi);
  xi -= dot(xi, normal) * normal;
  const double projectedLength = length(xi);
  if (projectedLength > 0.0) xi *= oldLength / projectedLength;
  xi += timeStep * tangentialVelocity;
  const double springStiffness = shearStiffness * law.thickness;  // [N/m]
  const Vec2 viscous = reducedMass * law.tangentialDamping * tangentialVelocity;
  Vec2 ft = -springStiffness * xi - viscous;
  const double ftLength = length(ft);
  const double cap = friction * (fn < 0.0 ? -fn : fn);
  if (ftLength > cap) {
    ft *= cap / ftLength;  // ftLength > cap >= 0
    xi = springStiffness > 0.0 ? -(1.0 / springStiffness) * (ft + viscous) : Vec2{};
  }
  spring->elongation = xi;
  return fn * normal + ft;
}

}  // namespace polycrack

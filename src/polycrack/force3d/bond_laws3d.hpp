#pragma once
// The cohesive bond on a face shared by two rigid polyhedra i < j (docs/model.md section 12,
// "Bonds in 3D"), in two forms selectable by name:
//  - "rigid_body_spring": the rigid-body-spring facet (Bolander and Saito 1998; OOFEM's lattice3d;
//    Elias 2017): at the face's centroid c, the gap of the two bodies' material points and
//    their relative rotation, in the face's frame (n, m_1, m_2) (normal, minor and major axis),
//    resisted by D = E0 diag(1, alpha, alpha, beta, beta, beta) times (A, A, A, I_p, I_1, I_2) / L0
//    (I_p = I_1 + I_2 the polar moment; I_k the moment about m_k). Elastically homogeneous:
//    E = E0 (2 + 3 alpha) / (4 + alpha), nu = (1 - alpha) / (4 + alpha).
//  - "timoshenko": the 12-degree-of-freedom co-rotational Timoshenko frame element between the two
//    centroids with the face as its section (area A, moments I_y, I_z about its axes, torsion
//    constant J = I_p), the plane beam of section 3 generalised (CALFEM beam3t; Przemieniecki
//    1968, section 5.6).
// Both are objective (a rigid motion of the pair, of any size, gives no force) and conserve
// linear and angular momentum exactly: the forces are an equal and opposite pair at one point
// and the couples are equal and opposite.
//
// Plain values: a bond's rest data (BondRest3D, made once from the face) and the two ends'
// motion in, the forces and the bond's deformation out. Nothing is allocated.
#include <cstdint>
#include <optional>
#include <string_view>

#include "polycrack/core/quaternion.hpp"
#include "polycrack/core/vec3.hpp"

namespace polycrack {

enum class BondLaw3DKind : std::uint8_t { RigidBodySpring, Timoshenko };

// The kind of a name ("rigid_body_spring", "timoshenko"), nothing for another name; and back.
std::optional<BondLaw3DKind> bondLaw3DKindFromName(std::string_view name);
std::string_view bondLaw3DKindName(BondLaw3DKind kind);

// The material of a bond law (SI units).
struct BondMaterial3D {
  double modulus = 0.0;      // E0 [Pa]: the facet's normal modulus; the beam's E
  double shearRatio = 0.25;  // alpha [-] (0, 1]: the facet's shear springs alpha E0 (rigid-body spring)
  double rotationRatio =
      1.0;                    // beta [-] (0, inf): the facet's rotational springs beta E0 (rigid-body spring)
  double poissonRatio = 0.2;  // nu [-] (-1, 0.5]: G = E / (2 (1 + nu)) (Timoshenko)
  double shearFactor = 5.0 / 6.0;  // kappa [-] [0, 1]: shear area kappa A (Timoshenko); 0: Euler-Bernoulli
};

// The homogeneous elastic constants of the rigid-body-spring lattice (Bolander and Saito 1998;
// Elias 2017): E = E0 (2 + 3 alpha) / (4 + alpha), nu = (1 - alpha) / (4 + alpha).
inline double rigidBodySpringModulus(double modulus, double shearRatio) {
  return modulus * (2.0 + 3.0 * shearRatio) / (4.0 + shearRatio);
}
inline double rigidBodySpringPoissonRatio(double shearRatio) {
  return (1.0 - shearRatio) / (4.0 + shearRatio);
}

// The face a bond sits on (specimen3d/bond_topology.hpp's FaceBonds, one entry).
struct BondFace3D {
  double area = 0.0;               // A [m^2]
  Vec3 centroid;                   // [m]
  Vec3 normal;                     // unit, from i to j
  double secondMomentMinor = 0.0;  // I_1 [m^4], about minorAxis
  double secondMomentMajor = 0.0;  // I_2 [m^4], about majorAxis
  Vec3 minorAxis;                  // (normal, minorAxis, majorAxis) right-handed
  Vec3 majorAxis;
};

// A bond's rest data, in the bodies' own frames so that it follows their rotations.
// The bond's frame (local x, y, z) is for the rigid-body spring the face's (n, m_1, m_2), for the
// beam the chord's (e, y, z): e = (x_j - x_i) / L0, y = m_1 made normal to e, z = e x y.
struct BondRest3D {
  BondLaw3DKind kind = BondLaw3DKind::RigidBodySpring;
  Quaternion frameInI;       // the bond's frame in i's body frame: q_i0* g_0 (g_0: local -> world at rest)
  Quaternion frameInJ;       // q_j0* g_0
  Vec3 leverInI;             // c - x_i at rest in i's body frame [m] (rigid-body spring)
  Vec3 leverInJ;             // c - x_j at rest in j's body frame [m]
  Vec3 chordInBond;          // the rest chord e_0 in the bond's frame (the beam's: (1, 0, 0)) [-]
  double restLength = 0.0;   // L0 = |x_j - x_i| at rest [m]
  double reducedMass = 0.0;  // m_i m_j / (m_i + m_j) [kg] (damping)
  // Stiffness in the bond's frame. Rigid-body spring: translation (E0 A, alpha E0 A, alpha E0 A) / L0
  // [N/m], rotation beta E0 (I_p, I_1, I_2) / L0 [N m/rad]. Timoshenko: translation.x = E A / L0
  // [N/m], rotation.x = G J / L0 [N m/rad], rotation.y, .z = b_y, b_z = E I_k / (L0 (1 + Phi_k))
  // [N m] (the end moments are b ((4 + Phi) th_i + (2 - Phi) th_j)), translation.y, .z unused.
  Vec3 translationStiffness;
  Vec3 rotationStiffness;
  double shearParameterY = 0.0;  // Phi_y = 12 E I_y / (kappa G A L0^2) [-] (Timoshenko; 0 Euler-Bernoulli)
  double shearParameterZ = 0.0;  // Phi_z
};

// The face as the section of a bond of `kind` whose rest chord is e_0 (unit, from i to j): the
// bond's local frame (x, y, z) at rest in world axes (the rigid-body spring's (n, m_1, m_2); the
// beam's chord frame (e_0, y, z) with y the face axis, minor or major, farther from e_0, less its
// part along e_0) and the face's area and second moments about the local y and z axes.
struct BondSection3D {
  Vec3 axisX, axisY, axisZ;  // unit, right-handed, world
  double area = 0.0;         // A [m^2]
  double momentY = 0.0;      // I_y [m^4], about axisY
  double momentZ = 0.0;      // I_z [m^4], about axisZ
  double polarMoment = 0.0;  // I_p = I_1 + I_2 [m^4]
};
BondSection3D bondSection3D(BondLaw3DKind kind, const BondFace3D& face, Vec3 restChordDirection);

// The bond of the given kind on a face between bodies i and j at rest (centroids x_i != x_j,
// orientations q_i, q_j, masses m_i, m_j [kg]).
BondRest3D makeBondRest3D(BondLaw3DKind kind, const BondMaterial3D& material, const BondFace3D& face,
                          Vec3 positionI, const Quaternion& orientationI, double massI, Vec3 positionJ,
                          const Quaternion& orientationJ, double massJ);

// One end of a bond at one instant: the body's centroid, orientation (body -> world) and
// velocities (world).
struct BondEnd3D {
  Vec3 position;           // [m]
  Quaternion orientation;  // unit
  Vec3 velocity;           // [m/s]
  Vec3 angularVelocity;    // [rad/s]
};

// The deformation a bond gives to a failure law (the seam for a failure surface, e.g.
// force/bond_failure_surface): strains in the bond's local frame and the rotations of its ends.
//   normalStrain  eps_N [-], positive in tension: the facet's normal gap / L0 (rigid-body spring),
//                 (L - L0) / L0 (Timoshenko)
//   shearStrain   the two shear strains in the local y, z axes [-]: the facet's tangential gap / L0;
//                 the beam's shear angles gamma_y = -(th_iz + th_jz) / 2, gamma_z = (th_iy + th_jy) / 2
//   twist         the relative rotation about the local x axis [rad]
//   bendingI, bendingJ  the ends' rotations about the local y, z axes relative to the co-rotated
//                 chord frame [rad] (both kinds; the plane model's th_i, th_j)
// and the section's elastic resultants in the bond's local frame (no damper), for a failure law
// that reads tractions (force3d/bond_surface3d):
//   momentI, momentJ  the bending moments about the local y, z axes at each end [N m]: the facet's
//                 rotational springs (the same at both ends), the beam's end moments
//   torque        the torsional moment about the local x axis [N m]
//   shearForce    the magnitude of the shear force in the section's plane [N]: the facet's
//                 tangential springs; the beam's |tau_i + tau_j| / L0 over the local y, z moments
struct BondDeformation3D {
  double normalStrain = 0.0;
  double shearStrain[2] = {0.0, 0.0};
  double twist = 0.0;
  double bendingI[2] = {0.0, 0.0};
  double bendingJ[2] = {0.0, 0.0};
  double momentI[2] = {0.0, 0.0};
  double momentJ[2] = {0.0, 0.0};
  double torque = 0.0;
  double shearForce = 0.0;
};

// What a bond exerts: the force on j (i gets the opposite) at one point, and the torques about
// each centroid; their sum about any point vanishes (to rounding).
struct BondForces3D {
  Vec3 forceOnJ;   // [N]
  Vec3 torqueOnI;  // [N m]
  Vec3 torqueOnJ;  // [N m]
};

// The frames of a bond at one instant (the kinematics of evaluateBond3D, which the time step's
// rows share).
struct BondFrames3D {
  Quaternion frameI;    // g_i = q_i f_i
  Quaternion frameJ;    // g_j = q_j f_j
  Quaternion relative;  // d = g_i* g_j (w >= 0)
  Quaternion mean;      // g_m = g_i sqrt(d)
  Quaternion chord;     // g_e: g_m turned by the smallest rotation that takes its chord onto e
  Vec3 armI, armJ;      // the face's centroid from each centroid, turned with its body [m]
  Vec3 axis;            // e = (x_j - x_i) / L
  double length = 0.0;  // L [m]
};
BondFrames3D bondFrames3D(const BondRest3D& bond, const BondEnd3D& i, const BondEnd3D& j);

// Evaluates one intact bond: its deformation and its forces; damping c [1/s] the axial damping
// rate, F_d = m_red c (the rate of the normal gap: the facet's, or of the length).
void evaluateBond3D(const BondRest3D& bond, double damping, const BondEnd3D& i, const BondEnd3D& j,
                    BondForces3D* forces, BondDeformation3D* deformation);

// The plane model's break rule (section 3: Herrmann, Hansen and Roux 1989) extended by torsion:
//   (max(eps_N, 0) / eps_max)^2 + max(|th_i|, |th_j|) / th_max + |twist| / tw_max >= 1,
// |th| the length of an end's bending rotation (y, z). With no twist and bending about one axis
// it is the plane rule. Limits > 0 [-], [rad], [rad].
bool bondReachesBreakRule3D(const BondDeformation3D& deformation, double strainLimit, double rotationLimit,
                            double twistLimit);

// The rotation vector (axis times angle, angle in [0, pi]) of a unit quaternion [rad].
Vec3 rotationVector(const Quaternion& q);

}  // namespace polycrack

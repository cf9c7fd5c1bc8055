#include "polycrack/force3d/bond_laws3d.hpp"

#include <algorithm>
#include <cmath>

#include "polycrack/core/assert.hpp"
#include "polycrack/core/small_angle.hpp"

namespace polycrack {

std::optional<BondLaw3DKind> bondLaw3DKindFromName(std::string_view name) {
  if (name == "rigid_body_spring") return BondLaw3DKind::RigidBodySpring;
  if (name == "timoshenko") return BondLaw3DKind::Timoshenko;
  return std::nullopt;
}

std::string_view bondLaw3DKindName(BondLaw3DKind kind) {
  return kind == BondLaw3DKind::Timoshenko ? "timoshenko" : "rigid_body_spring";
}

// angle = 2 atan2(|v|, w) for w >= 0 (q and -q are one rotation), by atan2Small where the angle is
// small (the series, within two ulps of the library), axis v / |v|.
Vec3 rotationVector(const Quaternion& q) {
  const Quaternion h = q.w < 0.0 ? -q : q;
  const Vec3 v = h.vector();
  const double s = length(v);
  if (s == 0.0) return {};
  return (2.0 * atan2Small(s, h.w) / s) * v;
}

namespace {

// The unit quaternion of the frame whose local x, y, z axes are the orthonormal a, b, c (world).
Quaternion frameQuaternion(Vec3 a, Vec3 b, Vec3 c) {
  return quaternionFromMatrix(Matrix3{{a.x, b.x, c.x}, {a.y, b.y, c.y}, {a.z, b.z, c.z}});
}

// The square root of a unit quaternion d with d.w >= 0 (the rotation by half the angle about
// the same axis): (1 + w, v) / |(1 + w, v)|.
Quaternion halfRotation(const Quaternion& d) { return normalized(Quaternion{1.0 + d.w, d.x, d.y, d.z}); }

}  // namespace

BondSection3D bondSection3D(BondLaw3DKind kind, const BondFace3D& face, Vec3 e0) {
  BondSection3D s;
  s.area = face.area;
  s.polarMoment = face.secondMomentMinor + face.secondMomentMajor;
  if (kind == BondLaw3DKind::RigidBodySpring) {
    s.axisX = face.normal;
    s.axisY = face.minorAxis;
    s.axisZ = face.majorAxis;
    s.momentY = face.secondMomentMinor;
    s.momentZ = face.secondMomentMajor;
    return s;
  }
  // the chord frame (e, y, z): y the face axis less its part along e (of the two axes the one
  // farther from e), z = e x y; the section's moments go with their axes
  const Vec3 minorOff = face.minorAxis - dot(face.minorAxis, e0) * e0;
  const Vec3 majorOff = face.majorAxis - dot(face.majorAxis, e0) * e0;
  const bool minorFirst = lengthSquared(minorOff) >= lengthSquared(majorOff);
  s.axisX = e0;
  s.axisY = normalized(minorFirst ? minorOff : majorOff);
  s.axisZ = cross(e0, s.axisY);
  s.momentY = minorFirst ? face.secondMomentMinor : face.secondMomentMajor;
  s.momentZ = minorFirst ? face.secondMomentMajor : face.secondMomentMinor;
  return s;
}

BondRest3D makeBondRest3D(BondLaw3DKind kind, const BondMaterial3D& m, const BondFace3D& face, Vec3 xi,
                          const Quaternion& qi, double massI, Vec3 xj, const Quaternion& qj, double massJ) {
  BondRest3D b;
  b.kind = kind;
  const Vec3 chord = xj - xi;
  const double L0 = length(chord);
  POLYCRACK_ASSERT(L0 > 0.0 && face.area > 0.0, "a bond needs two distinct centroids and a face");
  const Vec3 e0 = (1.0 / L0) * chord;
  b.restLength = L0;
  b.reducedMass = massI * massJ / (massI + massJ);
  b.leverInI = rotateInverse(qi, face.centroid - xi);
  b.leverInJ = rotateInverse(qj, face.centroid - xj);
  const BondSection3D section = bondSection3D(kind, face, e0);
  const double polar = section.polarMoment;  // I_p [m^4]
  const Quaternion frame = frameQuaternion(section.axisX, section.axisY, section.axisZ);
  if (kind == BondLaw3DKind::RigidBodySpring) {
    // D = E0 diag(1, alpha, alpha, beta, beta, beta) (A, A, A, I_p, I_1, I_2) / L0
    b.chordInBond = rotateInverse(frame, e0);
    const double k = m.modulus / L0;
    b.translationStiffness = {k * face.area, m.shearRatio * k * face.area, m.shearRatio * k * face.area};
    b.rotationStiffness = {m.rotationRatio * k * polar, m.rotationRatio * k * face.secondMomentMinor,
                           m.rotationRatio * k * face.secondMomentMajor};
  } else {
    const double momentY = section.momentY, momentZ = section.momentZ;
    b.chordInBond = {1.0, 0.0, 0.0};
    const double shearModulus = m.modulus / (2.0 * (1.0 + m.poissonRatio));
    // Phi = 12 E I / (kappa G A L0^2); kappa = 0 is the shear-rigid (Euler-Bernoulli) element
    const double flexibility =
        m.shearFactor > 0.0 ? 12.0 * m.modulus / (m.shearFactor * shearModulus * face.area * L0 * L0) : 0.0;
    b.shearParameterY = flexibility * momentY;
    b.shearParameterZ = flexibility * momentZ;
    b.translationStiffness = {m.modulus * face.area / L0, 0.0, 0.0};
    b.rotationStiffness = {shearModulus * polar / L0, m.modulus * momentY / (L0 * (1.0 + b.shearParameterY)),
                           m.modulus * momentZ / (L0 * (1.0 + b.shearParameterZ))};
  }
  b.frameInI = conjugate(qi) * frame;
  b.frameInJ = conjugate(qj) * frame;
  return b;
}

// Kinematics, both kinds (all frames unit quaternions, local -> world):
//   g_i = q_i f_i, g_j = q_j f_j     the bond's frame as each body carries it
//   d = g_i* g_j (w >= 0)            their relative rotation, in the bond's local axes
//   g_m = g_i sqrt(d)                the mean frame (d has the same axis in g_i, g_m and g_j)
//   g_e = r g_m                      the co-rotated chord frame: r the smallest rotation taking the
//                                    mean frame's chord (g_m e_0) onto e = (x_j - x_i) / L
//   th_i = rotvec(g_e* g_i), th_j    the ends' rotations against the chord frame (local axes)
// A rigid motion of the pair turns g_i, g_j and e alike, so d, th_i, th_j and the facet's
// gap are unchanged: the forces turn with the pair (objectivity, for rotations of any size).
BondFrames3D bondFrames3D(const BondRest3D& b, const BondEnd3D& i, const BondEnd3D& j) {
  BondFrames3D f;
  f.frameI = i.orientation * b.frameInI;
  f.frameJ = j.orientation * b.frameInJ;
  const Quaternion& gi = f.frameI;
  f.relative = conjugate(gi) * f.frameJ;
  if (f.relative.w < 0.0) f.relative = -f.relative;
  f.mean = gi * halfRotation(f.relative);
  const Vec3 chord = j.position - i.position;
  f.length = length(chord);
  f.axis = (1.0 / f.length) * chord;
  const Vec3 meanChord = rotate(f.mean, b.chordInBond);
  f.chord = normalized(Quaternion{1.0 + dot(meanChord, f.axis), 0.0, 0.0, 0.0} +
                       pureQuaternion(cross(meanChord, f.axis))) *
            f.mean;
  f.armI = rotate(i.orientation, b.leverInI);
  f.armJ = rotate(j.orientation, b.leverInJ);
  return f;
}

void evaluateBond3D(const BondRest3D& b, double damping, const BondEnd3D& i, const BondEnd3D& j,
                    BondForces3D* forces, BondDeformation3D* deformation) {
  const BondFrames3D f = bondFrames3D(b, i, j);
  const Quaternion& gi = f.frameI;
  const Quaternion& gj = f.frameJ;
  const Quaternion& gm = f.mean;
  const Quaternion& ge = f.chord;
  const Quaternion& d = f.relative;
  const Vec3 e = f.axis;
  const double L = f.length;
  const Vec3 thetaI = rotationVector(conjugate(ge) * gi);
  const Vec3 thetaJ = rotationVector(conjugate(ge) * gj);
  const double L0 = b.restLength;
  BondDeformation3D& out = *deformation;
  out.bendingI[0] = thetaI.y;
  out.bendingI[1] = thetaI.z;
  out.bendingJ[0] = thetaJ.y;
  out.bendingJ[1] = thetaJ.z;

  if (b.kind == BondLaw3DKind::RigidBodySpring) {
    // the facet: gap of the two material points of the face's centroid, relative rotation
    const Vec3 armI = f.armI, armJ = f.armJ;
    const Vec3 pointI = i.position + armI;
    const Vec3 pointJ = j.position + armJ;
    const Vec3 gap = rotateInverse(gm, pointJ - pointI);  // (n, m_1, m_2)
    const Vec3 rotation = rotationVector(d);
    const Vec3 gapVelocity =
        (j.velocity + cross(j.angularVelocity, armJ)) - (i.velocity + cross(i.angularVelocity, armI));
    const double normalRate = dot(rotate(gm, {1.0, 0.0, 0.0}), gapVelocity);
    out.normalStrain = gap.x / L0;
    out.shearStrain[0] = gap.y / L0;
    out.shearStrain[1] = gap.z / L0;
    out.twist = rotation.x;
    // springs D in the mean frame; the pair of forces at the midpoint P of the two points
    const Vec3 k = b.translationStiffness, kr = b.rotationStiffness;
    out.momentI[0] = out.momentJ[0] = kr.y * rotation.y;
    out.momentI[1] = out.momentJ[1] = kr.z * rotation.z;
    out.torque = kr.x * rotation.x;
    const double shearY = k.y * gap.y, shearZ = k.z * gap.z;
    out.shearForce = std::sqrt(shearY * shearY + shearZ * shearZ);
    const Vec3 localForce{-(k.x * gap.x + b.reducedMass * damping * normalRate), -k.y * gap.y, -k.z * gap.z};
    const Vec3 localMoment{-kr.x * rotation.x, -kr.y * rotation.y, -kr.z * rotation.z};
    const Vec3 forceOnJ = rotate(gm, localForce);
    const Vec3 momentOnJ = rotate(gm, localMoment);
    const Vec3 point = 0.5 * (pointI + pointJ);
    forces->forceOnJ = forceOnJ;
    forces->torqueOnJ = cross(point - j.position, forceOnJ) + momentOnJ;
    forces->torqueOnI = cross(point - i.position, -forceOnJ) - momentOnJ;
    return;
  }

  // Timoshenko: the plane element of section 3 in each of the chord frame's two planes, and torsion
  //   N = E A (L - L0) / L0 + m_red c dL/dt                        (tension positive)
  //   T = G J (th_jx - th_ix) / L0                                  on i +T, on j -T about e
  //   tau_iz = -b_z ((4 + Phi_z) th_iz + (2 - Phi_z) th_jz),  tau_jz = -b_z ((2 - Phi_z) th_iz + (4 + Phi_z)
  //   th_jz) tau_iy, tau_jy alike with b_y, Phi_y forces  F_j = -N e + (e x S) / L on j, -F_j on i, S = tau_i
  //   + tau_j (world): the shear pair,
  //           whose moment L e x F_j = -S cancels the end moments (angular momentum conserved)
  const double elongationRate = dot(j.velocity - i.velocity, e);
  const double axial = b.translationStiffness.x * (L - L0) + b.reducedMass * damping * elongationRate;
  const double twist = thetaJ.x - thetaI.x;
  const double torsion = b.rotationStiffness.x * twist;
  const double by = b.rotationStiffness.y, bz = b.rotationStiffness.z;
  const double py = b.shearParameterY, pz = b.shearParameterZ;
  const Vec3 localI{torsion, -by * ((4.0 + py) * thetaI.y + (2.0 - py) * thetaJ.y),
                    -bz * ((4.0 + pz) * thetaI.z + (2.0 - pz) * thetaJ.z)};
  const Vec3 localJ{-torsion, -by * ((2.0 - py) * thetaI.y + (4.0 + py) * thetaJ.y),
                    -bz * ((2.0 - pz) * thetaI.z + (4.0 + pz) * thetaJ.z)};
  const Vec3 torqueI = rotate(ge, localI);
  const Vec3 torqueJ = rotate(ge, localJ);
  const Vec3 forceOnJ = -axial * e + (1.0 / L) * cross(e, torqueI + torqueJ);
  out.normalStrain = (L - L0) / L0;
  out.shearStrain[0] = -0.5 * (thetaI.z + thetaJ.z);
  out.shearStrain[1] = 0.5 * (thetaI.y + thetaJ.y);
  out.twist = twist;
  out.momentI[0] = localI.y;
  out.momentI[1] = localI.z;
  out.momentJ[0] = localJ.y;
  out.momentJ[1] = localJ.z;
  out.torque = torsion;
  const double sumY = localI.y + localJ.y, sumZ = localI.z + localJ.z;
  out.shearForce = std::sqrt(sumY * sumY + sumZ * sumZ) / L0;
  forces->forceOnJ = forceOnJ;
  forces->torqueOnI = torqueI;
  forces->torqueOnJ = torqueJ;
}

bool bondReachesBreakRule3D(const BondDeformation3D& g, double strainLimit, double rotationLimit,
                            double twistLimit) {
  const double tension = g.normalStrain > 0.0 ? g.normalStrain / strainLimit : 0.0;
  // |th| as sqrt(y^2 + z^2), not std::hypot: rotations are far from overflow, and hypot is slow
  const double rotationI = std::sqrt(g.bendingI[0] * g.bendingI[0] + g.bendingI[1] * g.bendingI[1]);
  const double rotationJ = std::sqrt(g.bendingJ[0] * g.bendingJ[0] + g.bendingJ[1] * g.bendingJ[1]);
  const double rotation = std::max(rotationI, rotationJ);
  return tension * tension + rotation / rotationLimit + std::abs(g.twist) / twistLimit >= 1.0;
}

}  // namespace polycrack

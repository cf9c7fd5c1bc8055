// The failure surface on a 3D face bond (force3d/bond_surface3d): one bond of either form, the
// rigid-body-spring facet and the Timoshenko beam, loaded in pure tension, torsion, bending, shear
// under compression and shear with tension, its loading ratio against the closed form of the
// surface on the section's tractions; a bond pulled to full separation dissipates the fracture
// energy times its face, independent of its length; a softening bond's forces are the intact
// one's times (1 - d).
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/force3d/bond_surface3d.hpp"
#include "support/bond_material3d.hpp"

namespace polycrack {
namespace {

constexpr double kModulus = 30e9;  // E0, E [Pa]
constexpr double kWidth = 0.002, kHeight = 0.003;  // the face b (along world y) x h (along world z) [m]

BondMaterial3D material() { return testing::oneBondMaterial3D(); }

BondFailureParameters surfaceParameters() {
  BondFailureParameters p;
  p.tensileStrength = 3e6;
  p.shearStrength = 8e6;
  p.frictionSlope = 0.3;
  p.compressiveStrength = 1e8;
  p.fractureEnergy = 60.0;
  p.stiffnessRatio = 0.24;
  p.brokenResidual = 0.01;
  return p;
}

// A bond of length L0 along world x between i at the origin and j, the rectangular face b x h at
// its midpoint, the bodies' frames random; its surface constants from the face's four corners.
struct Bond {
  BondRest3D rest;
  BondSurface3D surface;
  BondEnd3D i, j;
  double length = 0.0;
};

Bond makeBond(BondLaw3DKind kind, double restLength, std::uint64_t seed) {
  Rng rng(seed);
  Bond b;
  b.length = restLength;
  b.j.position = {restLength, 0.0, 0.0};
  auto random = [&] {
    return normalized(Quaternion{rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5,
                                 rng.uniform01() - 0.5});
  };
  b.i.orientation = random();
  b.j.orientation = random();
  BondFace3D f;
  f.area = kWidth * kHeight;
  f.centroid = {0.5 * restLength, 0.0, 0.0};
  f.normal = {1.0, 0.0, 0.0};
  f.minorAxis = {0.0, 0.0, 1.0};  // about z: int y^2 dA = h b^3 / 12, the smaller
  f.majorAxis = {0.0, -1.0, 0.0};
  f.secondMomentMinor = kHeight * kWidth * kWidth * kWidth / 12.0;
  f.secondMomentMajor = kWidth * kHeight * kHeight * kHeight / 12.0;
  b.rest = makeBondRest3D(kind, material(), f, b.i.position, b.i.orientation, 1e-4, b.j.position, b.j.orientation, 2e-4);
  const BondSection3D section = bondSection3D(kind, f, {1.0, 0.0, 0.0});
  const Vec3 c = f.centroid;
  const Vec3 corners[4] = {c + Vec3{0.0, -0.5 * kWidth, -0.5 * kHeight}, c + Vec3{0.0, 0.5 * kWidth, -0.5 * kHeight},
                           c + Vec3{0.0, 0.5 * kWidth, 0.5 * kHeight}, c + Vec3{0.0, -0.5 * kWidth, 0.5 * kHeight}};
  const BondFailureConstants constants = bondFailureConstants(surfaceParameters());
  b.surface = makeBondSurface3D(constants, kModulus, restLength, section, bondFaceExtent3D(section, c, corners, 4));
  return b;
}

// Turns an end by the rotation vector w about its own centroid.
void turn(BondEnd3D* end, Vec3 w) {
  const double angle = length(w);
  end->orientation = quaternionFromAxisAngle((1.0 / angle) * w, angle) * end->orientation;
}

double loadingRatio(const Bond& b, BondForces3D* forces = nullptr) {
  BondForces3D f;
  BondDeformation3D d;
  evaluateBond3D(b.rest, 0.0, b.i, b.j, &f, &d);
  if (forces) *forces = f;
  const BondFailureConstants c = bondFailureConstants(surfaceParameters());
  return faceLoadingRatio(c, b.surface.softening.modulus, b.surface.softening.strengthScale, bondFaceStrains3D(b.surface, d));
}

constexpr BondLaw3DKind kKinds[] = {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko};
constexpr double kLength = 0.004;  // L0 [m]

TEST(BondSurface3D, TheFaceExtentsAreTheRectanglesHalfSides) {
  for (BondLaw3DKind kind : kKinds) {
    const Bond b = makeBond(kind, kLength, 1);
    // local y is the minor axis (world z, half side h / 2) for the facet; the beam's y is the
    // face axis farther from the chord, here the minor one as well
    const double momentMinor = kHeight * kWidth * kWidth * kWidth / 12.0;  // about world z
    // the moment about world z bends fibres at |y| <= b / 2
    EXPECT_NEAR(b.surface.bendingPerMomentY, 0.5 * kWidth / (kModulus * momentMinor), 1e-15 * b.surface.bendingPerMomentY)
        << bondLaw3DKindName(kind);
    const double momentMajor = kWidth * kHeight * kHeight * kHeight / 12.0;
    EXPECT_NEAR(b.surface.bendingPerMomentZ, 0.5 * kHeight / (kModulus * momentMajor), 1e-15 * b.surface.bendingPerMomentZ);
    const double radius = 0.5 * std::sqrt(kWidth * kWidth + kHeight * kHeight);
    EXPECT_NEAR(b.surface.shearPerTorque * 0.24 * kModulus * (momentMinor + momentMajor), radius, 1e-15);
  }
}

// Pure tension delta along the chord: t_N = E delta / L0 at every fibre, lambda = t_N / f_t.
TEST(BondSurface3D, TensionLoadsTheSurfaceByTheTensileStrength) {
  for (BondLaw3DKind kind : kKinds) {
    Bond b = makeBond(kind, kLength, 2);
    const double delta = 0.7 * 3e6 / kModulus * kLength;
    b.j.position.x += delta;
    EXPECT_NEAR(loadingRatio(b), 0.7, 1e-9) << bondLaw3DKindName(kind);
  }
}

// A twist theta about the chord: the rim's shear traction T r / I_p with T the torsional moment
// (the facet's beta E0 I_p theta / L0, the beam's G I_p theta / L0), r the half diagonal; no
// normal traction, so lambda = t_T / s (the parabola at t_N = 0).
TEST(BondSurface3D, TorsionShearsTheRimOfTheFace) {
  const BondMaterial3D m = material();
  const double radius = 0.5 * std::sqrt(kWidth * kWidth + kHeight * kHeight);
  for (BondLaw3DKind kind : kKinds) {
    Bond b = makeBond(kind, kLength, 3);
    const double theta = 2e-4;
    turn(&b.j, {theta, 0.0, 0.0});
    const double modulus = kind == BondLaw3DKind::Timoshenko ? m.modulus / (2.0 * (1.0 + m.poissonRatio))
                                                             : m.rotationRatio * m.modulus;
    const double rimTraction = modulus * theta * radius / kLength;
    EXPECT_NEAR(loadingRatio(b), rimTraction / 8e6, 1e-9 * rimTraction / 8e6) << bondLaw3DKindName(kind);
  }
}

// Pure bending: the ends turned by -theta / 2 and +theta / 2 about world z (each about its own
// centroid: the face's two material points move alike, the chord stays). The facet's moment
// beta E0 I theta / L0, the beam's E I theta / L0 (end moments b (1 + Phi) theta, no shear), give
// the extreme fibre |y| = b / 2 the traction M (b / 2) / I; lambda = t_N / f_t at the fibre in
// tension (the compressed one, t_N / sigma_c, is far below). About world y the fibre is h / 2.
TEST(BondSurface3D, BendingLoadsTheExtremeFibre) {
  const BondMaterial3D m = material();
  for (BondLaw3DKind kind : kKinds) {
    for (int axis : {1, 2}) {
      Bond b = makeBond(kind, kLength, 4);
      const double theta = 1e-4;
      const Vec3 w = axis == 2 ? Vec3{0.0, 0.0, theta} : Vec3{0.0, theta, 0.0};
      turn(&b.i, -0.5 * w);
      turn(&b.j, 0.5 * w);
      const double fibre = axis == 2 ? 0.5 * kWidth : 0.5 * kHeight;
      const double modulus = kind == BondLaw3DKind::Timoshenko ? m.modulus : m.rotationRatio * m.modulus;
      const double traction = modulus * theta * fibre / kLength;
      // the facet's two face points part by a second-order gap (theta^2 L0 / 8 apiece): a normal
      // strain of order theta^2 at the centroid, which adds to the fibre's
      BondForces3D f;
      BondDeformation3D d;
      evaluateBond3D(b.rest, 0.0, b.i, b.j, &f, &d);
      EXPECT_LT(std::abs(d.normalStrain), theta * theta);
      const double expected = (kModulus * d.normalStrain + traction) / 3e6;
      EXPECT_NEAR(loadingRatio(b), expected, 1e-9 * expected) << bondLaw3DKindName(kind) << " axis " << axis;
    }
  }
}

// Compression p across the face and a shear gap g along world y (the facet's tangential spring
// alpha E0 A / L0): Mohr-Coulomb, lambda = (t_T - mu p) / s, and the cap p / sigma_c where it is
// larger; shear with tension on the parabola, lambda = a + sqrt(a^2 + b^2), a = t_N / 2 f_t,
// b = t_T / s.
TEST(BondSurface3D, ShearUnderCompressionAndTensionFollowsTheSurface) {
  const BondMaterial3D m = material();
  Bond b = makeBond(BondLaw3DKind::RigidBodySpring, kLength, 5);
  const Bond rest = b;
  const double shearGap = 1.5e-3 * kLength;  // t_T = 0.3 * 30e9 * 1.5e-3 = 13.5 MPa
  const double shear = m.shearRatio * kModulus * shearGap / kLength;
  for (double strain : {-4e-4, -1e-4, 0.0, 5e-5}) {
    b = rest;
    // j and its face point moved by (delta, g, 0): the facet's gap in the mean frame, whose
    // rotation is zero here
    b.j.position += Vec3{strain * kLength, shearGap, 0.0};
    const double normal = kModulus * strain;
    double expected;
    if (normal >= 0.0) {
      const double a = normal / (2.0 * 3e6), s = shear / 8e6;
      expected = a + std::sqrt(a * a + s * s);
    } else {
      expected = std::max((shear - 0.3 * -normal) / 8e6, -normal / 1e8);
    }
    // the facet's gap is in the bodies' mean frame, which the translation leaves: exact to rounding
    EXPECT_NEAR(loadingRatio(b), expected, 1e-9 * expected) << "strain " << strain;
  }
}

// A facet pulled apart in steps of eps_0 / 200 until it counts as broken, its forces (1 - d) of
// the intact one's: the work per face area is G_F (1 - r_b m / (1/2 + m)) within 0.5 % and the
// same for L0 and 2 L0 (the crack band), the damage on the closed form d(lambda) at each step.
TEST(BondSurface3D, ATensionToSeparationDissipatesTheFractureEnergyOfTheFace) {
  const BondFailureParameters p = surfaceParameters();
  const BondFailureConstants c = bondFailureConstants(p);
  for (double restLength : {kLength, 2.0 * kLength}) {
    Bond b = makeBond(BondLaw3DKind::RigidBodySpring, restLength, 6);
    const double peak = p.tensileStrength / kModulus * restLength;  // the gap at the peak [m]
    const double ductility = b.surface.softening.ductility;
    ASSERT_GT(ductility, 1.0);
    ASSERT_EQ(b.surface.softening.strengthScale, 1.0);
    BondFailureState state;
    double work = 0.0, previousForce = 0.0;
    const double step = peak / 200.0;
    bool broken = false;
    for (int n = 1; n < 10000000 && !broken; ++n) {
      Bond at = b;
      at.j.position.x += n * step;
      BondForces3D f;
      BondDeformation3D d;
      evaluateBond3D(at.rest, 0.0, at.i, at.j, &f, &d);
      const double damage = updateBondFailure(c, at.surface.softening, bondFaceStrains3D(at.surface, d), state);
      broken = bondCountsAsBroken(state, c);
      const double lambda = n * step / peak;
      ASSERT_NEAR(damage, softeningDamage(lambda, ductility), 1e-9) << n;
      scaleBondForces3D(1.0 - damage, &f);
      const double force = broken ? 0.0 : -f.forceOnJ.x;
      work += 0.5 * (force + previousForce) * step;
      previousForce = force;
    }
    ASSERT_TRUE(broken);
    const double expected = p.fractureEnergy * (1.0 - p.brokenResidual * ductility / (0.5 + ductility));
    EXPECT_NEAR(work / (kWidth * kHeight), expected, 0.005 * expected) << "L0 = " << restLength;
  }
}

}  // namespace
}  // namespace polycrack

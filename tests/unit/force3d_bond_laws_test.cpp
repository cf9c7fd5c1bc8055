// The bond on a shared face in 3D (force3d/bond_laws3d): one bond's axial, shear, bending and
// torsion response against closed forms, objectivity under small and finite rigid rotations,
// the moment balance of the force pair and the end couples, the tangent against central
// differences, the break rule extended by torsion point by point against the plane rule.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/force3d/bond_laws3d.hpp"
#include "polycrack/force3d/stiffness_rows3d.hpp"
#include "support/bond_material3d.hpp"

namespace polycrack {
namespace {

constexpr double kLength = 0.004;  // L0 [m]
constexpr double kModulus = 30e9;  // [Pa]
// The rest state's rounding: a bond keeps its frames and levers in the bodies' (random) frames, so
// at rest they carry about 1e-16 of rotation and of L0, which the springs turn into forces of
// 1e-16 to 1e-15 of E A (4e-16 measured) and moments of 1e-16 to 1e-15 of the rotational stiffness.
constexpr double kRestRounding = 1e-14;

// A rectangular face b x h (h > b) at the chord's midpoint, normal along the chord x.
BondFace3D rectangleFace(double b, double h) {
  BondFace3D f;
  f.area = b * h;
  f.centroid = {0.5 * kLength, 0.0, 0.0};
  f.normal = {1.0, 0.0, 0.0};
  // the face spans b along y and h along z: about y, int z^2 dA = b h^3 / 12 (the major axis);
  // about z, int y^2 dA = h b^3 / 12 (the minor axis)
  f.minorAxis = {0.0, 0.0, 1.0};
  f.majorAxis = {0.0, -1.0, 0.0};  // (normal, minor, major) = (x, z, -y) right-handed
  f.secondMomentMinor = h * b * b * b / 12.0;
  f.secondMomentMajor = b * h * h * h / 12.0;
  return f;
}

Quaternion randomOrientation(Rng& rng) {
  const Quaternion q{rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5,
                     rng.uniform01() - 0.5};
  return normalized(q);
}
Vec3 randomVector(Rng& rng) { return {rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5}; }

struct Pair {
  BondRest3D rest;
  BondEnd3D i, j;
};

BondMaterial3D material() { return testing::oneBondMaterial3D(); }

// The bond between i at the origin and j at (L0, 0, 0); the bodies' frames are random (the bond
// must not depend on them).
Pair makePair(BondLaw3DKind kind, const BondMaterial3D& m, const BondFace3D& face, std::uint64_t seed) {
  Rng rng(seed);
  Pair p;
  p.i.position = {};
  p.j.position = {kLength, 0.0, 0.0};
  p.i.orientation = randomOrientation(rng);
  p.j.orientation = randomOrientation(rng);
  p.rest =
      makeBondRest3D(kind, m, face, p.i.position, p.i.orientation, 1e-4, p.j.position, p.j.orientation, 2e-4);
  return p;
}

BondForces3D forcesOf(const Pair& p, BondDeformation3D* g = nullptr) {
  BondForces3D f;
  BondDeformation3D local;
  evaluateBond3D(p.rest, 0.0, p.i, p.j, &f, g ? g : &local);
  return f;
}

// Turns body j by the rotation vector w about the point c.
void turnAbout(BondEnd3D* end, Vec3 w, Vec3 c) {
  const double angle = length(w);
  const Quaternion r = quaternionFromAxisAngle((1.0 / angle) * w, angle);
  end->position = c + rotate(r, end->position - c);
  end->orientation = r * end->orientation;
}

void expectNear(Vec3 a, Vec3 b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(BondLaws3D, KindsByName) {
  EXPECT_EQ(bondLaw3DKindFromName("rigid_body_spring"), BondLaw3DKind::RigidBodySpring);
  EXPECT_EQ(bondLaw3DKindFromName("timoshenko"), BondLaw3DKind::Timoshenko);
  EXPECT_FALSE(bondLaw3DKindFromName("beam").has_value());
  for (BondLaw3DKind k : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    EXPECT_EQ(bondLaw3DKindFromName(bondLaw3DKindName(k)), k);
  }
}

// E = E0 (2 + 3 alpha) / (4 + alpha), nu = (1 - alpha) / (4 + alpha): nu 0.2 at alpha 1/6, 0.25 at 0,
// E = E0 and nu = 0 at alpha = 1.
TEST(BondLaws3D, RigidBodySpringElasticConstants) {
  EXPECT_NEAR(rigidBodySpringPoissonRatio(1.0 / 6.0), 0.2, 1e-15);
  EXPECT_EQ(rigidBodySpringPoissonRatio(0.0), 0.25);
  EXPECT_EQ(rigidBodySpringPoissonRatio(1.0), 0.0);
  EXPECT_EQ(rigidBodySpringModulus(kModulus, 1.0), kModulus);
  EXPECT_NEAR(rigidBodySpringModulus(kModulus, 1.0 / 6.0), kModulus * 2.5 / (25.0 / 6.0), 1e-6);
}

// Axial: j moved by delta along the chord: N = E A delta / L0 for both kinds (the facet's gap and
// the chord's elongation are delta exactly), no torque.
TEST(BondLaws3D, AxialResponse) {
  const BondFace3D face = rectangleFace(0.002, 0.003);
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    Pair p = makePair(kind, material(), face, 3);
    const double delta = 1e-7;
    p.j.position.x += delta;
    BondDeformation3D g;
    const BondForces3D f = forcesOf(p, &g);
    const double expected = kModulus * face.area * delta / kLength;
    EXPECT_NEAR(f.forceOnJ.x, -expected, 1e-9 * expected) << bondLaw3DKindName(kind);
    EXPECT_NEAR(f.forceOnJ.y, 0.0, 1e-9 * expected);
    EXPECT_NEAR(f.forceOnJ.z, 0.0, 1e-9 * expected);
    EXPECT_NEAR(length(f.torqueOnJ), 0.0, 1e-9 * expected * kLength);
    EXPECT_NEAR(g.normalStrain, delta / kLength, 1e-9 * delta / kLength);
  }
}

// Torsion, a finite twist theta about the chord: T = G J theta / L0 (Timoshenko, J = I_p) and
// beta E0 I_p theta / L0 (rigid-body spring); the rotation vector's angle is exact for any size.
TEST(BondLaws3D, TorsionResponse) {
  const BondFace3D face = rectangleFace(0.002, 0.003);
  const double polar = face.secondMomentMinor + face.secondMomentMajor;
  const BondMaterial3D m = material();
  for (double theta : {1e-6, 0.3}) {
    for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
      Pair p = makePair(kind, m, face, 4);
      turnAbout(&p.j, {theta, 0.0, 0.0}, p.j.position);
      BondDeformation3D g;
      const BondForces3D f = forcesOf(p, &g);
      const double G = m.modulus / (2.0 * (1.0 + m.poissonRatio));
      const double expected =
          (kind == BondLaw3DKind::Timoshenko ? G : m.rotationRatio * m.modulus) * polar * theta / kLength;
      const double stiffness = expected / theta;
      EXPECT_NEAR(f.torqueOnJ.x, -expected, 1e-12 * expected + kRestRounding * stiffness)
          << bondLaw3DKindName(kind) << " " << theta;
      EXPECT_NEAR(f.torqueOnI.x, expected, 1e-12 * expected + kRestRounding * stiffness);
      EXPECT_NEAR(length(f.forceOnJ), 0.0, 1e-12 * expected / kLength + kRestRounding * kModulus * face.area);
      EXPECT_NEAR(g.twist, theta, 1e-12 * theta + kRestRounding);
    }
  }
}

// The cantilever: i clamped, a transverse tip load P on j's centroid. The tip's displacement and
// rotation of the closed form, imposed, must give the force -P on j and no torque on j:
//   Timoshenko   delta = P L^3 / (3 E I) + P L / (kappa G A),  theta = P L^2 / (2 E I)
//                (the element is exact for an end load; kappa = 0 gives Euler-Bernoulli)
//   facet        delta = P L / (alpha E0 A) + P L^3 / (4 beta E0 I),  theta = P L^2 / (2 beta E0 I)
//                (the shear spring at the face's centroid, half-way, and the rotational spring)
// in both principal planes, at delta / L = 1e-6: the force across to 1e-6 of P (the co-rotational
// element's second-order terms, (delta / L)^2, and the rounding of the rotations, 1e-16 / 1e-6);
// along the chord the elongation delta^2 / 2L loads the axial spring, E A (delta / L)^2 / 2.
TEST(BondLaws3D, CantileverTipLoad) {
  const BondFace3D face = rectangleFace(0.002, 0.003);
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    for (double kappa : {5.0 / 6.0, 0.0}) {
      if (kind == BondLaw3DKind::RigidBodySpring && kappa == 0.0) continue;
      BondMaterial3D m = material();
      m.shearFactor = kappa;
      const double G = m.modulus / (2.0 * (1.0 + m.poissonRatio));
      // deflection along the minor axis bends about the major axis (its moment I_major), and back
      const struct {
        Vec3 deflection, axis;
        double moment;
      } planes[2] = {{face.minorAxis, face.majorAxis, face.secondMomentMajor},
                     {face.majorAxis, -face.minorAxis, face.secondMomentMinor}};
      for (const auto& plane : planes) {
        Pair p = makePair(kind, m, face, 5);
        const double E = m.modulus, A = face.area, I = plane.moment, L = kLength;
        double delta = 0.0, theta = 0.0;
        // the bending axis: a positive rotation about it turns the chord toward +deflection
        const Vec3 bendAxis = cross({1.0, 0.0, 0.0}, plane.deflection);
        const double P = 1e-6 * 3.0 * E * I / (L * L * L) * L;  // delta / L about 1e-6
        if (kind == BondLaw3DKind::Timoshenko) {
          delta = P * L * L * L / (3.0 * E * I) + (kappa > 0.0 ? P * L / (kappa * G * A) : 0.0);
          theta = P * L * L / (2.0 * E * I);
        } else {
          delta = P * L / (m.shearRatio * E * A) + P * L * L * L / (4.0 * m.rotationRatio * E * I);
          theta = P * L * L / (2.0 * m.rotationRatio * E * I);
        }
        p.j.position += delta * plane.deflection;
        const Quaternion r = quaternionFromAxisAngle(bendAxis, theta);
        p.j.orientation = r * p.j.orientation;
        const BondForces3D f = forcesOf(p);
        EXPECT_NEAR(dot(f.forceOnJ, plane.deflection), -P, 1e-6 * P) << bondLaw3DKindName(kind);
        EXPECT_NEAR(dot(f.forceOnJ, bendAxis), 0.0, 1e-6 * P);
        const double slope = delta / L;
        EXPECT_NEAR(f.forceOnJ.x, 0.0, E * A * slope * slope + kRestRounding * E * A);
        expectNear(f.torqueOnJ, {}, 1e-6 * P * L);
        // the clamp's moment about its centroid is P L
        expectNear(f.torqueOnI, P * L * bendAxis, 1e-6 * P * L);
        EXPECT_GT(std::abs(dot(plane.axis, bendAxis)), 0.99);
      }
    }
  }
}

// The facet's shear and bending springs alone: j translated along m_1 (no rotation): force
// -alpha E0 A delta / L0 m_1 at the midpoint P of the face's two material points; j turned about
// the face's centroid by theta about m_2: moment -beta E0 I_2 theta / L0 and no force.
TEST(BondLaws3D, RigidBodySpringShearAndBending) {
  const BondFace3D face = rectangleFace(0.002, 0.003);
  const BondMaterial3D m = material();
  {
    Pair p = makePair(BondLaw3DKind::RigidBodySpring, m, face, 6);
    const double delta = 1e-8;
    p.j.position += delta * face.minorAxis;
    BondDeformation3D g;
    const BondForces3D f = forcesOf(p, &g);
    const double k = m.shearRatio * m.modulus * face.area / kLength;
    const double rounding = kRestRounding * kModulus * face.area;
    expectNear(f.forceOnJ, -k * delta * face.minorAxis, 1e-12 * k * delta + rounding);
    const Vec3 point = face.centroid + 0.5 * delta * face.minorAxis;
    expectNear(f.torqueOnJ, cross(point - p.j.position, f.forceOnJ),
               (1e-12 * k * delta + rounding) * kLength);
    EXPECT_NEAR(g.shearStrain[0], delta / kLength, 1e-10 * delta / kLength);
  }
  {
    Pair p = makePair(BondLaw3DKind::RigidBodySpring, m, face, 7);
    const double theta = 1e-6;
    turnAbout(&p.j, theta * face.majorAxis, face.centroid);
    const BondForces3D f = forcesOf(p);
    const double kr = m.rotationRatio * m.modulus * face.secondMomentMajor / kLength;
    expectNear(f.torqueOnJ, -kr * theta * face.majorAxis, 1e-9 * kr * theta + kRestRounding * kr);
    EXPECT_LT(length(f.forceOnJ), 1e-9 * kr * theta / kLength + kRestRounding * kModulus * face.area);
  }
}

// A deformed bond and the same under a rigid motion of the pair (turn R about a point, and a
// shift): the forces and torques turn with it, F' = R F (1e-10 of |F|), for small and finite turns;
// the pair at rest under any rigid motion feels no force (1e-12 of the force at unit strain).
TEST(BondLaws3D, ObjectivityUnderRigidRotations) {
  Rng rng(11);
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    for (int trial = 0; trial < 20; ++trial) {
      BondFace3D face = rectangleFace(0.002, 0.003);
      face.centroid += 0.0005 * randomVector(rng);  // off the chord
      Pair rest = makePair(kind, material(), face, 100 + static_cast<std::uint64_t>(trial));
      Pair deformed = rest;
      deformed.j.position += 1e-6 * randomVector(rng);
      turnAbout(&deformed.j, 1e-3 * randomVector(rng), deformed.j.position);
      turnAbout(&deformed.i, 1e-3 * randomVector(rng), deformed.i.position);
      const BondForces3D f0 = forcesOf(deformed);
      const double unitForce = kModulus * face.area;  // at strain 1
      for (double angle : {1e-6, 1.0, 2.5, 3.1}) {
        const Vec3 axis = normalized(randomVector(rng));
        const Quaternion r = quaternionFromAxisAngle(axis, angle);
        const Vec3 centre = 0.01 * randomVector(rng), shift = 0.01 * randomVector(rng);
        auto move = [&](BondEnd3D e) {
          e.position = centre + rotate(r, e.position - centre) + shift;
          e.orientation = r * e.orientation;
          return e;
        };
        Pair moved = deformed;
        moved.i = move(deformed.i);
        moved.j = move(deformed.j);
        const BondForces3D f = forcesOf(moved);
        const double scale = length(f0.forceOnJ);
        expectNear(f.forceOnJ, rotate(r, f0.forceOnJ), 1e-10 * scale);
        expectNear(f.torqueOnJ, rotate(r, f0.torqueOnJ), 1e-10 * scale * kLength);
        expectNear(f.torqueOnI, rotate(r, f0.torqueOnI), 1e-10 * scale * kLength);
        Pair still = rest;
        still.i = move(rest.i);
        still.j = move(rest.j);
        const BondForces3D z = forcesOf(still);
        EXPECT_LT(length(z.forceOnJ), 1e-12 * unitForce) << bondLaw3DKindName(kind) << " " << angle;
        EXPECT_LT(length(z.torqueOnJ), 1e-12 * unitForce * kLength);
        EXPECT_LT(length(z.torqueOnI), 1e-12 * unitForce * kLength);
      }
    }
  }
}

// Angular momentum: the force pair's moment cancels the end couples, x_i x F_i + x_j x F_j +
// tau_i + tau_j = 0 (1e-12 of |F| L0), at deformations up to 1e-3 rad and 1e-3 strain.
TEST(BondLaws3D, MomentOfThePairCancelsTheCouples) {
  Rng rng(12);
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    for (int trial = 0; trial < 50; ++trial) {
      BondFace3D face = rectangleFace(0.002, 0.003);
      face.centroid += 0.0005 * randomVector(rng);
      Pair p = makePair(kind, material(), face, 200 + static_cast<std::uint64_t>(trial));
      const Vec3 offset = 0.05 * randomVector(rng);
      p.i.position += offset;
      p.j.position += offset + 4e-6 * randomVector(rng);
      turnAbout(&p.j, 2e-3 * randomVector(rng), p.j.position);
      turnAbout(&p.i, 2e-3 * randomVector(rng), p.i.position);
      const BondForces3D f = forcesOf(p);
      const Vec3 total =
          cross(p.i.position, -f.forceOnJ) + cross(p.j.position, f.forceOnJ) + f.torqueOnI + f.torqueOnJ;
      EXPECT_LT(length(total), 1e-12 * length(f.forceOnJ) * (kLength + length(offset)))
          << bondLaw3DKindName(kind);
    }
  }
}

// The time step's element matrices (force3d/stiffness_rows3d) are the tangent of the forces:
// against central differences of evaluateBond3D (step 1e-7 of L0 and 1e-7 rad), at a rest
// configuration with random frames and an off-chord face, within 1e-6 of the largest entry.
TEST(BondLaws3D, ElementMatrixIsTheTangent) {
  Rng rng(13);
  for (BondLaw3DKind kind : {BondLaw3DKind::RigidBodySpring, BondLaw3DKind::Timoshenko}) {
    BondFace3D face = rectangleFace(0.002, 0.003);
    face.centroid += 0.0005 * randomVector(rng);
    const Pair p = makePair(kind, material(), face, 300);
    ElementMatrix3D k, c;
    bondElementMatrices3D(p.rest, 1e5, p.i, p.j, &k, &c);
    double largest = 0.0, largestForce = 0.0, largestTorque = 0.0;
    for (double v : k.entry) largest = std::max(largest, std::abs(v));
    for (int col = 0; col < 12; ++col) {
      const double h = col % 6 < 3 ? 1e-7 * kLength : 1e-7;
      Pair plus = p, minus = p;
      auto perturb = [&](Pair* q, double s) {
        BondEnd3D* end = col < 6 ? &q->i : &q->j;
        const int d = col % 3;
        Vec3 step{d == 0 ? s * h : 0.0, d == 1 ? s * h : 0.0, d == 2 ? s * h : 0.0};
        if (col % 6 < 3)
          end->position += step;
        else
          turnAbout(end, step, end->position);
      };
      perturb(&plus, 1.0);
      perturb(&minus, -1.0);
      const BondForces3D fp = forcesOf(plus), fm = forcesOf(minus);
      // generalised forces (F_i, tau_i, F_j, tau_j); K = -d(force)/dq
      const Vec3 dFi = (-1.0 / (2.0 * h)) * ((-fp.forceOnJ) - (-fm.forceOnJ));
      const Vec3 dTi = (-1.0 / (2.0 * h)) * (fp.torqueOnI - fm.torqueOnI);
      const Vec3 dFj = (-1.0 / (2.0 * h)) * (fp.forceOnJ - fm.forceOnJ);
      const Vec3 dTj = (-1.0 / (2.0 * h)) * (fp.torqueOnJ - fm.torqueOnJ);
      const Vec3 column[4] = {dFi, dTi, dFj, dTj};
      for (int block = 0; block < 4; ++block) {
        const double got[3] = {column[block].x, column[block].y, column[block].z};
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(k(3 * block + r, col), got[r], 1e-6 * largest)
              << bondLaw3DKindName(kind) << " row " << 3 * block + r << " col " << col;
        }
      }
      largestForce = std::max(largestForce, length(dFj));
      largestTorque = std::max(largestTorque, length(dTj));
    }
    EXPECT_GT(largestForce, 0.0);
    EXPECT_GT(largestTorque, 0.0);
    // symmetric
    for (int r = 0; r < 12; ++r) {
      for (int col = 0; col < 12; ++col) EXPECT_NEAR(k(r, col), k(col, r), 1e-12 * largest);
    }
  }
}

// The break rule extended by torsion: with no twist and bending about one axis it decides as the
// plane rule (force/bond_forces beamReachesBreakRule), point by point on a grid through the limit;
// twist counts against its own limit.
TEST(BondLaws3D, BreakRulePointByPoint) {
  const double epsMax = 0.003, thMax = 0.004, twMax = 0.005;
  int broken = 0, intact = 0;
  for (int a = -4; a <= 44; ++a) {
    for (int t = -42; t <= 42; ++t) {
      const double eps = epsMax * 0.025 * a;
      const double th = thMax * 0.025 * t;
      for (int which = 0; which < 4; ++which) {
        BondDeformation3D g;
        g.normalStrain = eps;
        // the larger end rotation on either end, about either axis
        double* slot = which == 0   ? &g.bendingI[0]
                       : which == 1 ? &g.bendingI[1]
                       : which == 2 ? &g.bendingJ[0]
                                    : &g.bendingJ[1];
        *slot = th;
        const double other = 0.5 * th;
        (which < 2 ? g.bendingJ : g.bendingI)[which % 2] = other;
        const bool plane =
            beamReachesBreakRule(eps, which < 2 ? th : other, which < 2 ? other : th, epsMax, thMax);
        EXPECT_EQ(bondReachesBreakRule3D(g, epsMax, thMax, twMax), plane) << eps << " " << th;
        if (plane) {
          ++broken;
        } else {
          ++intact;
        }
      }
    }
  }
  EXPECT_GT(broken, 1000);
  EXPECT_GT(intact, 1000);
  // bending about both axes counts by its length; twist by its own limit
  BondDeformation3D g;
  g.bendingI[0] = 0.6 * thMax;
  g.bendingI[1] = 0.8 * thMax;  // |th| = thMax
  EXPECT_TRUE(bondReachesBreakRule3D(g, epsMax, thMax, twMax));
  g.bendingI[1] = 0.79 * thMax;
  EXPECT_FALSE(bondReachesBreakRule3D(g, epsMax, thMax, twMax));
  BondDeformation3D t;
  t.twist = -twMax;
  EXPECT_TRUE(bondReachesBreakRule3D(t, epsMax, thMax, twMax));
  t.twist = -0.99 * twMax;
  EXPECT_FALSE(bondReachesBreakRule3D(t, epsMax, thMax, twMax));
  t.normalStrain = 0.2 * epsMax;  // 0.04 + 0.97
  t.twist = 0.97 * twMax;
  EXPECT_TRUE(bondReachesBreakRule3D(t, epsMax, thMax, twMax));
  t.twist = 0.95 * twMax;  // 0.04 + 0.95
  EXPECT_FALSE(bondReachesBreakRule3D(t, epsMax, thMax, twMax));
  t.twist = 0.97 * twMax;
  t.normalStrain = -0.5;  // compression does not count
  EXPECT_FALSE(bondReachesBreakRule3D(t, epsMax, thMax, twMax));
}

}  // namespace
}  // namespace polycrack

// The overlap-volume contact law in 3D (force3d/contact_law3d.hpp): the force and torques of a
// pressed pair of boxes against the closed form of their overlap, Newton's third law and zero net
// torque, the Coulomb cap, the tangential spring turning with the contact plane, the contact with
// a rig body, and the reduction to the plane law for extruded prisms.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/force/contact_law.hpp"
#include "polycrack/force3d/contact_law3d.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/geometry3d/polyhedron_clip.hpp"
#include "polycrack/geometry3d/polyhedron_overlap.hpp"

namespace polycrack {
namespace {

void expectNear(Vec3 a, Vec3 b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

ContactLaw3D law() {
  ContactLaw3D l;
  l.stiffness = 4.4e9;
  l.normalDamping = 1e5;
  l.tangentialDamping = 1e5;
  return l;
}

// a = [0, s]^3 and b = [s - delta, 2 s - delta] x [-0.3 s, 0.7 s] x [0.2 s, 1.2 s]: the overlap is
// the box [s - delta, s] x [0, 0.7 s] x [0.2 s, s], volume 0.56 s^2 delta, centroid
// (s - delta / 2, 0.35 s, 0.6 s); b's faces inside a are its -x face (area 0.56 s^2), its +y face
// (0.8 s delta) and its -z face (0.7 s delta), so S = (-0.56 s^2, 0.8 s delta, -0.7 s delta) and
// the normal n = -S / |S| from a to b.
struct PressedBoxes {
  double s = 0.01, delta = 2e-5;
  ConvexPolyhedron a = makeBox({0.0, 0.0, 0.0}, {s, s, s});
  ConvexPolyhedron b = makeBox({s - delta, -0.3 * s, 0.2 * s}, {2.0 * s - delta, 0.7 * s, 1.2 * s});
  PressedBoxes() {
    updateBoundingSphere(&a);
    updateBoundingSphere(&b);
  }
  double volume() const { return 0.56 * s * s * delta; }
  Vec3 centroid() const { return {s - 0.5 * delta, 0.35 * s, 0.6 * s}; }
  Vec3 normal() const { return normalized(Vec3{0.56 * s * s, -0.8 * s * delta, 0.7 * s * delta}); }
};

TEST(ContactLaw3D, PressedBoxesAgainstTheClosedForm) {
  const PressedBoxes boxes;
  PolyhedronOverlap o;
  ASSERT_TRUE(intersectPolyhedra(boxes.a, boxes.b, &o));
  EXPECT_NEAR(o.volume, boxes.volume(), 1e-12 * boxes.volume());
  expectNear(o.centroid, boxes.centroid(), 1e-14);
  expectNear(o.normal, boxes.normal(), 1e-13);

  ContactLaw3D l = law();
  l.tangentialDamping = 1e3;  // below the Coulomb cap at these speeds
  const double rA = equivalentRadius3D(boxes.s * boxes.s * boxes.s), rB = rA;
  const double lc = characteristicLength3D(rA, rB);
  const double mA = 2.4, mB = 2.4, mRed = mA * mB / (mA + mB);
  const BodyMotion3D a{{0.5 * boxes.s, 0.5 * boxes.s, 0.5 * boxes.s}, {0.01, 0.0, -0.02}, {1.0, -2.0, 0.5}};
  const BodyMotion3D b{
      {1.5 * boxes.s - boxes.delta, 0.2 * boxes.s, 0.7 * boxes.s}, {-0.03, 0.01, 0.0}, {0.0, 3.0, 1.0}};
  const double mu = 0.3;
  const PairForce3D f = contactPair3D(l, o.volume, o.centroid, o.normal, lc, mRed, a, b, mu, 1e-8, nullptr);

  // the closed form: v at c, F_n, the viscous tangential force (below the cap here)
  const Vec3 c = boxes.centroid(), n = boxes.normal();
  const Vec3 v = (b.velocity + cross(b.angularVelocity, c - b.position)) -
                 (a.velocity + cross(a.angularVelocity, c - a.position));
  const double fn = l.stiffness * boxes.volume() / lc - mRed * l.normalDamping * dot(v, n);
  const Vec3 vt = v - dot(v, n) * n;
  ASSERT_LT(mRed * l.tangentialDamping * length(vt), mu * std::abs(fn));
  const Vec3 expected = fn * n - (mRed * l.tangentialDamping) * vt;
  const double scale = length(expected);
  expectNear(f.forceOnB, expected, 1e-11 * scale);
  expectNear(f.torqueOnB, cross(c - b.position, expected), 1e-11 * scale * boxes.s);
  expectNear(f.torqueOnA, cross(c - a.position, -expected), 1e-11 * scale * boxes.s);
  EXPECT_NEAR(l.stiffness * boxes.volume() / lc, 4.4e9 * 0.56e-4 * 2e-5 / lc, 1e-6);
}

// Newton's third law holds by construction (one force, opposite on a); the torques about the
// contact point cancel, so the pair's total torque about any point is zero: random rotated
// polyhedra pressed into each other, 1e-12 of |F| |x|.
TEST(ContactLaw3D, ZeroNetTorque) {
  Rng rng(5);
  const ContactLaw3D l = law();
  int pressed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double s = 0.01;
    const Matrix3 ra = Matrix3::fromAxisAngle(normalized(Vec3{rng.uniform01(), rng.uniform01(), 0.3}),
                                              6.0 * rng.uniform01());
    const Matrix3 rb = Matrix3::fromAxisAngle(normalized(Vec3{0.2, rng.uniform01(), rng.uniform01()}),
                                              6.0 * rng.uniform01());
    Vec3 ca, cb;
    const PolyhedronShape shape =
        makePolyhedronShape(makeBox({-0.5 * s, -0.4 * s, -0.3 * s}, {0.5 * s, 0.4 * s, 0.3 * s}), &ca);
    ConvexPolyhedron a, b;
    const Vec3 xa{0.02, 0.03, -0.01};
    const Vec3 xb = xa + Vec3{0.8 * s * rng.uniform01(), 0.6 * s * rng.uniform01(), 0.5 * s};
    placeShape(shape, xa, ra, &a);
    placeShape(shape, xb, rb, &b);
    PolyhedronOverlap o;
    if (!intersectPolyhedra(a, b, &o)) continue;
    ++pressed;
    const BodyMotion3D ma{xa, {0.1, 0.0, 0.0}, {0.0, 5.0, 0.0}};
    const BodyMotion3D mb{xb, {0.0, -0.1, 0.2}, {1.0, 0.0, -3.0}};
    ShearSpring3D spring{{1e-7, -2e-7, 0.0}};
    ContactLaw3D withSpring = l;
    withSpring.shearStiffness = 1e6;
    for (const ContactLaw3D& law3 : {l, withSpring}) {
      const PairForce3D f =
          contactPair3D(law3, o.volume, o.centroid, o.normal, 0.01, 1.0, ma, mb, 0.4, 1e-7, &spring);
      const Vec3 total = cross(xa, -f.forceOnB) + cross(xb, f.forceOnB) + f.torqueOnA + f.torqueOnB;
      EXPECT_LT(length(total), 1e-12 * length(f.forceOnB) * (length(xa) + length(xb)));
      // about the contact point: each torque is the lever of its own force
      EXPECT_LT(length(f.torqueOnA + cross(xa - o.centroid, -f.forceOnB)), 1e-12 * length(f.forceOnB) * s);
    }
  }
  EXPECT_GT(pressed, 100);
}

// The Coulomb cap: a fast slide puts |F_t| on mu |F_n| exactly (to rounding), along -v_t; a slow
// one keeps the viscous force; mu = 0 leaves the normal force alone.
TEST(ContactLaw3D, CoulombCap) {
  const ContactLaw3D l = law();
  const Vec3 n = normalized(Vec3{1.0, 2.0, -0.5});
  const Vec3 t = normalized(cross(n, {0.0, 0.0, 1.0}));
  const double volume = 1e-10, lc = 0.01, mRed = 0.5, mu = 0.3;
  const double fnElastic = l.stiffness * volume / lc;
  for (double speed : {1e-4, 1.0, 100.0}) {
    const Vec3 v = speed * t;
    const Vec3 f = contactForce3D(l, volume, n, lc, mRed, v, mu, 1e-8, nullptr);
    const double fn = dot(f, n);
    EXPECT_NEAR(fn, fnElastic, 1e-12 * fnElastic);
    const Vec3 ft = f - fn * n;
    const double viscous = mRed * l.tangentialDamping * speed;
    const double expected = std::min(viscous, mu * fnElastic);
    EXPECT_NEAR(length(ft), expected, 1e-12 * expected) << speed;
    EXPECT_NEAR(dot(ft, t), -expected, 1e-12 * expected);
  }
  EXPECT_GT(mRed * l.tangentialDamping * 100.0, mu * fnElastic);  // the fast slide is capped
  const Vec3 f0 = contactForce3D(l, volume, n, lc, mRed, 100.0 * t, 0.0, 1e-8, nullptr);
  expectNear(f0, fnElastic * n, 1e-12 * fnElastic);
}

// The tangential spring: sticking, xi grows by v_t dt and F_t = -k_s xi - m gamma_t v_t; past the
// cap the contact slides with |F_t| = mu |F_n| and xi is reset to it; when the contact plane
// turns, xi is turned into it with its length kept.
TEST(ContactLaw3D, ShearSpringSticksSlidesAndTurns) {
  ContactLaw3D l = law();
  l.tangentialDamping = 0.0;
  l.shearStiffness = 2e6;  // [N/m]
  const Vec3 n{0.0, 0.0, 1.0};
  const double volume = 1e-10, lc = 0.01, mu = 0.5, dt = 1e-6;
  const double fn = l.stiffness * volume / lc;  // 44 N
  ShearSpring3D spring;
  const Vec3 v{0.3, 0.4, 0.0};  // 0.5 m/s
  int stuck = 0;
  for (int step = 1; step <= 100; ++step) {
    const Vec3 f = contactForce3D(l, volume, n, lc, 1.0, v, mu, dt, &spring);
    const Vec3 ft = f - dot(f, n) * n;
    const double xiFree = 0.5 * dt * step;
    if (l.shearStiffness * xiFree <= mu * fn) {
      ++stuck;
      EXPECT_NEAR(length(spring.elongation), xiFree, 1e-12 * xiFree);
      expectNear(ft, -l.shearStiffness * spring.elongation, 1e-9 * length(ft));
    } else {
      EXPECT_NEAR(length(ft), mu * fn, 1e-12 * fn);
      EXPECT_NEAR(length(spring.elongation), mu * fn / l.shearStiffness, 1e-12);
    }
    expectNear(f - ft, fn * n, 1e-12 * fn);
  }
  EXPECT_GT(stuck, 10);
  EXPECT_LT(stuck, 100);
  // turn the plane by 30 degrees about x: xi keeps its length and lies in the new plane
  const double before = length(spring.elongation);
  const Vec3 turned = normalized(Vec3{0.0, -std::sin(M_PI / 6.0), std::cos(M_PI / 6.0)});
  ShearSpring3D copy = spring;
  contactForce3D(l, volume, turned, lc, 1.0, {}, 10.0, dt, &copy);
  EXPECT_NEAR(length(copy.elongation), before, 1e-15);
  EXPECT_NEAR(dot(copy.elongation, turned), 0.0, 1e-18);
}

// A particle against a rig body (a platen): m_red is the particle's mass, l = 2 r; the force on the
// particle is the opposite of what the law gives the body, the torque its lever about the centroid.
TEST(ContactLaw3D, RigBodyContact) {
  const ContactLaw3D l = law();
  const double mass = 0.2, r = 0.003, volume = 2e-11;
  const Vec3 c{0.001, 0.1, 0.0005}, n{0.0, 1.0, 0.0};
  const BodyMotion3D particle{{0.0, 0.098, 0.0}, {0.0, 0.01, 0.0}, {0.0, 0.0, 0.0}};
  const Vec3 platen{0.0, -0.1, 0.0};
  Vec3 torque;
  const Vec3 f = bodyContact3D(l, volume, c, n, characteristicLengthBody3D(r), mass, particle, platen, 0.1,
                               1e-8, nullptr, &torque);
  const double vn = -0.1 - 0.01;
  const double fn = l.stiffness * volume / (2.0 * r) - mass * l.normalDamping * vn;
  expectNear(f, -fn * n, 1e-12 * fn);
  expectNear(torque, cross(c - particle.position, f), 1e-12 * fn * 0.003);
}

// An extruded prism: a convex polygon times [0, d]. Built from a box by the polygon's edge planes.
ConvexPolyhedron prism(const ConvexPolygon& polygon, double d) {
  ConvexPolyhedron p = makeBox({-1.0, -1.0, 0.0}, {1.0, 1.0, d});
  for (int k = 0; k < polygon.count; ++k) {
    const Vec2 a = polygon[k], b = polygon[(k + 1) % polygon.count];
    const Vec2 edge = b - a;
    const Vec3 normal = normalized(Vec3{edge.y, -edge.x, 0.0});
    cutByPlane(&p, normal, dot(normal, Vec3{a.x, a.y, 0.0}), static_cast<std::uint16_t>(10 + k));
  }
  updateBoundingSphere(&p);
  return p;
}

ConvexPolygon randomPolygon(Rng& rng, Vec2 centre, double radius) {
  ConvexPolygon p;
  const int n = 5 + static_cast<int>(rng.uniform01() * 4.0);
  const double phase = rng.uniform01();
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * M_PI * (k + phase + 0.3 * rng.uniform01()) / n;
    p.push(centre + radius * Vec2{std::cos(angle), std::sin(angle)});
  }
  return p;
}

// One layer of extruded plane cells between frictionless faces: the overlap of two prisms of
// thickness d is the plane overlap times d, its end faces lie on planes of both (left out of the
// area vector), so the 3D normal is the plane one. With the plane's characteristic length the 3D
// law gives the plane force k d A / l and its damping, to the rounding of the two clips (1e-10 of
// |F| asserted; 4e-15 typical). The point differs: the plane law acts at the contact line's
// midpoint m, the 3D law at the overlap's centroid c (Tillemans and Herrmann's choice), so the
// torques about z differ by exactly ((c - m) x F)_z: zero where the overlap is symmetric about the
// normal through m, otherwise of the order of F times the overlap's depth (measured below).
TEST(ContactLaw3D, ExtrudedPrismsReduceToThePlaneLaw) {
  Rng rng(9);
  const double d = 0.1, r = 0.003;
  ContactLaw lawPlane;
  lawPlane.stiffness = 4.4e9;
  lawPlane.thickness = d;
  lawPlane.normalDamping = 1e5;
  lawPlane.tangentialDamping = 1e5;
  lawPlane.friction = 0.3;
  ContactLaw3D law3 = law();
  int compared = 0;
  double largestForceError = 0.0, largestLever = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const ConvexPolygon p = randomPolygon(rng, {0.01, 0.02}, r);
    const Vec2 offset = (1.7 * r) * Vec2{std::cos(6.0 * rng.uniform01()), std::sin(6.0 * rng.uniform01())};
    const ConvexPolygon q = randomPolygon(rng, Vec2{0.01, 0.02} + offset, r);
    ContactGeometry g;
    if (!intersectConvex(p, q, &g)) continue;
    if (g.area < 1e-4 * r * r) continue;  // not the slivers: the clips' rounding, not the law
    PolyhedronOverlap o;
    ASSERT_TRUE(intersectPolyhedra(prism(p, d), prism(q, d), &o));
    ++compared;
    EXPECT_NEAR(o.volume, g.area * d, 1e-10 * g.area * d);
    EXPECT_NEAR(o.normal.x, g.normal.x, 1e-9);
    EXPECT_NEAR(o.normal.y, g.normal.y, 1e-9);
    EXPECT_EQ(o.normal.z, 0.0);
    const double lc = characteristicLength(r, r);
    const Vec2 v2{0.01 * rng.uniform01(), -0.02 * rng.uniform01()};
    const Vec2 plane = contactForce(lawPlane, g.area, g.normal, lc, 0.5, v2, lawPlane.friction);
    const Vec3 f3 = contactForce3D(law3, o.volume, o.normal, lc, 0.5, {v2.x, v2.y, 0.0}, lawPlane.friction,
                                   1e-8, nullptr);
    const double scale = length(plane);
    largestForceError =
        std::max(largestForceError, length(Vec3{f3.x - plane.x, f3.y - plane.y, f3.z}) / scale);
    EXPECT_NEAR(f3.x, plane.x, 1e-9 * scale);
    EXPECT_NEAR(f3.y, plane.y, 1e-9 * scale);
    EXPECT_EQ(f3.z, 0.0);
    EXPECT_NEAR(o.centroid.z, 0.5 * d, 1e-15);
    // the point: the torques about z differ by the lever (c - m) x F
    const Vec2 lever{o.centroid.x - g.point.x, o.centroid.y - g.point.y};
    largestLever = std::max(largestLever, std::abs(cross(lever, g.normal)) / r);
  }
  EXPECT_GT(compared, 100);
  std::printf(
      "extruded prisms: %d pairs, force within %.2g relative, centroid off the contact line's "
      "midpoint across the normal by up to %.3g r\n",
      compared, largestForceError, largestLever);
}

}  // namespace
}  // namespace polycrack

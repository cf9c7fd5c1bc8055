// The contact kinds' rows of the time-step bound (force/particle_contact.hpp,
// force/body_contact.hpp ...Rows) against the kinds' own evaluation (...::evaluate): each row is
// the derivative of the evaluated force, taken here by central differences of evaluate on the
// overlap of two squares (side a, pressed along x: A = a delta, so dA/d delta = a, the contact
// line's length w of the rows): the normal spring dF_n / d delta, the dampers -dF / dv along the
// normal and the tangent, the body's tangential spring -dF_t / d xi. The derivative of a force
// that is linear in the varied quantity is exact up to rounding: relative tolerance 1e-7 (steps
// 1e-2 of the value; the forces' rounding, 1e-16 relative, over the step's 1e-2, is 1e-14).
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/force/contact_kinds.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/model/system.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kSide = 0.01;          // a [m]
constexpr double kThickness = 0.1;      // d [m]
constexpr double kDensity = 2400.0;     // [kg/m^3]
constexpr double kOverlap = 1.0e-4;     // delta [m]
constexpr double kTolerance = 1e-7;     // relative

// Two squares of side a, the second delta to the right of touching, or one square (particle 0)
// on a wall delta below touching; the laws' constants of a cube run's order.
System twoSquares(double secondDensity = kDensity) {
  System s;
  s.thickness = kThickness;
  s.contactLaw = {2.0e10, kThickness, 3.0e4, 2.0e4, 1.0e3};  // k, d, gamma_n, gamma_t, mu (no cap)
  addParticle(s, testing::rectangle({0.0, 0.0}, kSide, kSide), kDensity);
  addParticle(s, testing::rectangle({kSide - kOverlap, 0.0}, kSide, kSide), secondDensity);
  return s;
}

// The pair (0, 1)'s slot with particle 1 at x = a - delta and velocity v1, evaluated by its kind.
ContactSlot pairSlot(System& s, double overlap, Vec2 velocity) {
  s.position[1] = {kSide - overlap, 0.0};
  s.velocity[1] = velocity;
  ContactGeometry g;
  ContactSlot c;
  const ConvexPolygon first = testing::rectangle(s.position[0], kSide, kSide);
  c.active = intersectConvex(first, testing::rectangle(s.position[1], kSide, kSide), &g);
  EXPECT_TRUE(c.active);
  c.area = g.area;
  c.normal = g.normal;
  c.point = g.point;
  ParticleContact::evaluate(s, 0, 1, &c);
  return c;
}

// The wall's slot against particle 0 with the wall's top delta above the square's bottom, the
// particle's velocity v0, evaluated by the body kind.
ContactSlot bodySlot(System& s, double overlap, Vec2 velocity) {
  Body& wall = s.bodies[0];
  wall.polygon = testing::rectangle({0.0, -0.5 * kSide - 0.05 + overlap}, 1.0, 0.1);
  s.velocity[0] = velocity;
  ContactGeometry g;
  ContactSlot c;
  c.active = intersectConvex(wall.polygon, testing::rectangle(s.position[0], kSide, kSide), &g);
  EXPECT_TRUE(c.active);
  c.area = g.area;
  c.normal = g.normal;
  c.point = g.point;
  BodyContact::evaluate(s, wall, 0, &c);
  return c;
}

double relativeError(double value, double expected) { return std::abs(value - expected) / std::abs(expected); }

// (f(x + h) - f(x - h)) / (2 h): the derivative of f at x.
template <class F>
double centralDifference(F&& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

// The derivatives of a slot's force at the overlap delta: dF_n / d delta, and -dF / dv along the
// normal and along the tangent (the velocity of the slot's second body).
struct ForceDerivatives {
  double normalStiffness, normalDamper, tangentialDamper;
};
template <class Slot>
ForceDerivatives derivativesOf(Slot&& slot) {
  const Vec2 n = slot(kOverlap, Vec2{}).normal, t = perp(n);
  const double v = 1.0e-3;  // [m/s]
  auto normalForce = [&](double overlap) { return dot(slot(overlap, Vec2{}).force, n); };
  auto normalAt = [&](double speed) { return dot(slot(kOverlap, speed * n).force, n); };
  auto tangentialAt = [&](double speed) { return dot(slot(kOverlap, speed * t).force, t); };
  return {centralDifference(normalForce, kOverlap, 0.01 * kOverlap), -centralDifference(normalAt, 0.0, v),
          -centralDifference(tangentialAt, 0.0, v)};
}

TEST(ContactKinds, ParticlePairRowsAreTheDerivativesOfItsForce) {
  System s = twoSquares(2.0 * kDensity);  // unequal masses: m_red is not m / 2
  EXPECT_NEAR(pairSlot(s, kOverlap, {}).normal.x, 1.0, 1e-15);
  const ContactRows rows = ParticleContact::pairRows(s, 0, 1, kSide);
  const ForceDerivatives d = derivativesOf([&](double overlap, Vec2 v) { return pairSlot(s, overlap, v); });
  EXPECT_LT(relativeError(d.normalStiffness, rows.normalStiffness), kTolerance)
      << d.normalStiffness << " vs " << rows.normalStiffness;
  EXPECT_LT(relativeError(d.normalDamper, rows.normalDamper), kTolerance) << d.normalDamper << " vs " << rows.normalDamper;
  EXPECT_LT(relativeError(d.tangentialDamper, rows.tangentialDamper), kTolerance)
      << d.tangentialDamper << " vs " << rows.tangentialDamper;
  EXPECT_EQ(rows.tangentialSpring, 0.0);  // the particles' law has no tangential spring
}

TEST(ContactKinds, ParticleFreeEdgeRowsAreThoseOfAPartnerLikeItself) {
  System s = twoSquares();  // two equal squares: the free edge's partner is particle 1
  const ContactRows rows = ParticleContact::freeEdgeRows(s, 0, kSide);
  const ForceDerivatives d = derivativesOf([&](double overlap, Vec2 v) { return pairSlot(s, overlap, v); });
  EXPECT_LT(relativeError(d.normalStiffness, rows.normalStiffness), kTolerance)
      << d.normalStiffness << " vs " << rows.normalStiffness;
  EXPECT_LT(relativeError(d.normalDamper, rows.normalDamper), kTolerance);
  EXPECT_LT(relativeError(d.tangentialDamper, rows.tangentialDamper), kTolerance);
}

TEST(ContactKinds, BodyRowsAreItsSpringAndItsNormalRowsAreBoundByTheFreeEdge) {
  System s = twoSquares();
  s.bodies.push_back(testing::wall(testing::rectangle({0.0, -1.0}, 1.0, 0.1), 1.0e3));
  s.bodies[0].shearStiffness = 5.0e9;  // k_s [Pa]
  BodyContact::prepareHistory(s);
  s.stepCount = 10;
  const ContactRows rows = BodyContact::freeEdgeRows(s, 0, kSide);
  const Vec2 n = bodySlot(s, kOverlap, {}).normal, t = perp(n);
  EXPECT_NEAR(n.y, 1.0, 1e-15);
  // the tangential spring: the history's elongation xi along t, kept from the step before
  auto tangentialForce = [&](double elongation) {
    BodyShearHistory& history = s.bodies[0].shearHistory[0];
    history.step = s.stepCount - 1;
    history.after.elongation = elongation * t;
    return dot(bodySlot(s, kOverlap, {}).force, t);
  };
  const double xi = 1.0e-9;  // [m]: k_s d xi = 0.5 N, far below the Coulomb cap
  const double spring = -centralDifference(tangentialForce, xi, 0.01 * xi);
  EXPECT_LT(relativeError(spring, rows.tangentialSpring), kTolerance) << spring << " vs " << rows.tangentialSpring;
  EXPECT_EQ(rows.normalStiffness, 0.0);
  EXPECT_EQ(rows.normalDamper, 0.0);
  // the normal spring and dampers of the rigid partner, which the free edge's mirrored partner
  // bounds: the same spring, and half the dampers (each counted twice in the mirrored rows)
  s.bodies[0].shearStiffness = 0.0;
  const ContactRows edge = ParticleContact::freeEdgeRows(s, 0, kSide);
  const ForceDerivatives d = derivativesOf([&](double overlap, Vec2 v) { return bodySlot(s, overlap, v); });
  EXPECT_LT(relativeError(d.normalStiffness, edge.normalStiffness), kTolerance)
      << d.normalStiffness << " vs " << edge.normalStiffness;
  EXPECT_LT(relativeError(d.normalDamper, 2.0 * edge.normalDamper), kTolerance);
  EXPECT_LT(relativeError(d.tangentialDamper, 2.0 * edge.tangentialDamper), kTolerance);
}

TEST(ContactKinds, TheDeferralAsksEveryKindsIncidence) {
  // The registry's incidence is the pairs' (the bodies defer nothing): particle 2's lowest pair
  // partner is 0, so a range starting at 1 must defer it and one starting at 0 need not.
  StepWorkspace w;
  w.neighbours.lowestFirst = {0, 0, 0};
  EXPECT_TRUE(ContactKinds::partnersFrom(w, 2, 0));
  EXPECT_FALSE(ContactKinds::partnersFrom(w, 2, 1));
  EXPECT_TRUE(BodyContact::partnersFrom(w, 2, 2));
  w.neighbours.lowestFirst = {0, 1, 2};
  EXPECT_TRUE(ContactKinds::partnersFrom(w, 2, 2));
}

}  // namespace
}  // namespace polycrack

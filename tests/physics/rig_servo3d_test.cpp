// The 3D rig's servo bodies (sim3d/ RigControl3D::Servo, sim3d/step3d updateRigBodyControls3D, the
// plane bodies' law model/body.hpp servoSpeed):
//  - two servo platens squeezing a free elastic box along x reach their target force F_0 = p A
//    (p = 2 MPa) within 0.5 % (the biaxial rig's confinement tolerance), from rest, in sixty
//    relaxation times tau of experiments/biaxial confiningServo (measured: 3.5 % above the target
//    after 10 tau, 1.7 % after 20, 0.3 % after 40, 0.04 % after 60: the damped lattice creeps back
//    from the first overshoot of its contacts more slowly than the servo relaxes; the loop's gain
//    per step dt / tau below 0.2), and the specimen stays put (the two platens push alike: its x momentum
//    within 1e-3 of F_0 tau); a follower (the proportional loading) is tested through the run
//    (tests/regression/multiaxial3d_run_slow_test.cpp);
//  - a resume bit for bit: the state saved after some steps and loaded into a fresh System of
//    the same specimen continues with the same bytes; the servos' filters are state (a compare
//    names them) and their settings constants (the fingerprint sees the gain);
//  - a body at a prescribed velocity carries no servo data: two Systems that differ only in the
//    unused servo settings of their velocity bodies have the same fingerprint and the same state
//    bytes, and a servo System's state is longer by exactly the servos' filters (the checkpoint
//    of a compression run keeps its format).
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/experiments/biaxial.hpp"
#include "support/system3d_specimen.hpp"

namespace polycrack {
namespace {

constexpr double kPressure = 2e6;     // [Pa]
constexpr double kModulus = 30e9;     // E_b [Pa]
constexpr double kDensity = 2400.0;   // [kg/m^3]
constexpr double kSpeed = 0.5;        // the servos' loading speed, which caps them at 100x [m/s]

struct Rig {
  Specimen3D specimen;
  double area = 0.0, width = 0.0;  // the x face [m^2], the extent along x [m]
};

Rig makeRig() {
  Rig rig;
  rig.specimen = generateSpecimen3D(testing::boxSpecimen3D(0.02, 0.02, 0.02, 0.005, 7));
  const Vec3 size = rig.specimen.outline.hi - rig.specimen.outline.lo;
  rig.area = size.y * size.z;
  rig.width = size.x;
  return rig;
}

System3DParameters damped() {
  System3DParameters p = testing::concrete3D(BondLaw3DKind::RigidBodySpring);
  p.bondDamping = 1e5;  // the examples' bonds.damping [1/s], so that the box settles
  p.contact.normalDamping = 1e5;
  return p;
}

// Two platens on the x faces: servos on their reaction with target `target` [N] (the second
// following the first with `ratio` when ratio > 0).
std::vector<RigBody3DSpec> servoPair(const Rig& rig, double target, double ratio) {
  const Vec3 lo = rig.specimen.outline.lo, hi = rig.specimen.outline.hi;
  const double t = 0.5 * rig.width;
  RigBody3DSpec low;
  low.name = "lateral_x_low";
  low.lo = {lo.x - t, lo.y - t, lo.z - t};
  low.hi = {lo.x, hi.y + t, hi.z + t};
  low.law = {kModulus, 1e5, 0.0, 0.0};
  low.control = RigControl3D::Servo;
  low.axis = {1.0, 0.0, 0.0};
  low.servo = confiningServo(kModulus * rig.area / rig.width, rig.width, kModulus, kDensity, kSpeed);
  low.servo.targetForce = target;
  RigBody3DSpec high = low;
  high.name = "lateral_x_high";
  high.lo = {hi.x, lo.y - t, lo.z - t};
  high.hi = {hi.x + t, hi.y + t, hi.z + t};
  high.axis = {-1.0, 0.0, 0.0};
  if (ratio > 0.0) {
    high.servo.targetForce = 0.0;
    high.servo.follow = 0;
    high.servo.followRatio = ratio;
  }
  return {low, high};
}

double axialForce(const System3D& s, std::size_t body) {
  return -dot(s.state.bodies[body].reaction, s.constants.bodySpec[body].axis);
}

double tauOf(const Rig& rig) { return 0.25 * rig.width / std::sqrt(kModulus / kDensity); }

void runFor(System3D& s, double seconds) {
  const auto steps = static_cast<std::int64_t>(std::ceil(seconds / s.state.timeStep));
  for (std::int64_t k = 0; k < steps; ++k) step3D(s);
}

TEST(RigServo3D, PressesAFreeElasticBoxToItsTargetForce) {
  const Rig rig = makeRig();
  const double target = kPressure * rig.area;
  System3D s = buildSystem3D(rig.specimen, damped(), servoPair(rig, target, 0.0));
  computeForces3D(s);
  updateRigBodyControls3D(s);
  EXPECT_GT(s.state.bodies[0].velocity.x, 0.0) << "the low platen moves in";
  EXPECT_LT(s.state.bodies[1].velocity.x, 0.0) << "the high platen moves in";
  const double tau = tauOf(rig);
  ASSERT_LT(s.state.timeStep / tau, 0.2) << "the loop's gain per step";
  runFor(s, 60.0 * tau);
  // the forces averaged over the last tau (the contacts' rattle)
  double sum[2] = {0.0, 0.0};
  const auto steps = static_cast<std::int64_t>(std::ceil(tau / s.state.timeStep));
  for (std::int64_t k = 0; k < steps; ++k) {
    step3D(s);
    for (std::size_t b = 0; b < 2; ++b) sum[b] += axialForce(s, b);
  }
  for (std::size_t b = 0; b < 2; ++b) {
    const double mean = sum[b] / static_cast<double>(steps);
    EXPECT_NEAR(mean, target, BiaxialExperiment::kConfinementTolerance * target) << "body " << b;
  }
  double momentum = 0.0;
  for (std::size_t i = 0; i < s.particleCount(); ++i) momentum += s.constants.mass[i] * s.state.velocity[i].x;
  EXPECT_LT(std::abs(momentum), 1e-3 * target * tau);
}

TEST(RigServo3D, ResumesBitForBitWithItsFiltersAsState) {
  const Rig rig = makeRig();
  const std::vector<RigBody3DSpec> bodies = servoPair(rig, kPressure * rig.area, 0.5);
  System3D a = buildSystem3D(rig.specimen, damped(), bodies);
  computeForces3D(a);
  updateRigBodyControls3D(a);
  for (int k = 0; k < 150; ++k) step3D(a);
  const std::string saved = saveSystem3DState(a);
  for (int k = 0; k < 150; ++k) step3D(a);

  System3D b = buildSystem3D(rig.specimen, damped(), bodies);
  EXPECT_EQ(system3DFingerprint(a), system3DFingerprint(b));
  loadSystem3DState(saved, &b);
  for (int k = 0; k < 150; ++k) step3D(b);
  EXPECT_EQ(system3DStateDigest(a), system3DStateDigest(b));
  EXPECT_FALSE(firstState3DDifference(a, b).has_value());

  // the filters are state, the settings constants
  ASSERT_NE(b.state.bodies[1].filteredFollowForce, 0.0);
  b.state.bodies[1].filteredFollowForce = std::nextafter(b.state.bodies[1].filteredFollowForce, 0.0);
  const auto d = firstState3DDifference(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "bodies[1].servo filtered follow force");
  b.constants.bodySpec[0].servo.gain *= 1.0 + 1e-15;
  EXPECT_NE(system3DFingerprint(a), system3DFingerprint(b));
  const auto c = firstConstant3DDifference(a, b);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->field, "bodies[0].servo gain");
}

TEST(RigServo3D, AVelocityBodyCarriesNoServoData) {
  const Rig rig = makeRig();
  const System3DParameters p = damped();
  const std::vector<RigBody3DSpec> plain = testing::platens3D(rig.specimen, 0.5, {kModulus, 0.0, 0.0, 1e6}, 0.2);
  std::vector<RigBody3DSpec> other = plain;
  other[1].servo = confiningServo(1e9, 0.02, kModulus, kDensity, 1.0);
  other[1].servo.targetForce = 1e3;
  other[1].axis = {0.0, -1.0, 0.0};
  System3D a = buildSystem3D(rig.specimen, p, plain);
  System3D b = buildSystem3D(rig.specimen, p, other);
  for (int k = 0; k < 50; ++k) {
    step3D(a);
    step3D(b);
  }
  EXPECT_EQ(system3DFingerprint(a), system3DFingerprint(b));
  EXPECT_EQ(saveSystem3DState(a), saveSystem3DState(b));
  // a velocity body keeps the velocity it was given
  EXPECT_EQ(b.state.bodies[1].velocity.y, -0.5);
  // its state has no filters: the bytes of a servo System are longer by the two servos' two
  // doubles each
  System3D servos = buildSystem3D(rig.specimen, p, servoPair(rig, 1e3, 0.0));
  System3D velocities = buildSystem3D(rig.specimen, p, plain);
  EXPECT_EQ(saveSystem3DState(servos).size(), saveSystem3DState(velocities).size() + 2 * 2 * sizeof(double));
}

}  // namespace
}  // namespace polycrack

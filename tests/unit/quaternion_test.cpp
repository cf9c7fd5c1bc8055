// Quaternions (core/quaternion.hpp): the rotation of a vector, the matrix and the Hamilton product
// against Rodrigues' formula (Matrix3::fromAxisAngle) and matrix products, the conjugate as the
// inverse, and the quaternion of a matrix through all four of Shepperd's branches.
#include "polycrack/core/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/core/rng.hpp"

namespace polycrack {
namespace {

Vec3 randomUnit(Rng& rng) {
  for (;;) {
    const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (lengthSquared(v) > 1e-2 && lengthSquared(v) <= 1.0) return normalized(v);
  }
}

Quaternion randomUnitQuaternion(Rng& rng) {
  return quaternionFromAxisAngle(randomUnit(rng), rng.uniform(-M_PI, M_PI));
}

void expectVecNear(Vec3 a, Vec3 b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// Rotations of unit vectors by unit quaternions: every result is of order 1 and the formulas
// compared round differently (about ten operations each), so 4e-15 (18 ulps of 1).
constexpr double kRoundoff = 4e-15;

TEST(Quaternion, RotationMatchesRodrigues) {
  Rng rng(11);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 axis = randomUnit(rng);
    const double angle = rng.uniform(-M_PI, M_PI);
    const Quaternion q = quaternionFromAxisAngle(axis, angle);
    const Matrix3 r = Matrix3::fromAxisAngle(axis, angle);
    const Vec3 v = randomUnit(rng);
    expectVecNear(rotate(q, v), r.apply(v), kRoundoff);
    expectVecNear(toMatrix(q).apply(v), r.apply(v), kRoundoff);
    expectVecNear((q * pureQuaternion(v) * conjugate(q)).vector(), r.apply(v), kRoundoff);
    expectVecNear(rotateInverse(q, rotate(q, v)), v, kRoundoff);
  }
}

TEST(Quaternion, ProductComposesRotations) {
  Rng rng(12);
  for (int trial = 0; trial < 1000; ++trial) {
    const Quaternion a = randomUnitQuaternion(rng), b = randomUnitQuaternion(rng);
    const Vec3 v = randomUnit(rng);
    expectVecNear(rotate(a * b, v), rotate(a, rotate(b, v)), 4 * kRoundoff);
    const Quaternion identity = a * conjugate(a);
    EXPECT_NEAR(identity.w, 1.0, kRoundoff);
    EXPECT_NEAR(length(identity.vector()), 0.0, kRoundoff);
    EXPECT_NEAR(norm(a * b), 1.0, kRoundoff);
  }
  // i j = k, j k = i, k i = j, i^2 = -1 (Hamilton's rules), exactly.
  const Quaternion i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(i * i, (Quaternion{-1, 0, 0, 0}));
}

TEST(Quaternion, NormalisationGivesUnitNorm) {
  const Quaternion q = normalized(Quaternion{3, -4, 12, 0});  // |q| = 13
  EXPECT_DOUBLE_EQ(q.w, 3.0 / 13.0);
  EXPECT_DOUBLE_EQ(q.x, -4.0 / 13.0);
  EXPECT_DOUBLE_EQ(q.y, 12.0 / 13.0);
  EXPECT_NEAR(norm(q), 1.0, kRoundoff);
}

TEST(Quaternion, FromMatrixRoundTripsOnEveryBranch) {
  Rng rng(13);
  // Near-half turns about x, y and z take the three branches of a large diagonal entry; small
  // angles take the trace's.
  const Vec3 axes[4] = {{1, 0.01, -0.02}, {0.02, 1, 0.01}, {-0.01, 0.02, 1}, {1, 1, 1}};
  const double angles[4] = {M_PI - 1e-3, M_PI - 1e-3, M_PI - 1e-3, 0.3};
  for (int k = 0; k < 4; ++k) {
    const Quaternion q = quaternionFromAxisAngle(normalized(axes[k]), angles[k]);
    const Quaternion back = quaternionFromMatrix(toMatrix(q));
    const double sign = dot(back, q) < 0 ? -1.0 : 1.0;
    EXPECT_NEAR(sign * back.w, q.w, kRoundoff);
    EXPECT_NEAR(sign * back.x, q.x, kRoundoff);
    EXPECT_NEAR(sign * back.y, q.y, kRoundoff);
    EXPECT_NEAR(sign * back.z, q.z, kRoundoff);
    EXPECT_GE(back.w, 0.0);
  }
  for (int trial = 0; trial < 1000; ++trial) {
    const Quaternion q = randomUnitQuaternion(rng);
    const Quaternion back = quaternionFromMatrix(toMatrix(q));
    EXPECT_NEAR(std::abs(dot(back, q)), 1.0, 4 * kRoundoff);
  }
}

}  // namespace
}  // namespace polycrack

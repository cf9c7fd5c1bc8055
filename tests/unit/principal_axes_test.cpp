// The principal axes of a symmetric 3x3 matrix (core/principal_axes, cyclic Jacobi) against
// Eigen 3's SelfAdjointEigenSolver (an independent implementation: Householder tridiagonalisation
// and implicit symmetric QR) on random positive tensors, on repeated and nearly repeated
// eigenvalues (the cube's and the regular tetrahedron's isotropic inertia, a square prism's), and
// on the inertia of random convex polyhedra (geometry3d), which turned into their principal frame
// have the diagonal tensor of the principal moments.
#include "polycrack/core/principal_axes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "geometry3d_oracle.hpp"
#include "polycrack/core/rng.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/geometry3d/polyhedron_clip.hpp"

namespace polycrack {
namespace {

double maxAbsEntry(const SymmetricMatrix3& m) {
  return std::max(
      {std::abs(m.xx), std::abs(m.yy), std::abs(m.zz), std::abs(m.xy), std::abs(m.yz), std::abs(m.zx)});
}

// A^T diag(m) A: the matrix put back together from its decomposition.
SymmetricMatrix3 reassembled(const PrincipalAxes& d) {
  const SymmetricMatrix3 diagonal{d.moments.x, d.moments.y, d.moments.z, 0.0, 0.0, 0.0};
  return rotated(transpose(d.axes), diagonal);
}

// The decomposition's own facts, to `relative` of the matrix's largest entry: the axes are
// orthonormal with determinant +1 (to 4e-15: products of a few Jacobi rotations, each a few
// ulps), the moments increase, A^T diag(m) A = M and A M A^T is
// diagonal with the moments on its diagonal.
void expectDecomposes(const SymmetricMatrix3& m, const PrincipalAxes& d, double relative) {
  const double scale = maxAbsEntry(m);
  const Vec3 a0 = d.axes.row0, a1 = d.axes.row1, a2 = d.axes.row2;
  EXPECT_NEAR(dot(a0, a0), 1.0, 4e-15);
  EXPECT_NEAR(dot(a1, a1), 1.0, 4e-15);
  EXPECT_NEAR(dot(a2, a2), 1.0, 4e-15);
  EXPECT_NEAR(dot(a0, a1), 0.0, 4e-15);
  EXPECT_NEAR(dot(a1, a2), 0.0, 4e-15);
  EXPECT_NEAR(dot(a2, a0), 0.0, 4e-15);
  EXPECT_NEAR(triple(a0, a1, a2), 1.0, 4e-15);
  EXPECT_LE(d.moments.x, d.moments.y);
  EXPECT_LE(d.moments.y, d.moments.z);
  EXPECT_LE(maxAbsEntry(reassembled(d) - m), relative * scale);
  const SymmetricMatrix3 diagonal = rotated(d.axes, m);
  EXPECT_LE(maxAbsEntry(diagonal - SymmetricMatrix3{d.moments.x, d.moments.y, d.moments.z, 0, 0, 0}),
            relative * scale);
}

// Eigen's eigenvalues (increasing) and eigenvectors (columns) of m.
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigenOracle(const SymmetricMatrix3& m) {
  Eigen::Matrix3d a;
  a << m.xx, m.xy, m.zx, m.xy, m.yy, m.yz, m.zx, m.yz, m.zz;
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(a);
}

void expectMomentsMatchEigen(const SymmetricMatrix3& m, const PrincipalAxes& d, double relative) {
  const auto oracle = eigenOracle(m);
  ASSERT_EQ(oracle.info(), Eigen::Success);
  const double scale = maxAbsEntry(m);
  EXPECT_NEAR(d.moments.x, oracle.eigenvalues()(0), relative * scale);
  EXPECT_NEAR(d.moments.y, oracle.eigenvalues()(1), relative * scale);
  EXPECT_NEAR(d.moments.z, oracle.eigenvalues()(2), relative * scale);
}

// A random symmetric positive definite tensor R^T diag(m) R with moments in [lo, hi] and R a
// random rotation.
SymmetricMatrix3 randomPositiveTensor(Rng& rng, double lo, double hi) {
  const SymmetricMatrix3 diagonal{rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi), 0, 0, 0};
  return rotated(test3d::randomRotation(rng), diagonal);
}

// Both decompositions of a matrix of order-1 entries reach a few ulps: 1e-14 of the largest entry
// for the moments and the reassembly (Jacobi's backward error is O(eps ||M||), Golub and Van Loan
// section 8.5.5; Eigen's likewise).
constexpr double kRelative = 1e-14;

TEST(PrincipalAxes, RandomPositiveTensorsMatchEigen) {
  Rng rng(31);
  for (int trial = 0; trial < 2000; ++trial) {
    const SymmetricMatrix3 m = randomPositiveTensor(rng, 0.1, 10.0);
    const PrincipalAxes d = principalAxes(m);
    expectDecomposes(m, d, kRelative);
    expectMomentsMatchEigen(m, d, kRelative);
    // Where the moments are apart (gap > 1e-3 of the scale), each axis is Eigen's up to sign:
    // the eigenvector's error is of the order eps ||M|| / gap (Davis-Kahan), below 1e-12 here.
    const auto oracle = eigenOracle(m);
    const double scale = maxAbsEntry(m);
    const double gap = std::min(d.moments.y - d.moments.x, d.moments.z - d.moments.y);
    if (gap < 1e-3 * scale) continue;
    const Vec3 axes[3] = {d.axes.row0, d.axes.row1, d.axes.row2};
    for (int k = 0; k < 3; ++k) {
      const Vec3 e{oracle.eigenvectors()(0, k), oracle.eigenvectors()(1, k), oracle.eigenvectors()(2, k)};
      EXPECT_NEAR(std::abs(dot(axes[k], e)), 1.0, 1e-12);
    }
  }
}

TEST(PrincipalAxes, WideRangeOfMoments) {
  Rng rng(32);
  for (int trial = 0; trial < 500; ++trial) {
    // Moments from 1e-9 to 1 (a thin needle, a flat plate): the small ones to 1e-14 of the
    // largest, as a backward-stable method gives.
    const SymmetricMatrix3 diagonal{
        std::pow(10.0, rng.uniform(-9, 0)), std::pow(10.0, rng.uniform(-9, 0)), 1.0, 0, 0, 0};
    const SymmetricMatrix3 m = rotated(test3d::randomRotation(rng), diagonal);
    const PrincipalAxes d = principalAxes(m);
    expectDecomposes(m, d, kRelative);
    expectMomentsMatchEigen(m, d, kRelative);
  }
}

// The regular tetrahedron of geometry3d_convex_polyhedron_test (the cube [-1, 1]^3 cut by four
// planes through its corners).
ConvexPolyhedron regularTetrahedron() {
  ConvexPolyhedron p = makeBox({-1, -1, -1}, {1, 1, 1});
  const Vec3 d[4] = {{-1, -1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}};
  for (int k = 0; k < 4; ++k)
    cutByPlane(&p, normalized(d[k]), 1.0 / std::sqrt(3.0), static_cast<std::uint16_t>(6 + k));
  return p;
}

TEST(PrincipalAxes, RepeatedMoments) {
  Rng rng(33);
  // Isotropic: the cube's (I = V a^2 / 6 per unit density for side a = 2: 8 * 4 / 6) and the
  // regular tetrahedron's (edge 2 sqrt 2, V = 8/3: I = V l^2 / 20 = 8/3 * 8 / 20), turned.
  const SymmetricMatrix3 cube = massProperties(makeBox({-1, -1, -1}, {1, 1, 1})).inertia;
  const SymmetricMatrix3 tetrahedron = massProperties(regularTetrahedron()).inertia;
  const double cubeMoment = 8.0 * 4.0 / 6.0, tetrahedronMoment = 8.0 / 3.0 * 8.0 / 20.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix3 r = test3d::randomRotation(rng);
    for (const auto& [tensor, moment] :
         {std::pair{cube, cubeMoment}, std::pair{tetrahedron, tetrahedronMoment}}) {
      const SymmetricMatrix3 m = rotated(r, tensor);
      const PrincipalAxes d = principalAxes(m);
      expectDecomposes(m, d, kRelative);
      expectMomentsMatchEigen(m, d, kRelative);
      EXPECT_NEAR(d.moments.x, moment, 1e-14 * moment);
      EXPECT_NEAR(d.moments.z, moment, 1e-14 * moment);
    }
    // Two equal moments (a square prism a x a x b: I_1 = I_2 != I_3, or I_1 != I_2 = I_3), and
    // two nearly equal (1e-13 apart).
    const double equalPairs[4][3] = {
        {1.0, 1.0, 2.5}, {0.3, 2.0, 2.0}, {1.0, 1.0 + 1e-13, 3.0}, {2.0, 5.0, 5.0 * (1 + 1e-13)}};
    for (const auto& e : equalPairs) {
      const SymmetricMatrix3 m = rotated(r, SymmetricMatrix3{e[0], e[1], e[2], 0, 0, 0});
      const PrincipalAxes d = principalAxes(m);
      expectDecomposes(m, d, kRelative);
      expectMomentsMatchEigen(m, d, kRelative);
    }
  }
  // A diagonal matrix, a zero matrix and an indefinite one decompose too.
  for (const SymmetricMatrix3& m :
       {SymmetricMatrix3{3, 1, 2, 0, 0, 0}, SymmetricMatrix3{}, SymmetricMatrix3{0, 0, 0, 1, -2, 0.5}}) {
    const PrincipalAxes d = principalAxes(m);
    expectDecomposes(m, d, kRelative);
    expectMomentsMatchEigen(m, d, kRelative);
  }
}

TEST(PrincipalAxes, RandomPolyhedraTurnedIntoTheirPrincipalFrame) {
  Rng rng(34);
  for (int trial = 0; trial < 500; ++trial) {
    const ConvexPolyhedron world = test3d::randomPolyhedron(
        rng, {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}, rng.uniform(0.01, 2.0));
    Vec3 centroid;
    const PolyhedronShape shape = makePolyhedronShape(world, &centroid);
    const PrincipalAxes d = principalAxes(shape.inertia);
    expectDecomposes(shape.inertia, d, kRelative);
    expectMomentsMatchEigen(shape.inertia, d, kRelative);
    // The polyhedron turned by the axes (its vertices' coordinates on the principal axes) has,
    // by geometry3d's exact integration, the diagonal tensor of the moments: to 1e-12 of the
    // trace (the integration's rounding over about 50 tetrahedra, and the turn's).
    ConvexPolyhedron principal;
    placeShape(shape, {0, 0, 0}, d.axes, &principal);
    const SymmetricMatrix3 turned = massProperties(principal).inertia;
    const double tolerance = 1e-12 * shape.inertia.trace();
    EXPECT_NEAR(turned.xx, d.moments.x, tolerance);
    EXPECT_NEAR(turned.yy, d.moments.y, tolerance);
    EXPECT_NEAR(turned.zz, d.moments.z, tolerance);
    EXPECT_NEAR(turned.xy, 0.0, tolerance);
    EXPECT_NEAR(turned.yz, 0.0, tolerance);
    EXPECT_NEAR(turned.zx, 0.0, tolerance);
    // And the tensor turned back from the principal frame is the polyhedron's, 1e-12 relative.
    const SymmetricMatrix3 back = rotated(transpose(d.axes), turned);
    EXPECT_LE(maxAbsEntry(back - shape.inertia), tolerance);
  }
}

}  // namespace
}  // namespace polycrack

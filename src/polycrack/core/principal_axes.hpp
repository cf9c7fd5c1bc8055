#pragma once
// The eigen-decomposition of a symmetric 3x3 matrix: the principal moments and principal axes of
// an inertia tensor (or any second-moment tensor), M = A^T diag(m) A.
#include "polycrack/core/vec3.hpp"

namespace polycrack {

struct PrincipalAxes {
  // The eigenvalues in increasing order, m.x <= m.y <= m.z (for an inertia tensor [kg m^2] the
  // principal moments I_1 <= I_2 <= I_3).
  Vec3 moments;
  // The unit eigenvectors as the rows (row k the axis of moments' component k), a proper
  // rotation (orthonormal, determinant +1): axes.apply(v) gives v's components on the principal
  // axes, so rotated(axes, M) is diagonal. A body whose frame is the principal one has the
  // orientation quaternionFromMatrix(transpose(axes)).
  Matrix3 axes;
};

// Cyclic Jacobi rotations (Jacobi 1846; Golub and Van Loan, "Matrix Computations", 4th ed.,
// section 8.5; the rotation and the stopping rule of Press et al., "Numerical Recipes", 3rd ed.,
// section 11.1): each rotation zeroes one off-diagonal entry, the sum of the squares of the
// off-diagonal entries falls quadratically, and an entry too small to change its two diagonal
// entries in double precision is set to zero. Robust for repeated
// eigenvalues (then any orthonormal basis of the eigenspace is returned) and accurate to a few
// ulps of the largest |eigenvalue|; deterministic, no allocation.
PrincipalAxes principalAxes(const SymmetricMatrix3& m);

// A^T: the inverse of a rotation matrix.
constexpr Matrix3 transpose(const Matrix3& a) {
  return {{a.row0.x, a.row1.x, a.row2.x}, {a.row0.y, a.row1.y, a.row2.y}, {a.row0.z, a.row1.z, a.row2.z}};
}

}  // namespace polycrack

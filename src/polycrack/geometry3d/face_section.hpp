#pragma once
// The section properties of a planar convex polygon in space (a face shared by two cells, the
// cross-section of the 3D bond between them): area, centroid, unit normal and the second moments
// of area about the centroid on their principal axes (docs/model.md section 11).
#include "polycrack/core/vec3.hpp"

namespace polycrack {

struct FaceSection {
  double area = 0.0;        // A [m^2]
  Vec3 centroid;            // [m]
  Vec3 normal;              // unit, right-handed about the loop (the loop counter-clockwise seen from its tip)
  // Principal second moments of area about the axes through the centroid in the face's plane:
  // I_major = integral of (r . minorAxis)^2 dA about majorAxis, the larger, and I_minor about
  // minorAxis [m^4]; I_major + I_minor is the polar moment about the normal. (minorAxis,
  // majorAxis, normal) is a right-handed orthonormal frame.
  double secondMomentMajor = 0.0;
  double secondMomentMinor = 0.0;
  Vec3 majorAxis;
  Vec3 minorAxis;
};

// Section of the planar loop loop[0..n) (n >= 3, not degenerate). In the frame (u, v) of the
// plane with origin at loop[0], u along loop[1] - loop[0], the polygon's integrals are the sums
// over its edges (x_k, x_k+1) with c_k = u_k v_k+1 - u_k+1 v_k (Steger 1996, "On the calculation
// of arbitrary moments of polygons"):
//   A = 1/2 sum c_k,  A u_c = 1/6 sum c_k (u_k + u_k+1),
//   int u^2 dA = 1/12 sum c_k (u_k^2 + u_k u_k+1 + u_k+1^2)            (v alike),
//   int u v dA = 1/24 sum c_k (u_k v_k+1 + 2 u_k v_k + 2 u_k+1 v_k+1 + u_k+1 v_k);
// carried to the centroid (parallel axes), the 2x2 tensor M = [int u^2, int uv; int uv, int v^2]
// has eigenvalues m +- sqrt(((M_uu - M_vv) / 2)^2 + M_uv^2); the moment about an axis e is
// e_perp^T M e_perp, so the major axis is the eigenvector of the smaller eigenvalue.
FaceSection faceSection(const Vec3* loop, int n);

}  // namespace polycrack

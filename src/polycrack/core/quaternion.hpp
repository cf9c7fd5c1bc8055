#pragma once
// Quaternions of doubles for the orientation of a rigid body in 3D (no physics, no I/O); value
// types, trivially copyable, beside core/vec3.hpp.
//
// q = (w, x, y, z) = w + x i + y j + z k. A unit quaternion is the rotation by the angle theta
// about the unit axis a: q = (cos theta/2, sin theta/2 a), acting as v -> q (0, v) q* (Hamilton's
// convention, right-handed; Kuipers, "Quaternions and Rotation Sequences", 1999, ch. 5). For a
// body's orientation q maps body-frame components to world-frame ones: v_world = rotate(q, v_body).
#include <cmath>

#include "polycrack/core/vec3.hpp"

namespace polycrack {

struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  friend constexpr bool operator==(const Quaternion&, const Quaternion&) = default;
  constexpr Vec3 vector() const { return {x, y, z}; }
};

constexpr Quaternion operator+(const Quaternion& a, const Quaternion& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Quaternion operator-(const Quaternion& a) { return {-a.w, -a.x, -a.y, -a.z}; }
constexpr Quaternion operator*(double s, const Quaternion& a) { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
// The Euclidean inner product of R^4.
constexpr double dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double norm(const Quaternion& a) { return std::sqrt(dot(a, a)); }

// The Hamilton product a b: (a_w b_w - a.b, a_w b + b_w a + a x b).
constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
constexpr Quaternion conjugate(const Quaternion& a) { return {a.w, -a.x, -a.y, -a.z}; }
// The pure quaternion (0, v).
constexpr Quaternion pureQuaternion(Vec3 v) { return {0.0, v.x, v.y, v.z}; }

// a / |a|; a must not be zero.
inline Quaternion normalized(const Quaternion& a) { return (1.0 / norm(a)) * a; }

// The unit quaternion of the rotation by angle_rad about the unit axis.
inline Quaternion quaternionFromAxisAngle(Vec3 unitAxis, double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return {std::cos(0.5 * angle_rad), s * unitAxis.x, s * unitAxis.y, s * unitAxis.z};
}

// The rotation matrix of the unit quaternion q (Kuipers 1999, eq. 7.8): rotate(q, v) = R v.
constexpr Matrix3 toMatrix(const Quaternion& q) {
  const double ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, yz = q.y * q.z, zx = q.z * q.x, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return {{ww + xx - yy - zz, 2.0 * (xy - wz), 2.0 * (zx + wy)},
          {2.0 * (xy + wz), ww - xx + yy - zz, 2.0 * (yz - wx)},
          {2.0 * (zx - wy), 2.0 * (yz + wx), ww - xx - yy + zz}};
}

// q (0, v) q* for a unit quaternion q, as v + 2 w (u x v) + 2 u x (u x v) with u the vector part
// (the expansion of the product; 15 multiplications fewer than the two Hamilton products).
constexpr Vec3 rotate(const Quaternion& q, Vec3 v) {
  const Vec3 u = q.vector();
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
// q* (0, v) q: the inverse rotation (world to body for an orientation).
constexpr Vec3 rotateInverse(const Quaternion& q, Vec3 v) { return rotate(conjugate(q), v); }

// The unit quaternion of a rotation matrix (Shepperd 1978, "Quaternion from rotation matrix",
// J. Guidance Control 1(3): the largest of the four diagonal combinations under the root, so
// the division is never by a small number). The sign is chosen with w >= 0.
inline Quaternion quaternionFromMatrix(const Matrix3& r) {
  const double m00 = r.row0.x, m11 = r.row1.y, m22 = r.row2.z;
  const double t = m00 + m11 + m22;
  Quaternion q;
  if (t >= m00 && t >= m11 && t >= m22) {
    const double s = 2.0 * std::sqrt(1.0 + t);
    q = {0.25 * s, (r.row2.y - r.row1.z) / s, (r.row0.z - r.row2.x) / s, (r.row1.x - r.row0.y) / s};
  } else if (m00 >= m11 && m00 >= m22) {
    const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
    q = {(r.row2.y - r.row1.z) / s, 0.25 * s, (r.row0.y + r.row1.x) / s, (r.row0.z + r.row2.x) / s};
  } else if (m11 >= m22) {
    const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
    q = {(r.row0.z - r.row2.x) / s, (r.row0.y + r.row1.x) / s, 0.25 * s, (r.row1.z + r.row2.y) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
    q = {(r.row1.x - r.row0.y) / s, (r.row0.z + r.row2.x) / s, (r.row1.z + r.row2.y) / s, 0.25 * s};
  }
  return q.w < 0.0 ? -q : q;
}

}  // namespace polycrack

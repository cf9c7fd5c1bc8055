#pragma once
// atan2 for the small angles of the step (a bond's chord rotation against its rest direction,
// docs/model.md section 3), without a library call where the angle is small.
#include <cmath>

namespace polycrack {

// atan2(y, x) [rad]. For x > 0 and |y| <= x / 128 (|angle| < 7.8e-3 rad) the odd Taylor series
// atan z = z - z^3/3 + z^5/5 - z^7/7 + z^9/9, z = y / x, in Horner form: the first term left out,
// z^11 / 11, is below 2^-70 |z|, and the rounding of z and of the sum keeps the result within
// two ulps of std::atan2 (tests/unit/small_angle_test.cpp); std::atan2 elsewhere, bit for bit.
inline double atan2Small(double y, double x) {
  if (x > 0.0 && std::abs(y) <= 0.0078125 * x) {
    const double z = y / x;
    const double z2 = z * z;
    return z + z * z2 * (-1.0 / 3.0 + z2 * (1.0 / 5.0 + z2 * (-1.0 / 7.0 + z2 * (1.0 / 9.0))));
  }
  return std::atan2(y, x);
}

}  // namespace polycrack

// The foresight study's second score (studies/foresight.hpp): the largest principal strain of the
// RVE strain tensor, against the closed forms of a diagonal tensor, pure shear and a rotated
// diagonal tensor R diag(e1, e2) R^T (whose largest eigenvalue is max(e1, e2) for any angle).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "polycrack/studies/foresight.hpp"

namespace polycrack {
namespace {

TEST(ForesightPrincipalStrain, DiagonalPureShearAndRotatedTensors) {
  EXPECT_DOUBLE_EQ(largestPrincipalStrain(1e-3, -2e-3, 0.0), 1e-3);
  EXPECT_DOUBLE_EQ(largestPrincipalStrain(-3e-3, -1e-3, 0.0), -1e-3);  // both compressive: the lesser
  EXPECT_NEAR(largestPrincipalStrain(0.0, 0.0, 7e-4), 7e-4, 1e-18);    // pure shear: eps_1 = eps_xy
  const double e1 = 2.5e-4, e2 = -1.9e-3;
  for (int k = 0; k < 24; ++k) {
    const double theta = k * std::numbers::pi / 24.0;
    const double c = std::cos(theta), s = std::sin(theta);
    const double xx = e1 * c * c + e2 * s * s, yy = e1 * s * s + e2 * c * c, xy = (e1 - e2) * c * s;
    EXPECT_NEAR(largestPrincipalStrain(xx, yy, xy), e1, 1e-18) << "theta = " << theta;
  }
}

}  // namespace
}  // namespace polycrack

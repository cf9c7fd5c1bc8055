// The beam's break rule (force/frame_bond beamReachesBreakRule): its screen by products decides
// exactly as the rule written with its two divisions, on random bonds of every regime and on
// bonds placed on the limit to within 1e-16 .. 1e-6 (relative), where the screen hands over to
// the rule; and on zero, infinite and NaN inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "polycrack/core/rng.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "support/figures.hpp"

namespace polycrack {
namespace {

// The rule as docs/model.md writes it (Herrmann, Hansen & Roux 1989), the oracle.
bool ruleAsWritten(double strain, double thetaI, double thetaJ, double strainLimit, double rotationLimit) {
  const double tension = strain > 0.0 ? strain / strainLimit : 0.0;
  return tension * tension + std::max(std::abs(thetaI), std::abs(thetaJ)) / rotationLimit >= 1.0;
}

TEST(BreakRule, ScreenDecidesAsTheRuleOnRandomBonds) {
  Rng rng(31);
  int breaking = 0;
  for (int n = 0; n < 1000000; ++n) {
    const double strainLimit = std::pow(10.0, rng.uniform(-5.0, -1.0));
    const double rotationLimit = std::pow(10.0, rng.uniform(-4.0, 0.0));
    const double strain = strainLimit * rng.uniform(-2.0, 1.5);
    const double thetaI = rotationLimit * rng.uniform(-1.5, 1.5), thetaJ = rotationLimit * rng.uniform(-1.5, 1.5);
    const bool expected = ruleAsWritten(strain, thetaI, thetaJ, strainLimit, rotationLimit);
    ASSERT_EQ(beamReachesBreakRule(strain, thetaI, thetaJ, strainLimit, rotationLimit), expected)
        << "strain " << strain << " theta " << thetaI << ", " << thetaJ;
    breaking += expected;
  }
  EXPECT_GT(breaking, 100000);
  EXPECT_LT(breaking, 900000);
}

TEST(BreakRule, ScreenDecidesAsTheRuleOnTheLimit) {
  Rng rng(32);
  int breaking = 0, intact = 0;
  for (int n = 0; n < 200000; ++n) {
    const double strainLimit = std::pow(10.0, rng.uniform(-5.0, -1.0));
    const double rotationLimit = std::pow(10.0, rng.uniform(-4.0, 0.0));
    // A share R of the limit from the rotation, 1 - R from the tension, then nudged by a relative
    // 1e-16 .. 1e-6 either way: both sides of the limit, inside and outside the screen's 1e-9.
    const double share = rng.uniform01();
    const double rotation = share * rotationLimit;
    const double nudge = (rng.uniform01() < 0.5 ? -1.0 : 1.0) * std::pow(10.0, rng.uniform(-16.0, -6.0));
    const double strain = strainLimit * std::sqrt(1.0 - share) * (1.0 + nudge);
    const double other = rotation * rng.uniform01();
    const bool expected = ruleAsWritten(strain, rotation, -other, strainLimit, rotationLimit);
    ASSERT_EQ(beamReachesBreakRule(strain, rotation, -other, strainLimit, rotationLimit), expected)
        << "strain " << strain << " rotation " << rotation << " nudge " << nudge;
    breaking += expected;
    intact += !expected;
  }
  EXPECT_GT(breaking, 50000);
  EXPECT_GT(intact, 50000);
}

TEST(BreakRule, ScreenDecidesAsTheRuleOnSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0, -0.0, 1e-3, -1e-3, 0.5, 1.0, 2.0, inf, -inf, nan, 1e-300, 1e300};
  const double limits[] = {1e-3, 1.0, inf, 0.0};
  int cases = 0;
  for (double strain : values) {
    for (double theta : values) {
      for (double strainLimit : limits) {
        for (double rotationLimit : limits) {
          EXPECT_EQ(beamReachesBreakRule(strain, theta, 0.0, strainLimit, rotationLimit),
                    ruleAsWritten(strain, theta, 0.0, strainLimit, rotationLimit))
              << strain << " " << theta << " " << strainLimit << " " << rotationLimit;
          ++cases;
        }
      }
    }
  }
  test::recordFigure("special_cases", cases);
}

}  // namespace
}  // namespace polycrack

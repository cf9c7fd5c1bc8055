// The strength scatter of the 3D bonds under the failure surface (sim3d/system3d, the plane's
// mesostructure.strength_spread): each bond's factor s_k is the plane's stream drawn in bond order
// (force/strength_scatter, the same seed, the same numbers), of mean 1 and the asked coefficient
// of variation over the 3,000 bonds of a 512-cell box (3 standard errors: 0.011 on the mean, 0.015
// on the CoV of a Weibull law of c = 0.2); the bond's surface is s_k times the unscattered one
// (every strength scale S, to rounding, where the crack band leaves the strength whole); the
// fingerprint sees the spread and the seed, and a spread of 0 builds the unscattered System.
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/force/strength_scatter.hpp"
#include "support/system3d_specimen.hpp"

namespace polycrack {
namespace {

System3D scatteredSystem(double spread, std::uint64_t seed = 7) {
  const Specimen3D specimen = generateSpecimen3D(testing::boxSpecimen3D(0.04, 0.04, 0.04, 0.005, 2));
  System3DParameters p = testing::concrete3D(BondLaw3DKind::RigidBodySpring);
  p.bondFailure = BondFailure::Surface;
  p.bondSurface.tensileStrength = 3e6;
  p.bondSurface.shearStrength = 8e6;
  // l_ch = 2 E G_F / (s_k f_t)^2 = 2 30e9 1e4 / (1.8 3e6)^2 = 20 m even at s_k = 1.8: every bond's
  // strength whole (S = s_k)
  p.bondSurface.fractureEnergy = 1e4;
  p.bondStrengthSpread = spread;
  p.bondStrengthSeed = seed;
  return buildSystem3D(specimen, p, {});
}

TEST(System3DStrengthScatter, FactorsAreThePlanesStreamWithTheAskedMeanAndSpread) {
  const System3D s = scatteredSystem(0.2);
  const std::vector<double>& w = s.constants.bondStrengthFactor;
  ASSERT_EQ(w.size(), s.constants.bondRest.size());
  ASSERT_GT(w.size(), 2500u);
  StrengthScatter plane(0.2, StrengthDistribution::Weibull, 7);
  double sum = 0.0, squares = 0.0;
  for (double x : w) {
    ASSERT_EQ(x, plane.draw());
    sum += x;
    squares += x * x;
  }
  const double n = static_cast<double>(w.size()), mean = sum / n;
  const double cov = std::sqrt((squares - n * mean * mean) / (n - 1.0)) / mean;
  EXPECT_NEAR(mean, 1.0, 0.011);
  EXPECT_NEAR(cov, 0.2, 0.015);
}

TEST(System3DStrengthScatter, EachSurfaceIsItsFactorTimesTheUnscatteredOne) {
  const System3D scattered = scatteredSystem(0.2), plain = scatteredSystem(0.0);
  EXPECT_TRUE(plain.constants.bondStrengthFactor.empty());
  ASSERT_EQ(scattered.constants.bondSurface.size(), plain.constants.bondSurface.size());
  for (std::size_t k = 0; k < plain.constants.bondSurface.size(); ++k) {
    const double s_k = scattered.constants.bondStrengthFactor[k];
    const BondSurface3D& a = scattered.constants.bondSurface[k];
    const BondSurface3D& b = plain.constants.bondSurface[k];
    ASSERT_EQ(b.softening.strengthScale, 1.0) << "bond " << k;
    EXPECT_NEAR(a.softening.strengthScale, s_k, 1e-15 * s_k) << "bond " << k;
    EXPECT_EQ(a.shearPerForce, b.shearPerForce);
    EXPECT_EQ(a.bendingPerMomentY, b.bendingPerMomentY);
  }
}

TEST(System3DStrengthScatter, TheFingerprintSeesTheSpreadAndTheSeed) {
  const std::uint64_t plain = system3DFingerprint(scatteredSystem(0.0));
  const std::uint64_t scattered = system3DFingerprint(scatteredSystem(0.2));
  EXPECT_NE(plain, scattered);
  EXPECT_NE(scattered, system3DFingerprint(scatteredSystem(0.2, 8)));
  EXPECT_NE(scattered, system3DFingerprint(scatteredSystem(0.2 * (1.0 + 1e-15))));
  // without a spread the seed is no model data
  EXPECT_EQ(plain, system3DFingerprint(scatteredSystem(0.0, 8)));
}

}  // namespace
}  // namespace polycrack

// The bond failure surface and its softening (force/bond_failure_surface, docs/model.md section 3):
// the surface point by point against its closed forms (tension, shear, friction, cap, LDPM's
// tension-shear boundary), the convexity that lets the extreme fibres govern, the fast test
// against the exact ratio, the energy of a bond driven to full separation (G_F A, or
// G_F A (sigma_0 / f_t)^2 along a ray) for lengths on both sides of the snap-back limit, secant
// unloading, irreversibility, and when a softening bond counts as broken.
#include "polycrack/force/bond_failure_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polycrack/core/rng.hpp"

namespace polycrack {
namespace {

constexpr double kModulus = 17.5e9;  // E [Pa], the default bond modulus
constexpr double kArea = 1.4e-4;     // A [m^2]: a face of 1.4 mm x 0.1 m

BondFailureParameters someConcrete() {
  BondFailureParameters p;  // the defaults: f_t 3 MPa, s 8.1 MPa, mu 0.2, sigma_c 150 MPa
  return p;
}

// Oracle: the surface's effective strength sigma_0(omega) along the ray t_N = sigma sin(omega),
// t_T = sigma sqrt(alpha) cos(omega), cos(omega) >= 0, as the distance to each piece of the
// boundary written out (not the gauge of the code): tension, Cusatis et al. 2011's
// sigma_0 = f_t (-sin w + sqrt(sin^2 w + 4 alpha cos^2 w / r^2)) / (2 alpha cos^2 w / r^2), r = s / f_t;
// compression, the nearer of the Mohr-Coulomb line s = sigma (sqrt(alpha) cos w - mu |sin w|)
// and the cap sigma |sin w| = sigma_c.
double rayStrength(const BondFailureParameters& p, double omega) {
  const double sine = std::sin(omega), cosine = std::cos(omega), alpha = p.stiffnessRatio;
  if (sine >= 0.0) {
    const double r = p.shearStrength / p.tensileStrength;
    const double q = 2.0 * alpha * cosine * cosine / (r * r);
    // (-sin w + sqrt(sin^2 w + 2 q)) / q, rationalised (no cancellation near w = pi / 2)
    return 2.0 * p.tensileStrength / (sine + std::sqrt(sine * sine + 2.0 * q));
  }
  const double toCap = p.compressiveStrength / -sine;
  const double denominator = std::sqrt(alpha) * cosine - p.frictionSlope * -sine;
  return denominator > 0.0 ? std::min(toCap, p.shearStrength / denominator) : toCap;
}

// Strains of a point of effective strain u along the ray omega: eps_N = u sin w,
// eps_T = u cos w / sqrt(alpha).
BondFaceStrains onRay(const BondFailureParameters& p, double omega, double u) {
  BondFaceStrains e;
  e.normal = u * std::sin(omega);
  e.shear = u * std::cos(omega) / std::sqrt(p.stiffnessRatio);
  return e;
}

double ratioAt(const BondFailureConstants& c, double normalTraction, double shearTraction) {
  return fibreLoadingRatio(c, kModulus, 1.0, normalTraction / kModulus, shearTraction / (c.stiffnessRatio * kModulus));
}

TEST(BondFailureSurface, PureTensionFailsAtTheTensileStrength) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  EXPECT_NEAR(ratioAt(c, p.tensileStrength, 0.0), 1.0, 1e-15);
  EXPECT_LT(ratioAt(c, p.tensileStrength * (1.0 - 1e-9), 0.0), 1.0);
  EXPECT_GT(ratioAt(c, p.tensileStrength * (1.0 + 1e-9), 0.0), 1.0);
  EXPECT_NEAR(ratioAt(c, 0.5 * p.tensileStrength, 0.0), 0.5, 1e-15);
}

TEST(BondFailureSurface, PureShearFailsAtTheShearStrength) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  EXPECT_NEAR(ratioAt(c, 0.0, p.shearStrength), 1.0, 1e-15);
  EXPECT_NEAR(ratioAt(c, 0.0, 0.25 * p.shearStrength), 0.25, 1e-15);
  // eps_T = s / (alpha E) is the strain of the shear strength
  EXPECT_NEAR(fibreLoadingRatio(c, kModulus, 1.0, 0.0, p.shearStrength / (p.stiffnessRatio * kModulus)), 1.0, 1e-15);
}

TEST(BondFailureSurface, ShearStrengthRisesByTheFrictionSlopeUnderCompression) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  std::vector<double> strengthAt;
  const std::vector<double> pressures = {1e5, 1e6, 1e7, 5e7, 1.4e8};  // [Pa], below the cap
  for (double pressure : pressures) {
    const double shearStrength = p.shearStrength + p.frictionSlope * pressure;  // Mohr-Coulomb
    EXPECT_NEAR(ratioAt(c, -pressure, shearStrength), 1.0, 1e-14) << pressure;
    EXPECT_LT(ratioAt(c, -pressure, shearStrength * (1.0 - 1e-9)), 1.0) << pressure;
    EXPECT_GT(ratioAt(c, -pressure, shearStrength * (1.0 + 1e-9)), 1.0) << pressure;
    strengthAt.push_back(shearStrength);
  }
  // the slope between two points of the boundary, found by bisection on the ratio
  const auto boundaryShear = [&](double pressure) {
    double lo = 0.0, hi = 1e9;
    for (int n = 0; n < 200; ++n) {
      const double mid = 0.5 * (lo + hi);
      (ratioAt(c, -pressure, mid) < 1.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  EXPECT_NEAR((boundaryShear(4e7) - boundaryShear(1e7)) / 3e7, p.frictionSlope, 1e-9);
}

TEST(BondFailureSurface, CapBoundsTheCompression) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  const double corner = p.shearStrength + p.frictionSlope * p.compressiveStrength;  // cap meets the line
  for (double shear : {0.0, 0.5 * p.shearStrength, 0.9 * corner, corner}) {
    EXPECT_NEAR(ratioAt(c, -p.compressiveStrength, shear), 1.0, 1e-14) << shear;
  }
  EXPECT_GT(ratioAt(c, -p.compressiveStrength * (1.0 + 1e-9), 0.0), 1.0);
  EXPECT_LT(ratioAt(c, -p.compressiveStrength * (1.0 - 1e-9), 0.0), 1.0);
  EXPECT_NEAR(ratioAt(c, -0.3 * p.compressiveStrength, 0.0), 0.3, 1e-15);
  // past the corner the line governs again
  EXPECT_GT(ratioAt(c, -p.compressiveStrength, corner * (1.0 + 1e-9)), 1.0);
}

TEST(BondFailureSurface, TensionShearCouplingIsLdpmsParabola) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  // points of t_T^2 = s^2 (1 - t_N / f_t)
  for (double u : {1e-6, 0.1, 0.5, 0.9, 0.999}) {
    EXPECT_NEAR(ratioAt(c, u * p.tensileStrength, p.shearStrength * std::sqrt(1.0 - u)), 1.0, 1e-14) << u;
  }
  // the effective strength along rays of the coupling angle, against Cusatis's sigma_0(omega),
  // and the rays of compression against the line and the cap
  for (int k = -32; k <= 32; ++k) {
    const double omega = k * M_PI / 64, u = 1e-4;
    const double ratio = faceLoadingRatio(c, kModulus, 1.0, onRay(p, omega, u));
    EXPECT_NEAR(kModulus * u / ratio / rayStrength(p, omega), 1.0, 1e-13) << omega;
  }
  // the coupling: a tension of half the strength leaves s sqrt(1/2) of the shear strength
  EXPECT_NEAR(ratioAt(c, 0.5 * p.tensileStrength, p.shearStrength * std::sqrt(0.5)), 1.0, 1e-14);
}

TEST(BondFailureSurface, RatioIsHomogeneousAndScalesWithTheStrength) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  Rng rng(7);
  for (int n = 0; n < 10000; ++n) {
    BondFaceStrains e{rng.uniform(-1e-2, 1e-3), rng.uniform(0.0, 1e-3), rng.uniform(0.0, 1e-3)};
    const double ratio = faceLoadingRatio(c, kModulus, 1.0, e);
    const double scale = rng.uniform(0.1, 10.0);
    BondFaceStrains scaled{scale * e.normal, scale * e.shear, scale * e.bending};
    ASSERT_NEAR(faceLoadingRatio(c, kModulus, 1.0, scaled) / (scale * ratio), 1.0, 1e-14);
    ASSERT_NEAR(faceLoadingRatio(c, kModulus, scale, e) * scale / ratio, 1.0, 1e-14);
  }
}

TEST(BondFailureSurface, ExtremeFibresGovernTheFace) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  // pure bending fails at its fibre's tensile strain f_t / E (the modulus of rupture)
  BondFaceStrains bending{0.0, 0.0, p.tensileStrength / kModulus};
  EXPECT_NEAR(faceLoadingRatio(c, kModulus, 1.0, bending), 1.0, 1e-15);
  // bending under compression: the compressed fibre reaches the cap
  BondFaceStrains crushing{-0.8 * p.compressiveStrength / kModulus, 0.0, 0.2 * p.compressiveStrength / kModulus};
  EXPECT_NEAR(faceLoadingRatio(c, kModulus, 1.0, crushing), 1.0, 1e-14);
  // tension with bending adds at the stretched fibre
  BondFaceStrains both{0.6 * p.tensileStrength / kModulus, 0.0, 0.4 * p.tensileStrength / kModulus};
  EXPECT_NEAR(faceLoadingRatio(c, kModulus, 1.0, both), 1.0, 1e-14);
  // at a fixed shear the ratio between two fibres stays below the larger end's, for any friction
  Rng rng(11);
  for (double friction : {0.0, 0.2, 1.35, 5.0}) {
    BondFailureConstants frictional = c;
    frictional.frictionSlope = friction;
    for (int n = 0; n < 100000; ++n) {
      const double n1 = rng.uniform(-1e-2, 1e-3), n2 = rng.uniform(-1e-2, 1e-3);
      const double t = rng.uniform(0.0, 2e-3);
      const double w = rng.uniform01();
      const double ends = std::max(fibreLoadingRatio(frictional, kModulus, 1.0, n1, t),
                                   fibreLoadingRatio(frictional, kModulus, 1.0, n2, t));
      const double between = fibreLoadingRatio(frictional, kModulus, 1.0, w * n1 + (1.0 - w) * n2, t);
      ASSERT_LE(between, ends * (1.0 + 1e-14)) << friction << ": " << n1 << " " << n2 << " " << t << " " << w;
    }
  }
}

TEST(BondFailureSurface, ConvexUpToTheParabolasSlope) {
  // the ratio is convex on any segment of (eps_N, eps_T) for mu <= s / (2 f_t) ...
  const BondFailureParameters p = someConcrete();
  const double limit = p.shearStrength / (2.0 * p.tensileStrength);
  Rng rng(12);
  for (double friction : {0.0, 0.5 * limit, limit}) {
    BondFailureConstants c = bondFailureConstants(p);
    c.frictionSlope = friction;
    for (int n = 0; n < 100000; ++n) {
      const double n1 = rng.uniform(-1e-2, 1e-3), n2 = rng.uniform(-1e-2, 1e-3);
      const double t1 = rng.uniform(0.0, 2e-3), t2 = rng.uniform(0.0, 2e-3);
      const double w = rng.uniform01();
      const double r1 = fibreLoadingRatio(c, kModulus, 1.0, n1, t1), r2 = fibreLoadingRatio(c, kModulus, 1.0, n2, t2);
      const double between = fibreLoadingRatio(c, kModulus, 1.0, w * n1 + (1.0 - w) * n2, w * t1 + (1.0 - w) * t2);
      ASSERT_LE(between, (w * r1 + (1.0 - w) * r2) * (1.0 + 1e-13) + 1e-15) << friction;
    }
  }
  // ... and not above it: two points of the boundary beside t_N = 0, whose midpoint lies outside
  BondFailureConstants c = bondFailureConstants(p);
  c.frictionSlope = 2.0 * limit;
  const double delta = 1e-3 * p.tensileStrength;
  const double tensionShear = p.shearStrength * std::sqrt(1.0 - delta / p.tensileStrength);
  const double compressionShear = p.shearStrength + c.frictionSlope * delta;
  EXPECT_NEAR(ratioAt(c, delta, tensionShear), 1.0, 1e-14);
  EXPECT_NEAR(ratioAt(c, -delta, compressionShear), 1.0, 1e-14);
  EXPECT_GT(ratioAt(c, 0.0, 0.5 * (tensionShear + compressionShear)), 1.0 + 1e-4);
}

TEST(BondFailureSurface, FastTestDecidesAsTheExactRatio) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  Rng rng(13);
  int beyond = 0, nearLimit = 0;
  for (int n = 0; n < 1000000; ++n) {
    const double scale = p.tensileStrength / kModulus;
    BondFaceStrains e{scale * rng.uniform(-60.0, 3.0), scale * rng.uniform(0.0, 40.0),
                      rng.uniform01() < 0.5 ? 0.0 : scale * rng.uniform(0.0, 2.0)};
    BondSoftening bond = bondSoftening(c, kModulus, 1e-3, rng.uniform(0.5, 2.0));
    const double history = rng.uniform(1.0, 3.0);
    const double ratio = faceLoadingRatio(c, bond.modulus, bond.strengthScale, e);
    if (std::abs(ratio - history) <= 2e-12 * history) {  // the tolerance's band, and the rounding
      ++nearLimit;
      continue;
    }
    const bool exact = ratio > history;
    ASSERT_EQ(faceLoadsBeyond(c, bond, e, history), exact) << e.normal << " " << e.shear << " " << e.bending;
    beyond += exact;
  }
  EXPECT_GT(beyond, 100000);
  EXPECT_LT(beyond, 900000);
  EXPECT_LT(nearLimit, 10);
}

TEST(BondFailureSurface, AHistoryJustSetHoldsItsOwnStrains) {
  // a bond loaded beyond its history and then held at the same strains takes the exact path once
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  Rng rng(14);
  const double scale = p.tensileStrength / kModulus;
  for (int n = 0; n < 100000; ++n) {
    BondFaceStrains e{scale * rng.uniform(-60.0, 3.0), scale * rng.uniform(0.0, 40.0), scale * rng.uniform(0.0, 2.0)};
    const BondSoftening bond = bondSoftening(c, kModulus, rng.uniform(1e-3, 5e-3), rng.uniform(0.5, 2.0));
    BondFailureState state;
    state.maxLoadingRatio = 0.5 * faceLoadingRatio(c, bond.modulus, bond.strengthScale, e) + 0.5;
    if (!faceLoadsBeyond(c, bond, e, state.maxLoadingRatio)) continue;
    updateBondFailure(c, bond, e, state);
    ASSERT_FALSE(faceLoadsBeyond(c, bond, e, state.maxLoadingRatio)) << e.normal << " " << e.shear << " " << e.bending;
  }
}

TEST(BondFailureSurface, BeamFaceStrainsOfPureBendingAndPureShear) {
  const double h = 1.2e-3, L0 = 1.4e-3, alpha = 0.24, theta = 2e-4;
  for (double phi : {0.0, 0.3, 1.24, 3.0}) {
    // pure bending th_i = -th_j: constant curvature 2 th / L0 (no shear), fibre strain th h / L0
    const BeamFaceGeometry geometry = beamFaceGeometry(phi, h, L0, alpha);
    const BondFaceStrains bending = beamFaceStrains(1e-4, theta, -theta, geometry);
    EXPECT_DOUBLE_EQ(bending.normal, 1e-4);
    EXPECT_NEAR(bending.bending / (theta * h / L0), 1.0, 1e-14) << phi;
    EXPECT_EQ(bending.shear, 0.0);
    // th_i = th_j = th: V = 12 E I th / (L0^2 (1 + Phi)), M at the ends 6 E I th / (L0 (1 + Phi))
    const BondFaceStrains shear = beamFaceStrains(0.0, theta, theta, geometry);
    const double I = h * h * h / 12.0, A = h;  // per unit depth
    const double shearTraction = 12.0 * I * theta / (L0 * L0 * (1.0 + phi)) / A;  // t_T / E
    EXPECT_NEAR(shear.shear / (shearTraction / alpha), 1.0, 1e-14) << phi;
    EXPECT_NEAR(shear.bending / (6.0 * theta / (L0 * (1.0 + phi)) * h / 2.0), 1.0, 1e-14) << phi;
  }
  EXPECT_DOUBLE_EQ(faceShearMagnitude({3e-4, -4e-4}), 5e-4);
  EXPECT_DOUBLE_EQ(faceShearMagnitude({3e-4, -4e-4}, -1e-4), 6e-4);
}

// A bond driven along the ray omega in small increments of the effective strain u from 0 until
// its traction has fallen below 1e-18 of the peak: the work of its tractions,
// A L0 sum of the trapezoids of t_N d eps_N / du + t_T d eps_T / du. Also the peak of the
// effective stress and the state at the end.
struct SofteningPath {
  double work = 0.0;       // [J]
  double peakStress = 0.0; // [Pa]
};
SofteningPath driveToSeparation(const BondFailureParameters& p, const BondFailureConstants& c,
                                const BondSoftening& bond, double restLength, double omega) {
  const double peakStrain = bond.strengthScale * rayStrength(p, omega) / kModulus;  // u at lambda = 1
  // increments: 2e-5 of the peak strain up to it; past it 1e-3 of the decay length m (in units
  // of the peak strain), where the trapezoids' relative error is about (1e-3)^2 / 12
  const double post = bond.ductility > 0.0 ? 1e-3 * bond.ductility : 2e-5;
  const double dn = std::sin(omega), dt = std::cos(omega) / std::sqrt(p.stiffnessRatio);
  BondFailureState state;
  SofteningPath path;
  double u = 0.0, previousPower = 0.0;
  while (true) {
    const double step = (u < peakStrain ? 2e-5 : post) * peakStrain;
    u += step;
    const BondFaceStrains e = onRay(p, omega, u);
    const double d = updateBondFailure(c, bond, e, state);
    const double normalTraction = (1.0 - d) * kModulus * e.normal;
    const double shearTraction = (1.0 - d) * p.stiffnessRatio * kModulus * e.shear;
    const double power = normalTraction * dn + shearTraction * dt;  // t . d eps / du
    path.work += 0.5 * (previousPower + power) * step * kArea * restLength;
    path.peakStress = std::max(path.peakStress, (1.0 - d) * kModulus * u);
    previousPower = power;
    if (d > 0.0 && (1.0 - d) * u < 1e-18 * peakStrain) break;
  }
  return path;
}

TEST(BondSoftening, EnergyToFullSeparationIsFractureEnergyTimesAreaForAnyLength) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  const double lch = bondCharacteristicLength(c, kModulus);
  for (double lengthRatio : {1e-3, 0.1, 0.5, 0.9, 1.0, 2.0, 10.0}) {  // L0 / l_ch
    const double L0 = lengthRatio * lch;
    const BondSoftening bond = bondSoftening(c, kModulus, L0);
    const SofteningPath path = driveToSeparation(p, c, bond, L0, M_PI / 2);
    EXPECT_NEAR(path.work / (p.fractureEnergy * kArea), 1.0, 1e-3) << "L0 / l_ch " << lengthRatio;
    // the peak: f_t short of the limit, f_t sqrt(l_ch / L0) beyond (the crack band's reduction)
    const double strength = p.tensileStrength * std::min(1.0, std::sqrt(1.0 / lengthRatio));
    EXPECT_NEAR(path.peakStress / strength, 1.0, 1e-4) << "L0 / l_ch " << lengthRatio;
  }
}

TEST(BondSoftening, EnergyAlongARayIsFractureEnergyTimesSquaredStrengthRatio) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  const double lch = bondCharacteristicLength(c, kModulus);
  // tension-shear, pure shear, shear under compression (the line), pure compression (the cap)
  for (double omega : {M_PI / 4, M_PI / 12, 0.0, -M_PI / 8, -M_PI / 2}) {
    for (double lengthRatio : {0.05, 3.0}) {
      const double L0 = lengthRatio * lch;
      const BondSoftening bond = bondSoftening(c, kModulus, L0);
      const SofteningPath path = driveToSeparation(p, c, bond, L0, omega);
      const double ratio = rayStrength(p, omega) / p.tensileStrength;
      EXPECT_NEAR(path.work / (p.fractureEnergy * kArea * ratio * ratio), 1.0, 1e-3)
          << "omega " << omega << " L0 / l_ch " << lengthRatio;
    }
  }
}

TEST(BondSoftening, SnapBackLimitAndTheStrengthBeyondIt) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  const double lch = 2.0 * kModulus * p.fractureEnergy / (p.tensileStrength * p.tensileStrength);
  EXPECT_NEAR(bondCharacteristicLength(c, kModulus) / lch, 1.0, 1e-15);
  EXPECT_NEAR(bondCharacteristicLength(c, kModulus, 2.0) / (lch / 4.0), 1.0, 1e-15);
  // short of the limit: the full strength, ductility (l_ch / L0 - 1) / 2
  const BondSoftening shortBond = bondSoftening(c, kModulus, 0.25 * lch);
  EXPECT_EQ(shortBond.strengthScale, 1.0);
  EXPECT_NEAR(shortBond.ductility, 1.5, 1e-14);
  const BondSoftening nearBond = bondSoftening(c, kModulus, lch * (1.0 - 1e-6));
  EXPECT_EQ(nearBond.strengthScale, 1.0);
  EXPECT_GT(nearBond.ductility, 0.0);
  EXPECT_LT(nearBond.ductility, 1e-6);
  // at and beyond it: brittle, strength sqrt(l_ch / L0)
  const BondSoftening atLimit = bondSoftening(c, kModulus, lch);
  EXPECT_EQ(atLimit.ductility, 0.0);
  EXPECT_NEAR(atLimit.strengthScale, 1.0, 1e-15);
  const BondSoftening longBond = bondSoftening(c, kModulus, 4.0 * lch, 1.0);
  EXPECT_EQ(longBond.ductility, 0.0);
  EXPECT_NEAR(longBond.strengthScale, 0.5, 1e-15);
  // the strength factor of the scatter scales the strengths, and with them l_ch
  const BondSoftening scattered = bondSoftening(c, kModulus, 0.25 * lch, 1.5);
  EXPECT_EQ(scattered.strengthScale, 1.5);
  EXPECT_NEAR(scattered.ductility, 0.5 * (1.0 / (0.25 * 2.25) - 1.0), 1e-14);
  // a brittle bond: no damage at its peak, all of it just past
  EXPECT_EQ(softeningDamage(1.0, 0.0), 0.0);
  EXPECT_EQ(softeningDamage(1.0 + 1e-12, 0.0), 1.0);
  BondFailureState state;
  const double peak = longBond.strengthScale * p.tensileStrength / kModulus;
  EXPECT_EQ(updateBondFailure(c, longBond, {peak * (1.0 - 1e-9), 0.0, 0.0}, state), 0.0);
  EXPECT_EQ(updateBondFailure(c, longBond, {peak * (1.0 + 1e-9), 0.0, 0.0}, state), 1.0);
}

TEST(BondSoftening, UnloadingIsSecantAndReloadingRetracesIt) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  const double L0 = 0.5 * bondCharacteristicLength(c, kModulus);  // m = 0.5
  const BondSoftening bond = bondSoftening(c, kModulus, L0);
  const double peak = p.tensileStrength / kModulus;
  // the monotone curve's traction at 1.5 and 2 times the peak strain
  const auto monotone = [&](double strain) {
    BondFailureState fresh;
    return (1.0 - updateBondFailure(c, bond, {strain, 0.0, 0.0}, fresh)) * kModulus * strain;
  };
  BondFailureState state;
  for (double s = 0.0; s <= 1.5 * peak; s += 1e-3 * peak) updateBondFailure(c, bond, {s, 0.0, 0.0}, state);
  updateBondFailure(c, bond, {1.5 * peak, 0.0, 0.0}, state);
  const BondFailureState atTurn = state;
  // (the history lags the exact ratio by at most kHistoryTolerance, 1e-12 relative)
  EXPECT_NEAR(atTurn.damage, 1.0 - std::exp(-0.5 / 0.5) / 1.5, 1e-11);
  const double turnTraction = (1.0 - atTurn.damage) * kModulus * 1.5 * peak;
  EXPECT_NEAR(turnTraction / monotone(1.5 * peak), 1.0, 1e-11);
  // unloading to the origin and into compression (below the surface), then reloading: the
  // state stays, the traction is the secant's
  for (double s = 1.5 * peak; s >= -3.0 * peak; s -= 1e-2 * peak) {
    const double d = updateBondFailure(c, bond, {s, 0.0, 0.0}, state);
    ASSERT_EQ(d, atTurn.damage);
    ASSERT_NEAR((1.0 - d) * kModulus * s, turnTraction * s / (1.5 * peak), 1e-9 * turnTraction);
  }
  for (double s = -3.0 * peak; s <= 1.5 * peak * (1.0 - 1e-9); s += 1e-2 * peak) {
    ASSERT_EQ(updateBondFailure(c, bond, {s, 0.0, 0.0}, state), atTurn.damage);
  }
  EXPECT_EQ(state.maxLoadingRatio, atTurn.maxLoadingRatio);
  // the exact path, asked directly with strains inside the history, leaves the state as it is
  advanceBondFailure(c, bond, {0.5 * peak, 0.0, 0.0}, state);
  EXPECT_EQ(state.maxLoadingRatio, atTurn.maxLoadingRatio);
  EXPECT_EQ(state.damage, atTurn.damage);
  // beyond the turning point the monotone curve again
  const double d = updateBondFailure(c, bond, {2.0 * peak, 0.0, 0.0}, state);
  EXPECT_NEAR((1.0 - d) * kModulus * 2.0 * peak / monotone(2.0 * peak), 1.0, 1e-14);
  EXPECT_LT(monotone(2.0 * peak), turnTraction);  // softening
}

TEST(BondSoftening, DamageNeverDecreasesOnAnyPath) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  Rng rng(17);
  const double scale = p.tensileStrength / kModulus;
  int loadedPaths = 0;
  for (int path = 0; path < 200; ++path) {
    const double L0 = bondCharacteristicLength(c, kModulus) * std::pow(10.0, rng.uniform(-3.0, 0.5));
    const BondSoftening bond = bondSoftening(c, kModulus, L0, rng.uniform(0.5, 1.5));
    BondFailureState state;
    BondFaceStrains e{};
    int loaded = 0;
    for (int n = 0; n < 2000; ++n) {
      e.normal += scale * rng.uniform(-0.2, 0.2);
      e.shear = std::abs(e.shear + scale * rng.uniform(-0.5, 0.5));
      e.bending = std::abs(e.bending + scale * rng.uniform(-0.05, 0.05));
      const BondFailureState before = state;
      updateBondFailure(c, bond, e, state);
      ASSERT_GE(state.damage, before.damage);
      ASSERT_GE(state.maxLoadingRatio, before.maxLoadingRatio);
      ASSERT_LE(state.damage, 1.0);
      ASSERT_EQ(state.damage, softeningDamage(state.maxLoadingRatio, bond.ductility));
      // the history is the largest ratio seen
      ASSERT_GE(state.maxLoadingRatio * (1.0 + 1e-15), faceLoadingRatio(c, bond.modulus, bond.strengthScale, e));
      loaded += state.maxLoadingRatio > before.maxLoadingRatio;
    }
    loadedPaths += loaded > 0;
  }
  EXPECT_GT(loadedPaths, 150);
}

TEST(BondSoftening, CountsAsBrokenOnceItsResidualStrengthIsAtMostTheThreshold) {
  const BondFailureParameters p = someConcrete();
  const BondFailureConstants c = bondFailureConstants(p);
  const double lch = bondCharacteristicLength(c, kModulus);
  // an intact bond, and one at its peak, do not count
  BondFailureState intact;
  EXPECT_FALSE(bondCountsAsBroken(intact, c));
  // softening: the residual traction e^(-(lambda - 1) / m) of the peak reaches r_b at
  // lambda_b = 1 + m ln(1 / r_b)
  for (double lengthRatio : {0.01, 0.3, 0.9}) {
    const BondSoftening bond = bondSoftening(c, kModulus, lengthRatio * lch);
    const double brokenRatio = 1.0 + bond.ductility * std::log(1.0 / p.brokenResidual);
    const double peak = p.tensileStrength / kModulus;
    BondFailureState before, after;
    updateBondFailure(c, bond, {peak * brokenRatio * (1.0 - 1e-9), 0.0, 0.0}, before);
    updateBondFailure(c, bond, {peak * brokenRatio * (1.0 + 1e-9), 0.0, 0.0}, after);
    EXPECT_FALSE(bondCountsAsBroken(before, c)) << lengthRatio;
    EXPECT_TRUE(bondCountsAsBroken(after, c)) << lengthRatio;
    // there the traction is r_b of the strength
    EXPECT_NEAR((1.0 - after.damage) * kModulus * peak * brokenRatio / p.tensileStrength, p.brokenResidual, 1e-9);
    // and the energy still to dissipate, r_b m f_t eps_0 A L0, is below r_b of G_F A
    const double left = p.brokenResidual * bond.ductility * p.tensileStrength * peak * kArea * lengthRatio * lch;
    EXPECT_LT(left, p.brokenResidual * p.fractureEnergy * kArea);
  }
  // brittle: broken as soon as it is past its peak
  const BondSoftening brittle = bondSoftening(c, kModulus, 2.0 * lch);
  const double peak = brittle.strengthScale * p.tensileStrength / kModulus;
  BondFailureState state;
  updateBondFailure(c, brittle, {peak * (1.0 - 1e-9), 0.0, 0.0}, state);
  EXPECT_FALSE(bondCountsAsBroken(state, c));
  updateBondFailure(c, brittle, {peak * (1.0 + 1e-9), 0.0, 0.0}, state);
  EXPECT_TRUE(bondCountsAsBroken(state, c));
  // the threshold is the parameter's
  BondFailureParameters strict = p;
  strict.brokenResidual = 1e-6;
  const BondSoftening bond = bondSoftening(c, kModulus, 0.3 * lch);
  BondFailureState halfway;
  updateBondFailure(c, bond, {(1.0 + bond.ductility * std::log(1e3)) * p.tensileStrength / kModulus, 0.0, 0.0}, halfway);
  EXPECT_TRUE(bondCountsAsBroken(halfway, c));
  EXPECT_FALSE(bondCountsAsBroken(halfway, bondFailureConstants(strict)));
}

TEST(BondFailureParameters, CheckNamesTheParameterOutOfRange) {
  EXPECT_FALSE(checkBondFailureParameters(BondFailureParameters{}));
  struct Case {
    const char* name;
    double BondFailureParameters::*field;
    double bad;
  };
  const std::vector<Case> cases = {
      {"tensile_strength", &BondFailureParameters::tensileStrength, 0.0},
      {"tensile_strength", &BondFailureParameters::tensileStrength, NAN},
      {"shear_strength", &BondFailureParameters::shearStrength, -1.0},
      {"friction_slope", &BondFailureParameters::frictionSlope, -0.1},
      {"friction_slope", &BondFailureParameters::frictionSlope, NAN},
      {"compressive_strength", &BondFailureParameters::compressiveStrength, 0.0},
      {"fracture_energy", &BondFailureParameters::fractureEnergy, INFINITY},
      {"stiffness_ratio", &BondFailureParameters::stiffnessRatio, 0.0},
      {"broken_residual", &BondFailureParameters::brokenResidual, 0.0},
      {"broken_residual", &BondFailureParameters::brokenResidual, 1.0},
  };
  for (const Case& k : cases) {
    BondFailureParameters p;
    p.*(k.field) = k.bad;
    const auto error = checkBondFailureParameters(p);
    ASSERT_TRUE(error) << k.name << " " << k.bad;
    EXPECT_EQ(error->name, k.name);
    EXPECT_EQ(error->message().rfind(std::string(k.name) + " = ", 0), 0u) << error->message();
  }
  BondFailureParameters p;
  p.fractureEnergy = -5.0;
  EXPECT_EQ(checkBondFailureParameters(p)->message(), "fracture_energy = -5 N/m: must be > 0");
  p = BondFailureParameters{};
  p.frictionSlope = 3.0;  // above s / (2 f_t): a re-entrant corner, allowed
  EXPECT_FALSE(checkBondFailureParameters(p));
}

}  // namespace
}  // namespace polycrack

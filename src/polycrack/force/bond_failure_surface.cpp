#include "polycrack/force/bond_failure_surface.hpp"

#include <algorithm>

#include "polycrack/core/assert.hpp"

namespace polycrack {

BondFailureConstants bondFailureConstants(const BondFailureParameters& p) {
  POLYCRACK_ASSERT(!checkBondFailureParameters(p), "bond failure parameters are validated at the boundary");
  BondFailureConstants c;
  c.tensileStrength = p.tensileStrength;
  c.fractureEnergy = p.fractureEnergy;
  c.frictionSlope = p.frictionSlope;
  c.stiffnessRatio = p.stiffnessRatio;
  c.brokenResidual = p.brokenResidual;
  c.inverseTensileStrength = 1.0 / p.tensileStrength;
  c.inverseShearStrength = 1.0 / p.shearStrength;
  c.inverseCompressiveStrength = 1.0 / p.compressiveStrength;
  return c;
}

BeamFaceGeometry beamFaceGeometry(double phi, double h, double restLength, double stiffnessRatio) {
  POLYCRACK_ASSERT(phi >= 0.0 && h > 0.0 && restLength > 0.0 && stiffnessRatio > 0.0, "a beam's section is positive");
  // M / (E I) = ((4 + Phi) th_i + (2 - Phi) th_j) / (L0 (1 + Phi)), at the fibre h / 2;
  // t_T / E = V / (A E) = h^2 |th_i + th_j| / (2 L0^2 (1 + Phi)), eps_T = t_T / (alpha E)
  BeamFaceGeometry g;
  g.shearParameter = phi;
  g.bendingFactor = 0.5 * h / (restLength * (1.0 + phi));
  g.shearFactor = h * h / (2.0 * stiffnessRatio * restLength * restLength * (1.0 + phi));
  return g;
}

// The gauge in strain over Pa, g = lambda S / E: the surface's formulas with t = (eps_N, alpha eps_T).
static double fibreGauge(const BondFailureConstants& c, double normalStrain, double shearStrain) {
  const double shear = c.stiffnessRatio * shearStrain * c.inverseShearStrength;  // b = t_T / (E s)
  if (normalStrain >= 0.0) {
    const double a = 0.5 * normalStrain * c.inverseTensileStrength;  // t_N / (2 E f_t)
    return a + std::sqrt(a * a + shear * shear);
  }
  const double compression = -normalStrain;
  return std::max(shear - c.frictionSlope * compression * c.inverseShearStrength,
                  compression * c.inverseCompressiveStrength);
}

double fibreLoadingRatio(const BondFailureConstants& c, double modulus, double strengthScale, double normalStrain,
                         double shearStrain) {
  return fibreGauge(c, normalStrain, shearStrain) * modulus / strengthScale;
}

double faceLoadingRatio(const BondFailureConstants& c, double modulus, double strengthScale, const BondFaceStrains& e) {
  const double gauge = e.bending == 0.0 ? fibreGauge(c, e.normal, e.shear)
                                        : std::max(fibreGauge(c, e.normal + e.bending, e.shear),
                                                   fibreGauge(c, e.normal - e.bending, e.shear));
  return gauge * modulus / strengthScale;
}

double bondCharacteristicLength(const BondFailureConstants& c, double modulus, double strengthFactor) {
  const double strength = strengthFactor * c.tensileStrength;
  return 2.0 * modulus * c.fractureEnergy / (strength * strength);
}

BondSoftening bondSoftening(const BondFailureConstants& c, double modulus, double restLength, double strengthFactor) {
  POLYCRACK_ASSERT(modulus > 0.0 && restLength > 0.0 && strengthFactor > 0.0, "a bond's modulus, length and strength are positive");
  const double lengthRatio = bondCharacteristicLength(c, modulus, strengthFactor) / restLength;  // l_ch / L0
  BondSoftening bond;
  bond.modulus = modulus;
  bond.inverseModulus = 1.0 / modulus;
  if (lengthRatio > 1.0) {
    bond.strengthScale = strengthFactor;
    bond.ductility = 0.5 * (lengthRatio - 1.0);
  } else {
    // Beyond the snap-back limit (Bazant & Oh 1983): the strength whose elastic energy at the
    // peak, (S f_t)^2 / (2 E) A L0, is G_F A; brittle from there.
    bond.strengthScale = strengthFactor * std::sqrt(lengthRatio);
    bond.ductility = 0.0;
  }
  return bond;
}

double softeningDamage(double loadingRatio, double ductility) {
  if (!(loadingRatio > 1.0)) return 0.0;
  if (ductility == 0.0) return 1.0;
  return 1.0 - std::exp(-(loadingRatio - 1.0) / ductility) / loadingRatio;
}

void advanceBondFailure(const BondFailureConstants& c, const BondSoftening& bond, const BondFaceStrains& e,
                        BondFailureState& state) {
  const double loadingRatio = faceLoadingRatio(c, bond.modulus, bond.strengthScale, e);
  if (!(loadingRatio > state.maxLoadingRatio)) return;  // within the history's rounding
  state.maxLoadingRatio = loadingRatio;
  state.damage = std::max(state.damage, softeningDamage(loadingRatio, bond.ductility));
}

}  // namespace polycrack

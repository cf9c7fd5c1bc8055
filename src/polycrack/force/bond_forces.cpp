#include "polycrack/force/bond_forces.hpp"

#include <cmath>

#include "polycrack/core/parallel.hpp"
#include "polycrack/core/small_angle.hpp"
#include "polycrack/core/wrap_angle.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack {
double beamShearFlexibility(const BondParameters& p) {
  if (p.model != BondModel::Beam || p.beamTheory == BeamTheory::EulerBernoulli) return 0.0;
  return 2.0 * (1.0 + p.poissonRatio) / p.shearFactor;  // E / (kappa G), G = E / (2 (1 + nu))
}

std::uint32_t addBond(System& s, std::uint32_t i, std::uint32_t j, double h, double bondModulus,
                      double shearFlexibility) {
  POLYCRACK_ASSERT(i != j && i < s.particleCount() && j < s.particleCount(), "bond ends must be two particles");
  if (i > j) std::swap(i, j);
  BondArrays& b = s.bonds;
  const Vec2 d = s.position[j] - s.position[i];
  const double restLength = length(d);
  POLYCRACK_ASSERT(restLength > 0.0, "bonded centroids must differ");
  const double area = h * s.thickness;                    // A_b = h d
  const double secondMoment = s.thickness * h * h * h / 12.0;  // I_b = d h^3 / 12
  const double slenderness = h / restLength;
  const double phi = shearFlexibility * slenderness * slenderness;  // 12 E I / (kappa G A L0^2)
  b.first.push_back(i);
  b.second.push_back(j);
  b.restLength.push_back(restLength);
  b.sharedEdgeLength.push_back(h);
  b.axialStiffness.push_back(bondModulus * area / restLength);
  b.bendingStiffness.push_back(bondModulus * secondMoment / restLength / (1.0 + phi));
  b.shearParameter.push_back(phi);
  b.restChordDirection.push_back((1.0 / restLength) * d);
  b.reducedMass.push_back(s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]));
  b.strengthFactor.push_back(1.0);
  b.broken.push_back(0);
  b.justBroken.push_back(0);
  b.breakEnergy.push_back(0.0);
  b.breakForce.push_back({});
  b.strain.push_back(0.0);
  b.forceOnFirst.push_back({});
  b.torqueFirst.push_back(0.0);
  b.torqueSecond.push_back(0.0);
  return static_cast<std::uint32_t>(b.size() - 1);
}

bool evaluateBond(System& s, std::size_t k) {
  BondArrays& b = s.bonds;
  const BondLaw& law = s.bondLaw;
  const bool beams = law.model == BondModel::Beam;
  const std::uint32_t i = b.first[k], j = b.second[k];
  const Vec2 d = s.position[j] - s.position[i];
  const double L = length(d);
  const Vec2 e = (1.0 / L) * d;
  const double L0 = b.restLength[k];
  const double strain = (L - L0) / L0;
  b.strain[k] = strain;

  // end rotations relative to the chord (co-rotational frame), beams only
  double thetaI = 0.0, thetaJ = 0.0;
  if (beams) {
    // the chord's rotation since the start: the angle from its rest direction r0 to d,
    // atan2(r0 x d, r0 . d), small in a test (no difference of two angles near pi)
    const Vec2 r0 = b.restChordDirection[k];
    const double chordRotation = atan2Small(cross(r0, d), dot(r0, d));
    thetaI = wrapAngle(s.angle[i] - chordRotation);
    thetaJ = wrapAngle(s.angle[j] - chordRotation);
  }

  // break rule: bars eps > eps_max; beams (max(eps,0)/eps_max)^2 + max|theta|/theta_max >= 1
  // (Herrmann, Hansen & Roux 1989), with the bond's own eps_max = s_k eps_max, th_max = s_k th_max
  // (s_k = 1 exactly without a mesostructure: the products are then the law's values, bit for bit)
  const double strength = b.strengthFactor[k];
  bool breaks;
  if (beams) {
    breaks = beamReachesBreakRule(strain, thetaI, thetaJ, strength * law.maxStrain, strength * law.maxRotation);
  } else {
    breaks = strain > strength * law.maxStrain;
  }
  if (breaks) {
    // What the break releases (docs/emission.md): the stored energy 1/2 k_a (L - L0)^2, for beams
    // plus the bending energy of the end rotations, U_b = b/2 ((4 + Phi) (th_i^2 + th_j^2)
    // + 2 (2 - Phi) th_i th_j) (the end moments above are -dU_b/dth), and the force slot of the
    // last evaluation before it is zeroed.
    const double stretch = L - L0;
    double energy = 0.5 * b.axialStiffness[k] * stretch * stretch;
    if (beams) {
      const double phi = b.shearParameter[k];
      energy += 0.5 * b.bendingStiffness[k] *
                ((4.0 + phi) * (thetaI * thetaI + thetaJ * thetaJ) + 2.0 * (2.0 - phi) * thetaI * thetaJ);
    }
    b.breakEnergy[k] = energy;
    b.breakForce[k] = b.forceOnFirst[k];
    b.broken[k] = 1;
    b.justBroken[k] = 1;
    b.forceOnFirst[k] = {};
    b.torqueFirst[k] = b.torqueSecond[k] = 0.0;
    return true;
  }

  // axial force N (positive in tension) with optional damping of the elongation rate
  const double elongationRate = dot(s.velocity[j] - s.velocity[i], e);
  const double axial = b.axialStiffness[k] * (L - L0) + b.reducedMass[k] * law.damping * elongationRate;
  Vec2 onFirst = axial * e;
  double torqueI = 0.0, torqueJ = 0.0;
  if (beams) {
    // Timoshenko frame element in the chord frame (e.g. CALFEM beam2t; Przemieniecki 1968,
    // section 5.6), with b = E I / (L0 (1 + Phi)), Phi = 12 E I / (kappa G A L0^2):
    //   end moments on the nodes  tau_i = -b ((4 + Phi) th_i + (2 - Phi) th_j)
    //                             tau_j = -b ((2 - Phi) th_i + (4 + Phi) th_j)
    //   shear pair  -f y on i, +f y on j,  y = perp(e),  f = -(tau_i + tau_j) / L
    //                                                    = 6 b (th_i + th_j) / L
    // Phi = 0 is the Euler-Bernoulli element, bit for bit (4 + 0, 2 - 0 and b / (1 + 0) are
    // exact). The shear pair's lever arm is the current length L, so f L cancels the two end
    // moments and the element exerts no net torque (angular momentum is conserved).
    const double stiffness = b.bendingStiffness[k];
    const double phi = b.shearParameter[k];
    torqueI = -stiffness * ((4.0 + phi) * thetaI + (2.0 - phi) * thetaJ);
    torqueJ = -stiffness * ((2.0 - phi) * thetaI + (4.0 + phi) * thetaJ);
    const double shear = -(torqueI + torqueJ) / L;
    onFirst -= shear * perp(e);
  }
  b.forceOnFirst[k] = onFirst;
  b.torqueFirst[k] = torqueI;
  b.torqueSecond[k] = torqueJ;
  return false;
}

void recordBreaks(System& s) {
  BondArrays& b = s.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!b.justBroken[k]) continue;
    b.justBroken[k] = 0;
    const std::uint32_t i = b.first[k], j = b.second[k];
    const Vec2 d = s.position[j] - s.position[i];
    BondBreak record;
    record.bond = static_cast<std::uint32_t>(k);
    record.step = s.stepCount;
    record.time = s.time;
    record.midpoint = 0.5 * (s.position[i] + s.position[j]);
    record.angle = std::atan2(d.y, d.x);
    record.strain = b.strain[k];
    record.energy = b.breakEnergy[k];
    record.force = b.breakForce[k];
    record.chord = d;
    s.breaks.push_back(record);
  }
}

void evaluateBonds(System& s) {
  BondArrays& b = s.bonds;
  const std::int64_t bondCount = static_cast<std::int64_t>(b.size());
  int newBreaks = 0;
#pragma omp parallel for schedule(static) if (bondCount >= parallelMinimumItems()) num_threads(s.threadCount) \
    reduction(+ : newBreaks)
  for (std::int64_t kk = 0; kk < bondCount; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    if (b.broken[k]) continue;
    if (evaluateBond(s, k)) ++newBreaks;
  }
  // Records in bond order, so that they do not depend on the thread count.
  if (newBreaks > 0) recordBreaks(s);
}

}  // namespace polycrack

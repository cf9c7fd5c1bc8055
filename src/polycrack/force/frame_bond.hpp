#pragma once
// The beams (docs/model.md section 3): the plane frame element between the centroids, in the
// co-rotational chord frame, with the bars' axial spring and damper, breaking at the rule of
// Herrmann, Hansen & Roux (1989). Timoshenko (shear-flexible, Phi = 12 E I / (kappa G A L0^2)
// per bond) or Euler-Bernoulli (Phi = 0); two bond kinds (force/bond_kind.hpp) of one element.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "polycrack/force/bond_kind.hpp"
#include "polycrack/model/parameters.hpp"

namespace polycrack {

// The beam's break rule (Herrmann, Hansen & Roux 1989) for strain eps, end rotations th_i, th_j
// [rad] and the bond's limits eps_max, th_max (> 0):
//   (max(eps, 0) / eps_max)^2 + max(|th_i|, |th_j|) / th_max >= 1,
// evaluated as written, with its two divisions, only near the limit: multiplied out by
// eps_max^2 th_max > 0 the rule reads max(eps, 0)^2 th_max + max|th| eps_max^2 >= eps_max^2 th_max,
// and wherever these products say it is short of the limit by more than kBreakRuleScreen
// (relative) the bond cannot break (the rounding of either form, a few units of 1e-16, lies far
// inside that), so the same decision as the rule alone, bit for bit, without a division for all
// but the few bonds about to break. NaN and infinite inputs take the rule itself or, where a
// product is NaN, give false as the rule does.
inline constexpr double kBreakRuleScreen = 1e-9;
inline bool beamReachesBreakRule(double strain, double thetaI, double thetaJ, double strainLimit,
                                 double rotationLimit) {
  const double stretch = strain > 0.0 ? strain : 0.0;
  const double rotation = std::max(std::abs(thetaI), std::abs(thetaJ));
  const double strainLimitSquared = strainLimit * strainLimit;
  const double scale = strainLimitSquared * rotationLimit;
  // (Only where the products are far from underflow: the limits of any material are.)
  if (scale > 1e-250 && !(stretch * stretch * rotationLimit + rotation * strainLimitSquared >=
                          (1.0 - kBreakRuleScreen) * scale)) {
    return false;
  }
  const double tension = strain > 0.0 ? strain / strainLimit : 0.0;
  return tension * tension + rotation / rotationLimit >= 1.0;
}

// The frame element's end stiffness in the chord frame (e.g. CALFEM beam2t; Przemieniecki 1968,
// section 5.6), written once for the force and the time-step bound: the end moments on the nodes
//   (tau_i, tau_j) = -b [[4 + Phi, 2 - Phi], [2 - Phi, 4 + Phi]] (th_i, th_j),
//   b = E I / (L0 (1 + Phi))  (BondArrays::bendingStiffness),
// `direct` = 4 + Phi and `carryOver` = 2 - Phi the matrix's entries in units of b. Phi = 0 is the
// Euler-Bernoulli element, bit for bit (4 + 0, 2 - 0 and b / (1 + 0) are exact).
struct FrameEndStiffness {
  double direct = 4.0;     // 4 + Phi [-]
  double carryOver = 2.0;  // 2 - Phi [-]
};
inline FrameEndStiffness frameEndStiffness(double shearParameter) {
  return {4.0 + shearParameter, 2.0 - shearParameter};
}

template <BeamTheory theory>
struct FrameBond {
  static constexpr bool kEndRotations = true;
  static constexpr std::size_t kStateColumns = 0;
  static constexpr std::size_t kConstantColumns = 0;

  // Phi of bond k: its column for Timoshenko, 0 for Euler-Bernoulli.
  static double shearParameter(const BondArrays& b, std::size_t k) {
    if constexpr (theory == BeamTheory::EulerBernoulli) {
      return 0.0;
    } else {
      return b.shearParameter[k];
    }
  }

  static bool evaluate(const BondLaw& law, const BondArrays& b, std::size_t k, const BondDeformation& d,
                       double* /*state*/, BondLoads* loads) {
    // the bond's own limits eps_max = s_k eps_max, th_max = s_k th_max (s_k = 1 exactly without a
    // mesostructure: the products are then the law's values, bit for bit)
    const double strength = b.strengthFactor[k];
    if (beamReachesBreakRule(d.strain, d.rotationFirst, d.rotationSecond, strength * law.maxStrain,
                             strength * law.maxRotation)) {
      return true;
    }
    elasticLoads(law, b, k, d, loads);
    return false;
  }

  // The intact element's loads in deformation d: the axial spring and damper, the end moments
  // and their shear pair.
  static void elasticLoads(const BondLaw& law, const BondArrays& b, std::size_t k, const BondDeformation& d,
                           BondLoads* loads) {
    // the end moments (FrameEndStiffness) and the shear pair -f y on i, +f y on j, y = perp(e),
    // f = -(tau_i + tau_j) / L = 6 b (th_i + th_j) / L. The shear pair's lever arm is the current
    // length L, so f L cancels the two end moments and the element exerts no net torque (angular
    // momentum is conserved).
    const double stiffness = b.bendingStiffness[k];
    const FrameEndStiffness c = frameEndStiffness(shearParameter(b, k));
    const double torqueI = -stiffness * (c.direct * d.rotationFirst + c.carryOver * d.rotationSecond);
    const double torqueJ = -stiffness * (c.carryOver * d.rotationFirst + c.direct * d.rotationSecond);
    const double shear = -(torqueI + torqueJ) / d.length;
    Vec2 onFirst = axialForce(law, b, k, d) * d.direction;
    onFirst -= shear * perp(d.direction);
    loads->forceOnFirst = onFirst;
    loads->torqueFirst = torqueI;
    loads->torqueSecond = torqueJ;
  }

  // The axial spring's energy plus the frame element's bending energy of the end rotations,
  // U_b = b/2 ((4 + Phi) (th_i^2 + th_j^2) + 2 (2 - Phi) th_i th_j) (the end moments of evaluate
  // are -dU_b/dth).
  static double storedEnergy(const BondArrays& b, std::size_t k, const BondDeformation& d) {
    const FrameEndStiffness c = frameEndStiffness(shearParameter(b, k));
    const double thI = d.rotationFirst, thJ = d.rotationSecond;
    return axialEnergy(b, k, d) +
           0.5 * b.bendingStiffness[k] * (c.direct * (thI * thI + thJ * thJ) + 2.0 * c.carryOver * thI * thJ);
  }

  // The axial spring and the frame element in the end rotations th_i = phi_i - psi,
  // th_j = phi_j - psi, psi = n . (u_j - u_i) / L0 (n = perp(e)):
  //   K_beam = B^T C B,  B = [[n/L0, 1/rho_i, -n/L0, 0], [n/L0, 0, -n/L0, 1/rho_j]] (columns x, s),
  //   C = b [[4 + Phi, 2 - Phi], [2 - Phi, 4 + Phi]]  (FrameEndStiffness),
  // which holds 12 b / L0^2 in translation across the bond, 6 b / L0 between translation and
  // rotation and (4 + Phi) b, (2 - Phi) b in rotation.
  static void addStiffness(const BondArrays& b, std::size_t k, const BondFrame& frame, ElementMatrix* element) {
    addAxialStiffness(b, k, frame, element);
    const Vec2 n = perp(frame.direction);
    const double L = b.restLength[k];
    const ElementVector rotationI{n.x / L, n.y / L, 1.0 / frame.gyrationFirst, -n.x / L, -n.y / L, 0.0};
    const ElementVector rotationJ{n.x / L, n.y / L, 0.0, -n.x / L, -n.y / L, 1.0 / frame.gyrationSecond};
    const FrameEndStiffness c = frameEndStiffness(shearParameter(b, k));
    const double direct = b.bendingStiffness[k] * c.direct, carryOver = b.bendingStiffness[k] * c.carryOver;
    for (int r = 0; r < 6; ++r) {
      for (int col = 0; col < 6; ++col) {
        (*element)[r][col] += direct * (rotationI[r] * rotationI[col] + rotationJ[r] * rotationJ[col]) +
                              carryOver * (rotationI[r] * rotationJ[col] + rotationJ[r] * rotationI[col]);
      }
    }
  }
};

using TimoshenkoBond = FrameBond<BeamTheory::Timoshenko>;
using EulerBernoulliBond = FrameBond<BeamTheory::EulerBernoulli>;

}  // namespace polycrack

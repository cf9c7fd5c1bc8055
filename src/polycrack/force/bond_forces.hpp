#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "polycrack/model/parameters.hpp"

namespace polycrack {
struct System;

// The beam's shear flexibility E_b / (kappa G_b) = 2 (1 + nu_b) / kappa [-] of the parameters: the
// factor in Phi = 12 E_b I_b / (kappa G_b A_b L0^2) = (E_b / (kappa G_b)) (h / L0)^2 (I_b / A_b =
// h^2 / 12). 0 for Euler-Bernoulli beams and for bars, whose bonds then have Phi = 0.
double beamShearFlexibility(const BondParameters& parameters);

// Adds a bond between particles i and j that share an edge of length h [m]; E_b [Pa] the bond
// modulus, shearFlexibility E_b / (kappa G_b) [-] (beamShearFlexibility; 0: Euler-Bernoulli).
// Rest length = current centroid distance, A_b = h d, I_b = d h^3 / 12,
// Phi = shearFlexibility (h / L0)^2. Returns its index.
std::uint32_t addBond(System& system, std::uint32_t i, std::uint32_t j, double sharedEdgeLength,
                      double bondModulus, double shearFlexibility = 0.0);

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

// Stage "bond forces": reads positions, velocities and angles; writes each intact bond's force
// slot and strain, flags bonds that reach their break rule (they carry no force from this step
// on) and appends their BondBreak records in bond order.
void evaluateBonds(System& system);

// The pieces of evaluateBonds, for the step's fused sweep (sim/step): evaluateBond evaluates the
// intact bond k (force slot, strain, break rule) and returns true when it broke now (flagged
// justBroken); recordBreaks appends the records of the flagged bonds in bond order and clears
// the flags.
bool evaluateBond(System& system, std::size_t k);
void recordBreaks(System& system);

}  // namespace polycrack

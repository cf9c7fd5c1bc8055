#pragma once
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

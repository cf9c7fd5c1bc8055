#pragma once
#include <cstddef>
#include <cstdint>

namespace polycrack {
struct System;

// Adds a bond between particles i and j that share an edge of length h [m]; E_b [Pa] the bond
// modulus. Rest length = current centroid distance, A_b = h d, I_b = d h^3 / 12. Returns its index.
std::uint32_t addBond(System& system, std::uint32_t i, std::uint32_t j, double sharedEdgeLength,
                      double bondModulus);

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

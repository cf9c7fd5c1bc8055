#pragma once
// The beams with the bond failure surface (force/surface_bond.hpp, docs/model.md section 3) at
// given strengths, for the tests that need bonds to soften and break within a short run.
#include "polycrack/model/parameters.hpp"

namespace polycrack::testing {

// bonds.model = "beam", bonds.failure = "surface" with f_t, f_s, f_c [Pa] and G_F [N/m].
inline void useFailureSurface(SimulationParameters* p, double tensileStrength, double shearStrength,
                              double compressiveStrength, double fractureEnergy) {
  p->bonds.model = BondModel::Beam;
  p->bonds.failure = BondFailure::Surface;
  p->bonds.surface.tensileStrength = tensileStrength;
  p->bonds.surface.shearStrength = shearStrength;
  p->bonds.surface.compressiveStrength = compressiveStrength;
  p->bonds.surface.fractureEnergy = fractureEnergy;
}

}  // namespace polycrack::testing

#pragma once
// The bond material of the one-bond tests of the 3D bond laws (force3d/): E0 = 30 GPa, the facet's
// shear and rotation ratios away from their defaults (0.3, 0.8) so that a test sees each factor,
// the Timoshenko beam's nu = 0.2 and kappa = 5/6.
#include "polycrack/force3d/bond_laws3d.hpp"

namespace polycrack::testing {

inline BondMaterial3D oneBondMaterial3D() {
  BondMaterial3D m;
  m.modulus = 30e9;
  m.shearRatio = 0.3;
  m.rotationRatio = 0.8;
  m.poissonRatio = 0.2;
  m.shearFactor = 5.0 / 6.0;
  return m;
}

}  // namespace polycrack::testing

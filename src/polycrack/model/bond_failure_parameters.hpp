#pragma once
// The bond failure surface's parameters and the constants its law reads (docs/model.md section 3,
// "The bond failure surface"), as model data: the config's [bonds.surface] values
// (model/parameters.hpp BondParameters::surface) and the bond law's constants the System holds
// (model/bonds.hpp BondLaw::surface). The law itself, and the constants' builder
// bondFailureConstants, are force/bond_failure_surface.
#include <optional>
#include <string>

namespace polycrack {

// The surface's physical parameters, in SI units. Defaults: a starting point for a normal concrete
// to be calibrated (docs/model.md: the bond failure surface), not a calibrated material.
struct BondFailureParameters {
  double tensileStrength = 3.0e6;       // f_t [Pa] (0, inf): normal traction at failure in pure tension
  double shearStrength = 8.1e6;         // s [Pa] (0, inf): cohesion, the shear traction at failure
                                        // without normal traction (LDPM: s / f_t about 2.7)
  double frictionSlope = 0.2;           // mu [-] [0, inf): rise of the shear strength per unit
                                        // compression across the face (tan of the friction angle);
                                        // the surface is convex for mu <= s / (2 f_t)
  double compressiveStrength = 1.5e8;   // sigma_c [Pa] (0, inf): the cap on the normal compression
  double fractureEnergy = 100.0;        // G_F [N/m] (0, inf): energy per face area of full
                                        // separation in pure tension
  double stiffnessRatio = 0.24;         // alpha [-] (0, inf): the bond's shear-to-normal stiffness
                                        // ratio, t_T = alpha E eps_T (LDPM: 0.24)
  double brokenResidual = 0.01;         // r_b [-] (0, 1): a softening bond counts as broken once the
                                        // traction it can still carry is at most r_b of its peak
};

// The parameter of a BondFailureParameters that is out of range: its name (snake_case, as a
// config key would spell it), its value and unit, and what is allowed.
struct BondFailureParameterError {
  std::string name;
  double value = 0.0;
  std::string unit;
  std::string allowed;
  std::string message() const;  // "<name> = <value> <unit>: <allowed>"
};

// The first parameter out of range, in the order of the struct; none when all are valid.
std::optional<BondFailureParameterError> checkBondFailureParameters(const BondFailureParameters& parameters);

// The constants the law reads per call, built once from valid parameters.
struct BondFailureConstants {
  double tensileStrength = 0.0;        // f_t [Pa]
  double fractureEnergy = 0.0;         // G_F [N/m]
  double frictionSlope = 0.0;          // mu [-]
  double stiffnessRatio = 0.0;         // alpha [-]
  double brokenResidual = 0.0;         // r_b [-]
  double inverseTensileStrength = 0.0; // 1 / f_t [1/Pa]
  double inverseShearStrength = 0.0;   // 1 / s [1/Pa]
  double inverseCompressiveStrength = 0.0;  // 1 / sigma_c [1/Pa]
};

}  // namespace polycrack

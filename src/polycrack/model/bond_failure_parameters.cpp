#include "polycrack/model/bond_failure_parameters.hpp"

#include <cmath>
#include <sstream>

namespace polycrack {

std::string BondFailureParameterError::message() const {
  std::ostringstream text;
  text << name << " = " << value;
  if (!unit.empty()) text << " " << unit;
  text << ": " << allowed;
  return text.str();
}

std::optional<BondFailureParameterError> checkBondFailureParameters(const BondFailureParameters& p) {
  const auto positive = [](const char* name, double value, const char* unit) -> std::optional<BondFailureParameterError> {
    if (std::isfinite(value) && value > 0.0) return std::nullopt;
    return BondFailureParameterError{name, value, unit, std::isfinite(value) ? "must be > 0" : "must be a finite number"};
  };
  if (auto error = positive("tensile_strength", p.tensileStrength, "Pa")) return error;
  if (auto error = positive("shear_strength", p.shearStrength, "Pa")) return error;
  if (!std::isfinite(p.frictionSlope) || p.frictionSlope < 0.0) {
    return BondFailureParameterError{"friction_slope", p.frictionSlope, "", "must be >= 0 and finite"};
  }
  if (auto error = positive("compressive_strength", p.compressiveStrength, "Pa")) return error;
  if (auto error = positive("fracture_energy", p.fractureEnergy, "N/m")) return error;
  if (auto error = positive("stiffness_ratio", p.stiffnessRatio, "")) return error;
  if (!std::isfinite(p.brokenResidual) || p.brokenResidual <= 0.0 || p.brokenResidual >= 1.0) {
    return BondFailureParameterError{"broken_residual", p.brokenResidual, "", "must be > 0 and < 1"};
  }
  return std::nullopt;
}

}  // namespace polycrack

#pragma once
// The paper's bar (docs/model.md section 3): an axial spring with an axial damper between the
// centroids, breaking in tension past its strain limit: eps > s_k eps_max. A bond kind
// (force/bond_kind.hpp).
#include <cstddef>

#include "polycrack/force/bond_kind.hpp"

namespace polycrack {

struct BarBond {
  static constexpr bool kEndRotations = false;
  static constexpr std::size_t kStateColumns = 0;
  static constexpr std::size_t kConstantColumns = 0;

  static bool evaluate(const BondLaw& law, const BondArrays& b, std::size_t k, const BondDeformation& d,
                       double* /*state*/, BondLoads* loads) {
    // (s_k = 1 exactly without a mesostructure: the product is then the law's value, bit for bit)
    if (d.strain > b.strengthFactor[k] * law.maxStrain) return true;
    loads->forceOnFirst = axialForce(law, b, k, d) * d.direction;
    loads->torqueFirst = loads->torqueSecond = 0.0;
    return false;
  }

  static double storedEnergy(const BondArrays& b, std::size_t k, const BondDeformation& d) {
    return axialEnergy(b, k, d);
  }

  static void addStiffness(const BondArrays& b, std::size_t k, const BondFrame& frame, ElementMatrix* element) {
    addAxialStiffness(b, k, frame, element);
  }
};

}  // namespace polycrack

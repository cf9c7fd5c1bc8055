#pragma once
// Whether two groups of particles are still joined by a chain of intact bonds: the end criterion
// of the tests that break a specimen in two (tension: the grips; bending: the beam's halves over
// the supports). Union-find over the intact bonds with path halving (Tarjan 1975), O(bonds)
// nearly; the scratch arrays are members, sized once per specimen, so a check allocates nothing
// after the first.
#include <cstdint>
#include <span>
#include <vector>

#include "polycrack/model/system.hpp"

namespace polycrack {

class BondConnectivity {
 public:
  // True when some particle of `first` and some particle of `second` lie in the same component
  // of the graph of the intact bonds of `system`.
  bool joined(const System& system, std::span<const std::uint32_t> first, std::span<const std::uint32_t> second);
  // The same over any lattice: `particleCount` particles, bond k between bondFirst[k] and
  // bondSecond[k], intact where bondBroken[k] == 0 (the 3D System's arrays).
  bool joined(std::size_t particleCount, std::span<const std::uint32_t> bondFirst,
              std::span<const std::uint32_t> bondSecond, std::span<const std::uint8_t> bondBroken,
              std::span<const std::uint32_t> first, std::span<const std::uint32_t> second);

 private:
  std::uint32_t root(std::uint32_t i);
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint8_t> reached_;
};

}  // namespace polycrack

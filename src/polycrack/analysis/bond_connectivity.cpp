#include "polycrack/analysis/bond_connectivity.hpp"

#include <algorithm>

namespace polycrack {

std::uint32_t BondConnectivity::root(std::uint32_t i) {
  while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
  return i;
}

bool BondConnectivity::joined(const System& s, std::span<const std::uint32_t> first,
                              std::span<const std::uint32_t> second) {
  return joined(s.particleCount(), s.bonds.first, s.bonds.second, s.bonds.broken, first, second);
}

bool BondConnectivity::joined(std::size_t particleCount, std::span<const std::uint32_t> bondFirst,
                              std::span<const std::uint32_t> bondSecond, std::span<const std::uint8_t> bondBroken,
                              std::span<const std::uint32_t> first, std::span<const std::uint32_t> second) {
  parent_.resize(particleCount);
  for (std::uint32_t i = 0; i < particleCount; ++i) parent_[i] = i;
  for (std::size_t k = 0; k < bondFirst.size(); ++k) {
    if (bondBroken[k]) continue;
    const std::uint32_t a = root(bondFirst[k]), b = root(bondSecond[k]);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  reached_.assign(particleCount, 0);
  for (std::uint32_t i : first) reached_[root(i)] = 1;
  for (std::uint32_t i : second) {
    if (reached_[root(i)]) return true;
  }
  return false;
}

}  // namespace polycrack

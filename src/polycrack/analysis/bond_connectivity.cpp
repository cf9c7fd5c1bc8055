#include "polycrack/analysis/bond_connectivity.hpp"

#include <algorithm>

namespace polycrack {

std::uint32_t BondConnectivity::root(std::uint32_t i) {
  while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
  return i;
}

bool BondConnectivity::joined(const System& s, std::span<const std::uint32_t> first,
                              std::span<const std::uint32_t> second) {
  parent_.resize(s.particleCount());
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) parent_[i] = i;
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    if (s.bonds.broken[k]) continue;
    const std::uint32_t a = root(s.bonds.first[k]), b = root(s.bonds.second[k]);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  reached_.assign(s.particleCount(), 0);
  for (std::uint32_t i : first) reached_[root(i)] = 1;
  for (std::uint32_t i : second) {
    if (reached_[root(i)]) return true;
  }
  return false;
}

}  // namespace polycrack

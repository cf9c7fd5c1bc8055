#pragma once
// Per-pair memory of the narrow phase between steps (MODEL.md section 5 level 3): the last
// separating direction of a pair, or the fact that it overlapped. A separated pair then usually
// needs one separating-vector iteration, and a pair that overlapped goes straight to clipping.
// Stored per lower particle index in a fixed number of slots (no hash, no allocation once
// sized); a pair that does not fit is simply not remembered. Two generations: read the previous
// step's, write the current one.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

struct PairMemory {
  std::uint32_t partner = 0;
  bool overlapped = false;  // the pair overlapped in the previous step
  Vec2 direction{};         // last separating direction (valid when !overlapped)
};

class SeparationCache {
 public:
  static constexpr int kSlotsPerParticle = 12;

  std::size_t size() const { return previousCount_.size(); }
  void resize(std::size_t particles) {
    previousCount_.assign(particles, 0);
    currentCount_.assign(particles, 0);
    previous_.resize(particles * kSlotsPerParticle);
    current_.resize(particles * kSlotsPerParticle);
  }
  // Memory of the pair (i, j), i < j, from the previous step, or nullptr.
  const PairMemory* find(std::uint32_t i, std::uint32_t j) const {
    const PairMemory* slots = &previous_[static_cast<std::size_t>(i) * kSlotsPerParticle];
    for (int k = 0; k < previousCount_[i]; ++k) {
      if (slots[k].partner == j) return &slots[k];
    }
    return nullptr;
  }
  // Records the pair for the next step (call in a fixed order for determinism).
  void remember(std::uint32_t i, const PairMemory& memory) {
    std::uint8_t& count = currentCount_[i];
    if (count < kSlotsPerParticle) current_[static_cast<std::size_t>(i) * kSlotsPerParticle + count++] = memory;
  }
  // Checkpoints (sim/system_state): between steps the current generation is empty, so the
  // previous one is the whole state. Records of particle i: previousRecords(i, &n), n of them.
  const PairMemory* previousRecords(std::uint32_t i, int* n) const {
    *n = previousCount_[i];
    return &previous_[static_cast<std::size_t>(i) * kSlotsPerParticle];
  }
  // Replaces the previous generation of particle i (at most kSlotsPerParticle records) and
  // empties its current one.
  void restorePrevious(std::uint32_t i, const PairMemory* records, int n) {
    std::copy(records, records + n, &previous_[static_cast<std::size_t>(i) * kSlotsPerParticle]);
    previousCount_[i] = static_cast<std::uint8_t>(n);
    currentCount_[i] = 0;
  }

  // Makes this step's records the previous generation and starts an empty one.
  void advance() {
    previous_.swap(current_);
    previousCount_.swap(currentCount_);
    std::fill(currentCount_.begin(), currentCount_.end(), std::uint8_t{0});
  }

 private:
  std::vector<PairMemory> previous_, current_;
  std::vector<std::uint8_t> previousCount_, currentCount_;
};

}  // namespace polycrack

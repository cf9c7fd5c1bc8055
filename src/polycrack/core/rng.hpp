#pragma once
// Reproducible random numbers on every platform: the engine is std::mt19937_64, whose output
// sequence the C++ standard fixes; the mapping to doubles is our own (std distributions differ
// between standard libraries, docs/model.md section 2).
#include <cstdint>
#include <random>

namespace polycrack {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform double in [0, 1): the top 53 bits of one 64-bit draw, times 2^-53. Exact, portable.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform double in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace polycrack

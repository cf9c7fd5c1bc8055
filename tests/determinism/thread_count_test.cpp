// Determinism: the same config gives a bit-identical state for 1 and 2 threads (docs/style.md: each
// contact and bond writes its own slot; the gather sums in slot order). The specimen is large
// enough (2,500 particles, about 8,000 candidate pairs) that every parallel loop really forks.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

// FNV-1a over the raw bytes of the hot state.
std::uint64_t stateHash(const System& s) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  mix(s.position.data(), s.position.size() * sizeof(Vec2));
  mix(s.velocity.data(), s.velocity.size() * sizeof(Vec2));
  mix(s.angle.data(), s.angle.size() * sizeof(double));
  mix(s.angularVelocity.data(), s.angularVelocity.size() * sizeof(double));
  mix(s.force.data(), s.force.size() * sizeof(Vec2));
  mix(s.bonds.broken.data(), s.bonds.broken.size());
  return h;
}

std::uint64_t runWithThreads(int threads) {
  omp_set_num_threads(threads);
  SimulationParameters p;
  p.specimen.particleSize = 0.002;
  p.material.normalDamping = 1.0e5;
  p.material.tangentialDamping = 1.0e5;
  p.bonds.damping = 1.0e5;
  p.loading.velocity = 5.0;  // fast, so that 200 steps reach contact everywhere and break bars
  p.bonds.maxStrain = 1e-5;
  p.output.every = 100;
  p.run.maxSteps = 200;
  LabTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  EXPECT_GT(test.system().breaks.size(), 0u) << "the test must exercise breaking";
  return stateHash(test.system());
}

TEST(Determinism, BitIdenticalForOneAndTwoThreads) {
  const std::uint64_t one = runWithThreads(1);
  const std::uint64_t two = runWithThreads(2);
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace polycrack

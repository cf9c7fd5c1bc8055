// Determinism: the same config gives a bit-identical state for 1 and 2 threads, and for any split
// of the sweep into ranges (docs/style.md: each
// contact and bond writes its own slot; the gather sums in slot order). The specimen is large
// enough (2,500 particles, about 8,000 candidate pairs) that every parallel loop really forks.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "polycrack/core/rng.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/step.hpp"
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

SimulationParameters fastParameters() {
  SimulationParameters p;
  p.specimen.particleSize = 0.002;
  p.material.normalDamping = 1.0e5;
  p.material.tangentialDamping = 1.0e5;
  p.bonds.damping = 1.0e5;
  p.loading.velocity = 5.0;  // fast, so that 200 steps reach contact everywhere and break bars
  p.bonds.maxStrain = 1e-5;
  p.output.every = 100;
  p.run.maxSteps = 200;
  return p;
}

std::uint64_t runWithThreads(int threads) {
  omp_set_num_threads(threads);
  const SimulationParameters p = fastParameters();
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

constexpr int kSteps = 200;

// The sweep's particle ranges (sim/particle_sweep, balanced step by step by the threads'
// timings) decide only which thread evaluates what. Two threads with a random split at every
// step, empty ranges included, give the state of one thread bit for bit; and the balancing keeps
// the ranges a partition of the particles, in order.
TEST(Determinism, AnySplitOfTheSweepGivesTheSameBits) {
  const SimulationParameters p = fastParameters();
  const System start = LabTest(p, generateSpecimen(p.specimen)).system();
  omp_set_num_threads(1);
  System one = start;
  for (int k = 0; k < kSteps; ++k) step(one);
  ASSERT_GT(one.breaks.size(), 0u) << "the test must exercise breaking";

  omp_set_num_threads(2);
  System split = start;
  Rng rng(3);
  const std::uint32_t n = split.particleCount();
  for (int k = 0; k < kSteps; ++k) {
    // A random boundary, one step in eight at an end (a thread with an empty range).
    const double u = rng.uniform(0.0, 1.0);
    const std::uint32_t boundary = u < 0.0625 ? 0u : (u < 0.125 ? n : static_cast<std::uint32_t>(rng.uniform(0.0, n)));
    split.sweepRanges.start = {0u, boundary, n};
    split.sweepRanges.seconds = {0.0, 0.0};
    step(split);
  }
  EXPECT_EQ(stateHash(one), stateHash(split));
  EXPECT_EQ(one.breaks.size(), split.breaks.size());

  System balanced = start;
  for (int k = 0; k < kSteps; ++k) {
    step(balanced);
    const std::vector<std::uint32_t>& r = balanced.sweepRanges.start;
    ASSERT_EQ(r.size(), 3u);
    ASSERT_EQ(r.front(), 0u);
    ASSERT_EQ(r.back(), n);
    ASSERT_LE(r[0], r[1]);
    ASSERT_LE(r[1], r[2]);
  }
  EXPECT_EQ(stateHash(one), stateHash(balanced));
  omp_set_num_threads(1);
}

}  // namespace
}  // namespace polycrack

// Determinism: the same config gives a bit-identical state for 1 and 2 threads, and for any split
// of the sweep into ranges (docs/style.md: each
// contact and bond writes its own slot; the gather sums in slot order). The specimen is large
// enough (2,500 particles, about 8,000 candidate pairs) that every parallel loop really forks.
// A test's thread count is its own (run.threads -> System::threadCount): two tests in one process
// each run with theirs. Without OpenMP (POLYCRACK_OPENMP=OFF) there is one thread: these skip.
#include <gtest/gtest.h>

#include <cstring>

#include "polycrack/core/parallel.hpp"
#include "polycrack/core/rng.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/sim/step_workspace.hpp"

#include "support/surface_bonds.hpp"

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

#define POLYCRACK_SKIP_WITHOUT_THREADS()                                                         \
  if (!parallelThreadsAvailable()) GTEST_SKIP() << "built without OpenMP (POLYCRACK_OPENMP=OFF): one thread only"

// The beams with the failure surface (force/surface_bond.hpp), weak enough that 200 steps soften
// and break bonds: f_t 0.1 MPa at E_b 17.5 GPa is a peak strain of 5.7e-6, and G_F 0.01 N/m gives
// l_ch = 2 E_b G_F / f_t^2 = 35 mm, bonds of m about 5-10 that soften over tens of peak strains.
SimulationParameters surfaceParameters() {
  SimulationParameters p = fastParameters();
  testing::useFailureSurface(&p, 0.1e6, 0.27e6, 5.0e6, 0.01);  // f_t, f_s, f_c [Pa], G_F [N/m]
  return p;
}

std::uint64_t lawStateHash(const System& s) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(s.bonds.lawState.data());
  for (std::size_t i = 0; i < s.bonds.lawState.size() * sizeof(double); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

std::uint64_t runWithThreads(int threads, SimulationParameters p = fastParameters()) {
  p.run.threads = threads;
  LabTest test(p, generateSpecimen(p.specimen));
  EXPECT_EQ(test.system().threadCount, threads);
  while (test.advance()) {
  }
  EXPECT_GT(test.system().breaks.size(), 0u) << "the test must exercise breaking";
  return stateHash(test.system());
}

TEST(Determinism, BitIdenticalForOneAndTwoThreads) {
  POLYCRACK_SKIP_WITHOUT_THREADS();
  const std::uint64_t one = runWithThreads(1);
  const std::uint64_t two = runWithThreads(2);
  EXPECT_EQ(one, two);
}

// The surface kind's state (d, lambda_max per bond) and the breaks it decides: 1 and 2 threads
// bit for bit, with bonds softened (0 < d) and broken.
TEST(Determinism, SurfaceBondsBitIdenticalForOneAndTwoThreads) {
  POLYCRACK_SKIP_WITHOUT_THREADS();
  SimulationParameters p = surfaceParameters();
  const Specimen specimen = generateSpecimen(p.specimen);
  std::uint64_t hashes[2] = {}, stateHashes[2] = {};
  std::size_t softened = 0;
  for (int threads : {1, 2}) {
    p.run.threads = threads;
    LabTest test(p, specimen);
    while (test.advance()) {
    }
    const System& s = test.system();
    EXPECT_GT(s.breaks.size(), 0u) << "the test must exercise breaking";
    softened = 0;
    for (std::size_t k = 0; k < s.bonds.size(); ++k) softened += !s.bonds.broken[k] && s.bonds.lawState[2 * k] > 0.0;
    hashes[threads - 1] = stateHash(s);
    stateHashes[threads - 1] = lawStateHash(s);
  }
  EXPECT_GT(softened, 0u) << "the test must exercise softening";
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(stateHashes[0], stateHashes[1]);
}

constexpr int kSteps = 200;

// The sweep's particle ranges (sim/particle_sweep, balanced step by step by the threads'
// timings) decide only which thread evaluates what. Two threads with a random split at every
// step, empty ranges included, give the state of one thread bit for bit; and the balancing keeps
// the ranges a partition of the particles, in order.
TEST(Determinism, AnySplitOfTheSweepGivesTheSameBits) {
  POLYCRACK_SKIP_WITHOUT_THREADS();
  const SimulationParameters p = fastParameters();
  System start = LabTest(p, generateSpecimen(p.specimen)).system();
  start.threadCount = 1;
  System one = start;
  for (int k = 0; k < kSteps; ++k) step(one);
  ASSERT_GT(one.breaks.size(), 0u) << "the test must exercise breaking";

  start.threadCount = 2;
  System split = start;
  Rng rng(3);
  const std::uint32_t n = split.particleCount();
  for (int k = 0; k < kSteps; ++k) {
    // A random boundary, one step in eight at an end (a thread with an empty range).
    const double u = rng.uniform(0.0, 1.0);
    const std::uint32_t boundary = u < 0.0625 ? 0u : (u < 0.125 ? n : static_cast<std::uint32_t>(rng.uniform(0.0, n)));
    stepWorkspace(split).sweepRanges.start = {0u, boundary, n};
    stepWorkspace(split).sweepRanges.seconds = {0.0, 0.0};
    step(split);
  }
  EXPECT_EQ(stateHash(one), stateHash(split));
  EXPECT_EQ(one.breaks.size(), split.breaks.size());

  System balanced = start;
  for (int k = 0; k < kSteps; ++k) {
    step(balanced);
    const std::vector<std::uint32_t>& r = stepWorkspace(balanced).sweepRanges.start;
    ASSERT_EQ(r.size(), 3u);
    ASSERT_EQ(r.front(), 0u);
    ASSERT_EQ(r.back(), n);
    ASSERT_LE(r[0], r[1]);
    ASSERT_LE(r[1], r[2]);
  }
  EXPECT_EQ(stateHash(one), stateHash(balanced));
}

// Two tests in one process, one of 1 thread and one of 2, stepped in turns: each sweep runs with
// its test's team (observed: the team that OpenMP formed, SweepRanges::team), whichever test was
// built last, and both end in the state of a test run alone.
TEST(Determinism, TwoTestsInOneProcessRunWithTheirOwnThreadCounts) {
  POLYCRACK_SKIP_WITHOUT_THREADS();
  SimulationParameters p1 = fastParameters(), p2 = fastParameters();
  p1.run.threads = 1;
  p2.run.threads = 2;
  const Specimen specimen = generateSpecimen(p1.specimen);
  LabTest one(p1, specimen);
  LabTest two(p2, specimen);
  bool running = true;
  int rows = 0;
  while (running) {
    const bool oneRuns = one.advance();
    EXPECT_EQ(one.system().workspace().sweepRanges.team, 1) << "row " << rows;
    const bool twoRuns = two.advance();
    EXPECT_EQ(two.system().workspace().sweepRanges.team, 2) << "row " << rows;
    ASSERT_EQ(oneRuns, twoRuns);
    running = oneRuns;
    ++rows;
  }
  EXPECT_GE(rows, 2);
  EXPECT_EQ(stateHash(one.system()), stateHash(two.system()));
  EXPECT_EQ(stateHash(one.system()), runWithThreads(2));
}

}  // namespace
}  // namespace polycrack

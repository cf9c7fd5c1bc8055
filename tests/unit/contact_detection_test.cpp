// Multilevel contact detection (linked cells, bounding circles, separating vector with cached
// directions, separating axis, clipping) finds exactly the overlapping pairs that brute force
// finds (all n^2/2 pairs clipped), on a random packing of 2,500 polygons, also after motion.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/sim/step.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet bruteForceOverlaps(const System& s) {
  PairSet pairs;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    for (std::uint32_t j = i + 1; j < s.particleCount(); ++j) {
      if (overlapArea(s.worldPolygon[i], s.worldPolygon[j]) > 0.0) pairs.insert({i, j});
    }
  }
  return pairs;
}

PairSet detectedOverlaps(const System& s) {
  PairSet pairs;
  const auto& slots = s.workspace().contacts.particlePairs;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    if (slots[k].active) pairs.insert({s.workspace().candidates.first[k], s.workspace().candidates.second[k]});
  }
  return pairs;
}

// 50 x 50 random polygons (3-12 vertices, radius 0.4-1.0 of the spacing, so neighbours often
// overlap and sizes differ) at jittered grid positions.
System randomPacking() {
  System s;
  s.thickness = 0.1;
  s.contactLaw = {0.0, s.thickness, 0.0, 0.0, 0.0};  // no forces: the motion is prescribed
  Rng rng(7);
  const double spacing = 1.0e-3;
  for (int row = 0; row < 50; ++row) {
    for (int col = 0; col < 50; ++col) {
      const Vec2 c{(col + rng.uniform(-0.3, 0.3)) * spacing, (row + rng.uniform(-0.3, 0.3)) * spacing};
      const int n = 3 + static_cast<int>(rng.uniform(0.0, 10.0));
      addParticle(s, testing::randomConvexPolygon(rng, n, spacing * rng.uniform(0.4, 1.0), c), 2400.0);
    }
  }
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    s.velocity[i] = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    s.angularVelocity[i] = rng.uniform(-2000.0, 2000.0);
  }
  return s;
}

TEST(ContactDetection, SameOverlappingPairsAsBruteForce) {
  System s = randomPacking();
  computeForces(s);
  const PairSet expected = bruteForceOverlaps(s);
  ASSERT_GT(expected.size(), 2000u) << "the packing must be dense enough to test anything";
  EXPECT_EQ(detectedOverlaps(s), expected);
}

TEST(ContactDetection, SameOverlappingPairsAfterMotion) {
  // 300 steps of 1e-6 s at up to 1.4 m/s and 2000 rad/s: each particle moves up to about 0.4
  // of the spacing and turns by up to 0.6 rad, so pairs enter and leave contact and the cached
  // separating directions go stale.
  System s = randomPacking();
  s.timeStep = 1.0e-6;
  computeForces(s);
  for (int block = 0; block < 3; ++block) {
    for (int n = 0; n < 100; ++n) step(s);
    EXPECT_EQ(detectedOverlaps(s), bruteForceOverlaps(s)) << "after " << s.stepCount << " steps";
  }
  const NarrowPhaseStatistics& stats = s.workspace().narrowPhaseStatistics;
  EXPECT_GT(stats.separatedByVector, 0u);
}

}  // namespace
}  // namespace polycrack

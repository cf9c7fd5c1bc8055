// The Verlet neighbour list (contact/neighbour_list): after motion it still lists every pair
// whose bounding circles overlap (brute force over all pairs), sorted by (i, j); it is rebuilt
// only when a centroid has moved more than half the skin; and the forces do not depend on when
// it was rebuilt: a run that rebuilds it every step gives the same bits as one that keeps it, nor
// on the separated pairs' clearances: a run that tests every pair every step gives the same bits
// as one that skips pairs by them.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "polycrack/sim/step.hpp"
#include "polycrack/sim/step_workspace.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

// 30 x 30 random polygons (4-9 vertices) at jittered grid positions, with random velocities
// (up to 2 m/s) and spins, under a contact law with forces (so that the gather matters).
System movingPacking() {
  System s;
  s.thickness = 0.1;
  s.contactLaw = {1.0e7, s.thickness, 1.0e5, 1.0e5, 0.3};  // soft: the motion stays smooth
  Rng rng(11);
  const double spacing = 1.0e-3;
  for (int row = 0; row < 30; ++row) {
    for (int col = 0; col < 30; ++col) {
      const Vec2 c{(col + rng.uniform(-0.2, 0.2)) * spacing, (row + rng.uniform(-0.2, 0.2)) * spacing};
      const int n = 4 + static_cast<int>(rng.uniform(0.0, 6.0));
      addParticle(s, testing::randomConvexPolygon(rng, n, spacing * rng.uniform(0.45, 0.6), c), 2400.0);
    }
  }
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    s.velocity[i] = {rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)};
    s.angularVelocity[i] = rng.uniform(-1000.0, 1000.0);
  }
  s.timeStep = 2.0e-7;
  return s;
}

TEST(NeighbourList, ListsEveryPairWithinReachSortedAfterMotion) {
  System s = movingPacking();
  computeForces(s);
  for (int n = 0; n < 600; ++n) step(s);
  const CandidatePairs& c = stepWorkspace(s).candidates;
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::size_t k = 0; k < c.size(); ++k) {
    listed.insert({c.first[k], c.second[k]});
    if (k > 0) {
      ASSERT_TRUE(c.first[k - 1] < c.first[k] || (c.first[k - 1] == c.first[k] && c.second[k - 1] < c.second[k]))
          << "slot " << k << " out of (i, j) order";
    }
  }
  std::size_t withinReach = 0;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    for (std::uint32_t j = i + 1; j < s.particleCount(); ++j) {
      const double reach = s.boundingRadius[i] + s.boundingRadius[j];
      if (lengthSquared(s.position[j] - s.position[i]) >= reach * reach) continue;
      ++withinReach;
      EXPECT_TRUE(listed.count({i, j})) << "pair (" << i << ", " << j << ") within reach but not listed";
    }
  }
  EXPECT_GT(withinReach, 1000u) << "the packing must be dense enough to test anything";
  // Over 600 steps a particle moves up to 2.4e-4 m, several half skins (0.05 R ~ 3e-5 m):
  // rebuilt more than once, but far less often than every step.
  EXPECT_GT(stepWorkspace(s).neighbours.builds, 1);
  EXPECT_LT(stepWorkspace(s).neighbours.builds, 300);
}

TEST(NeighbourList, ForcesDoNotDependOnWhenTheListWasRebuilt) {
  System kept = movingPacking();
  System rebuilt = movingPacking();
  computeForces(kept);
  computeForces(rebuilt);
  for (int n = 0; n < 300; ++n) {
    step(kept);
    stepWorkspace(rebuilt).neighbours.valid = false;  // rebuild at every step
    step(rebuilt);
  }
  ASSERT_LT(stepWorkspace(kept).neighbours.builds, stepWorkspace(rebuilt).neighbours.builds);
  for (std::uint32_t i = 0; i < kept.particleCount(); ++i) {
    ASSERT_EQ(kept.position[i], rebuilt.position[i]) << "particle " << i;
    ASSERT_EQ(kept.force[i], rebuilt.force[i]) << "particle " << i;
    ASSERT_EQ(kept.torque[i], rebuilt.torque[i]) << "particle " << i;
  }
  EXPECT_GT(stepWorkspace(kept).contacts.activeCount, 500u);
}

// The clearances (contact/pair_memory) only skip pairs that are apart, and inside checks of
// chains that still hold: a run that forgets every clearance before each step, so that every pair
// is tested in full, gives the same bits as one that skips by them, while the skipping run did
// skip most of its separated pairs and holds deep chains.
TEST(NeighbourList, ForcesDoNotDependOnTheClearances) {
  System skipping = movingPacking();
  System testing = movingPacking();
  computeForces(skipping);
  computeForces(testing);
  std::size_t skipped = 0, separated = 0;
  for (int n = 0; n < 300; ++n) {
    step(skipping);
    for (PairMemory& m : stepWorkspace(testing).pairMemory) m.clearance = 0.0;
    step(testing);
    const NarrowPhaseStatistics& a = stepWorkspace(skipping).narrowPhaseStatistics;
    skipped += a.separatedByClearance;
    separated += a.separatedByClearance + a.separatedByCircle + a.separatedByVector + a.separatedByAxis;
    ASSERT_EQ(stepWorkspace(testing).narrowPhaseStatistics.separatedByClearance, 0u);
  }
  for (std::uint32_t i = 0; i < skipping.particleCount(); ++i) {
    ASSERT_EQ(skipping.position[i], testing.position[i]) << "particle " << i;
    ASSERT_EQ(skipping.force[i], testing.force[i]) << "particle " << i;
    ASSERT_EQ(skipping.torque[i], testing.torque[i]) << "particle " << i;
  }
  EXPECT_GT(stepWorkspace(skipping).contacts.activeCount, 500u);
  // Overlapping pairs whose chain depth holds: their next step checks the remembered crossings
  // without the chain vertices' inside tests.
  std::size_t deepChains = 0;
  for (std::size_t k = 0; k < stepWorkspace(skipping).candidates.size(); ++k) {
    const PairMemory& m = stepWorkspace(skipping).pairMemory[k];
    const double travelled = stepWorkspace(skipping).travel.travel[stepWorkspace(skipping).candidates.first[k]] +
                             stepWorkspace(skipping).travel.travel[stepWorkspace(skipping).candidates.second[k]];
    deepChains += m.overlapped() && travelled < m.clearance;
  }
  EXPECT_GT(deepChains, stepWorkspace(skipping).contacts.activeCount / 4);
  // At up to 2 m/s and 1000 rad/s a particle travels up to about 6e-7 m per step against gaps of
  // up to a few 1e-4 m: most separated pairs wait hundreds of steps between two tests.
  EXPECT_GT(static_cast<double>(skipped), 0.5 * static_cast<double>(separated));
}

}  // namespace
}  // namespace polycrack

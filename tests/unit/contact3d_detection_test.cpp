// Contact detection for polyhedra (contact3d/): the 3D neighbour list against the brute-force pair
// list, its order, incidence, staleness and the memory it carries; the narrow phase with the
// remembered plane against the overlap computed afresh, on pairs that approach, press and part.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "polycrack/contact3d/narrow_phase3d.hpp"
#include "polycrack/contact3d/neighbour_list3d.hpp"
#include "polycrack/core/rng.hpp"

namespace polycrack {
namespace {

struct Cloud {
  std::vector<Vec3> position;
  std::vector<double> radius;
};

Cloud randomCloud(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.position.push_back({rng.uniform(0.0, 0.05), rng.uniform(0.0, 0.03), rng.uniform(0.0, 0.04)});
    c.radius.push_back(rng.uniform(0.001, 0.003));
  }
  return c;
}

std::vector<NeighbourPair3D> bruteForce(const Cloud& c, double skin) {
  std::vector<NeighbourPair3D> pairs;
  for (std::uint32_t i = 0; i < c.position.size(); ++i) {
    for (std::uint32_t j = i + 1; j < c.position.size(); ++j) {
      const double reach = c.radius[i] + c.radius[j] + skin;
      if (lengthSquared(c.position[j] - c.position[i]) < reach * reach) pairs.push_back({i, j});
    }
  }
  return pairs;
}

TEST(NeighbourList3D, MatchesTheBruteForceList) {
  for (std::size_t n : {1u, 2u, 50u, 800u}) {
    const Cloud c = randomCloud(n, 3 + n);
    NeighbourList3D list;
    const double skin = 0.0003;
    buildNeighbourList3D(c.position.data(), c.radius.data(), n, skin, &list);
    const std::vector<NeighbourPair3D> expected = bruteForce(c, skin);
    ASSERT_EQ(list.pairs.size(), expected.size()) << n;
    EXPECT_TRUE(list.pairs == expected);  // brute force is in (i, j) order
    if (n == 800) {
      EXPECT_GT(expected.size(), 1000u);
    }
    // incidence: first and second ranges, in increasing pair order
    for (std::uint32_t i = 0; i < n; ++i) {
      for (std::uint32_t k = list.firstStart[i]; k < list.firstStart[i + 1]; ++k)
        EXPECT_EQ(list.pairs[k].first, i);
      for (std::uint32_t s = list.secondStart[i]; s < list.secondStart[i + 1]; ++s) {
        EXPECT_EQ(list.pairs[list.asSecond[s]].second, i);
        if (s > list.secondStart[i]) {
          EXPECT_LT(list.asSecond[s - 1], list.asSecond[s]);
        }
      }
    }
    EXPECT_EQ(list.secondStart[n], list.pairs.size());
  }
}

// One far-off particle makes the box huge: the cells grow instead of their number.
TEST(NeighbourList3D, FarParticleKeepsTheCellsFew) {
  Cloud c = randomCloud(200, 9);
  c.position.push_back({1e4, -1e4, 1e4});
  c.radius.push_back(0.002);
  NeighbourList3D list;
  buildNeighbourList3D(c.position.data(), c.radius.data(), c.position.size(), 0.0003, &list);
  EXPECT_TRUE(list.pairs == bruteForce(c, 0.0003));
  EXPECT_LE(list.cellStart.size(), 8 * c.position.size() + 28);
}

TEST(NeighbourList3D, StaleBeyondHalfTheSkinAndMemoryCarried) {
  Cloud c = randomCloud(300, 5);
  NeighbourList3D list;
  const double skin = 0.0004;
  buildNeighbourList3D(c.position.data(), c.radius.data(), c.position.size(), skin, &list);
  EXPECT_FALSE(neighbourList3DIsStale(list, c.position.data(), c.position.size()));
  for (std::size_t k = 0; k < list.pairs.size(); ++k) {
    list.memory[k].state = PairMemory3D::kPlane;
    list.memory[k].plane.offset = static_cast<double>(k);
  }
  const std::vector<NeighbourPair3D> before = list.pairs;
  std::vector<Vec3> moved = c.position;
  moved[17].x += 0.49 * skin;
  EXPECT_FALSE(neighbourList3DIsStale(list, moved.data(), moved.size()));
  moved[17].x += 0.02 * skin;
  EXPECT_TRUE(neighbourList3DIsStale(list, moved.data(), moved.size()));
  EXPECT_TRUE(neighbourList3DIsStale(list, moved.data(), moved.size() - 1));
  // move particle 17 far away: its pairs go, the others keep their memory
  moved[17] = {1.0, 1.0, 1.0};
  buildNeighbourList3D(moved.data(), c.radius.data(), moved.size(), skin, &list);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < list.pairs.size(); ++k) {
    const auto old = std::lower_bound(
        before.begin(), before.end(), list.pairs[k], [](NeighbourPair3D a, NeighbourPair3D b) {
          return a.first < b.first || (a.first == b.first && a.second < b.second);
        });
    if (old != before.end() && *old == list.pairs[k]) {
      ++kept;
      EXPECT_EQ(list.memory[k].state, PairMemory3D::kPlane);
      EXPECT_EQ(list.memory[k].plane.offset, static_cast<double>(old - before.begin()));
    } else {
      EXPECT_EQ(list.memory[k].state, PairMemory3D::kNone);
    }
    EXPECT_NE(list.pairs[k].first, 17u);
    EXPECT_NE(list.pairs[k].second, 17u);
  }
  EXPECT_GT(kept, 100u);
}

// Two boxes turned at random, b moved towards a, through it and away in small steps, turning as
// it goes: at every step the narrow phase's decision is the overlap's own, and where both find
// one it is the same overlap to the bit (the same clip); the remembered plane serves most of the
// steps apart. Where the two disagree (a touch within the clip's tolerance) the volume must be of
// the tolerance's order.
TEST(NarrowPhase3D, AgreesWithTheOverlapAndKeepsThePlane) {
  Rng rng(4);
  NarrowPhase3DCounts counts;
  int disagreements = 0, overlaps = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double s = 0.01;
    Vec3 centroid;
    const PolyhedronShape shape =
        makePolyhedronShape(makeBox({-0.5 * s, -0.4 * s, -0.3 * s}, {0.5 * s, 0.4 * s, 0.3 * s}), &centroid);
    const Matrix3 ra = Matrix3::fromAxisAngle(normalized(Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), 1.0}),
                                              rng.uniform(0, 6));
    const Vec3 axis = normalized(Vec3{1.0, rng.uniform(-1, 1), rng.uniform(-1, 1)});
    const Vec3 xa{0.01, 0.02, 0.03};
    const Vec3 direction = normalized(Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
    ConvexPolyhedron a, b;
    placeShape(shape, xa, ra, &a);
    PairMemory3D memory;
    PolyhedronOverlapScratch scratch, scratchDirect;
    for (int step = 0; step <= 400; ++step) {
      const double travel = -2.0 * s + 4.0 * s * step / 400.0;
      placeShape(shape, xa + (-travel) * direction, Matrix3::fromAxisAngle(axis, 0.002 * step), &b);
      PolyhedronOverlap viaMemory, direct;
      const bool found = narrowPhase3D(a, b, &memory, &scratch, &viaMemory, &counts);
      const bool expected = intersectPolyhedra(a, b, &scratchDirect, &direct);
      if (found != expected) {
        ++disagreements;
        EXPECT_LT(expected ? direct.volume : viaMemory.volume, 1e-12 * s * s * s);
      } else if (found) {
        ++overlaps;
        EXPECT_EQ(viaMemory.volume, direct.volume);
        EXPECT_TRUE(viaMemory.centroid == direct.centroid);
        EXPECT_TRUE(viaMemory.normal == direct.normal);
      }
    }
  }
  EXPECT_GT(overlaps, 1000);
  EXPECT_LE(disagreements, 2);
  EXPECT_GT(counts.planeKept, counts.planeFound);
  EXPECT_GT(counts.spheresApart, 0);
  std::printf(
      "narrow phase: spheres apart %lld, plane kept %lld, plane found %lld, clipped %lld, overlaps %lld\n",
      static_cast<long long>(counts.spheresApart), static_cast<long long>(counts.planeKept),
      static_cast<long long>(counts.planeFound), static_cast<long long>(counts.clipped),
      static_cast<long long>(counts.overlaps));
}

}  // namespace
}  // namespace polycrack

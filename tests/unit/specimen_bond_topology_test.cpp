// Bond sites (specimen/bond_topology.hpp): the shared edge of two polygons (geometry/common_edge)
// in closed form, and the bond graph of generated specimens: complete, symmetric, connected, ~3 bonds
// per particle.
#include "polycrack/specimen/bond_topology.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "polycrack/geometry/common_edge.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"
#include "polycrack/specimen/tolerances.hpp"

namespace polycrack {
namespace {

ConvexPolygon rectangle(Vec2 lo, Vec2 hi) {
  ConvexPolygon p;
  p.push(lo);
  p.push({hi.x, lo.y});
  p.push(hi);
  p.push({lo.x, hi.y});
  return p;
}

std::vector<Vec2> lShape() {
  return {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.05}, {0.05, 0.05}, {0.05, 0.1}, {0.0, 0.1}};
}

std::vector<Vec2> notchedBeam() {
  return {{0.0, 0.0}, {0.098, 0.0}, {0.098, 0.015}, {0.102, 0.015}, {0.102, 0.0},
          {0.2, 0.0}, {0.2, 0.05},  {0.0, 0.05}};
}

Specimen generate(const std::vector<Vec2>& outline, double a, double xi, std::uint64_t seed) {
  SpecimenParameters p;
  p.outline = outline;
  p.particleSize = a;
  p.disorder = xi;
  p.seed = seed;
  return generateSpecimen(p);
}

TEST(specimenSharedEdge, ClosedFormsForRectangles) {
  const double tol = 1e-12;
  const ConvexPolygon p = rectangle({0.0, 0.0}, {1.0, 1.0});
  Vec2 mid{};
  // Side by side, offset by half a side: common edge x = 1, y in [0.5, 1].
  EXPECT_NEAR(sharedEdgeLength(p, rectangle({1.0, 0.5}, {2.0, 1.5}), tol, &mid), 0.5, 1e-15);
  EXPECT_NEAR(mid.x, 1.0, 1e-15);
  EXPECT_NEAR(mid.y, 0.75, 1e-15);
  // The smaller one inside the edge: its full side.
  EXPECT_NEAR(sharedEdgeLength(p, rectangle({0.2, 1.0}, {0.5, 1.3}), tol, &mid), 0.3, 1e-15);
  EXPECT_NEAR(mid.x, 0.35, 1e-15);
  // Touching at a corner, or apart by more than the tolerance: nothing.
  EXPECT_EQ(sharedEdgeLength(p, rectangle({1.0, 1.0}, {2.0, 2.0}), tol), 0.0);
  EXPECT_EQ(sharedEdgeLength(p, rectangle({1.0 + 1e-9, 0.0}, {2.0, 1.0}), tol), 0.0);
  // Within the tolerance of the line: the full common length.
  EXPECT_NEAR(sharedEdgeLength(p, rectangle({1.0 + 1e-13, 0.0}, {2.0, 1.0}), tol), 1.0, 1e-12);
}

TEST(specimenBondTopology, SitesAreSortedSymmetricAndComplete) {
  // On a concave specimen with split cells: every site has i < j, strictly increasing (i, j),
  // a common edge above kBondEdge a, the same length measured from either side (1e-12 a), a
  // midpoint on both particles' boundaries; and the grid search finds exactly the pairs of an
  // all-pairs search.
  const double a = 0.005;
  const Specimen s = generate(notchedBeam(), a, 1.0, 3);
  ASSERT_GT(s.subParticleCount, 0u);
  const double lineTolerance = specimen_tolerance::kCollinearEdge * a;
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const BondSite& b = s.bonds[k];
    EXPECT_LT(b.i, b.j);
    if (k > 0) {
      EXPECT_TRUE(s.bonds[k - 1].i < b.i || (s.bonds[k - 1].i == b.i && s.bonds[k - 1].j < b.j));
    }
    EXPECT_GT(b.sharedEdgeLength, specimen_tolerance::kBondEdge * a);
    Vec2 otherMid{};
    EXPECT_NEAR(sharedEdgeLength(s.particles[b.j], s.particles[b.i], lineTolerance, &otherMid), b.sharedEdgeLength, 1e-12 * a);
    EXPECT_NEAR(length(otherMid - b.edgeMidpoint), 0.0, 1e-12 * a);
  }
  std::size_t allPairs = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    for (std::size_t j = i + 1; j < s.particles.size(); ++j) {
      allPairs += sharedEdgeLength(s.particles[i], s.particles[j], lineTolerance) > specimen_tolerance::kBondEdge * a;
    }
  }
  EXPECT_EQ(s.bonds.size(), allPairs);
}

std::size_t componentCount(const Specimen& s) {
  std::vector<std::size_t> parent(s.particles.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const BondSite& b : s.bonds) parent[find(b.i)] = find(b.j);
  std::size_t roots = 0;
  for (std::size_t i = 0; i < parent.size(); ++i) roots += find(i) == i;
  return roots;
}

TEST(specimenBondTopology, BondGraphIsConnected) {
  EXPECT_EQ(componentCount(generate(rectangleOutline(0.1, 0.1), 0.005, 1.0, 1)), 1u);
  EXPECT_EQ(componentCount(generate(lShape(), 0.005, 1.0, 2)), 1u);
  EXPECT_EQ(componentCount(generate(notchedBeam(), 0.005, 1.0, 3)), 1u);
}

TEST(specimenBondTopology, InteriorParticlesHaveSixNeighboursAndShareTheirWholePerimeter) {
  // A planar tessellation whose vertices have degree 3 (generic Voronoi) has, by Euler's formula
  // V - E + F = 1 and 2E = 3V, E = 3F - O(boundary) edges: 6 neighbours per cell on average, so
  // 3 bonds per particle (each bond has two ends). Over the interior particles (no vertex on the
  // outline) of a 30 x 30 VRL, the mean of degree / 2 lies in [2.8, 3.2] (it would only leave
  // [2.8, 3.2] through ~40 missing or extra bonds). And every edge of an interior particle is
  // shared: the summed common lengths equal its perimeter, less at most one kBondEdge a per edge
  // (stubs too short to bond), to 1e-12 relative.
  const double a = 0.1 / 30;
  const Specimen s = generate(rectangleOutline(0.1, 0.1), a, 1.0, 9);
  std::vector<int> degree(s.particles.size(), 0);
  std::vector<double> shared(s.particles.size(), 0.0);
  for (const BondSite& b : s.bonds) {
    ++degree[b.i];
    ++degree[b.j];
    shared[b.i] += b.sharedEdgeLength;
    shared[b.j] += b.sharedEdgeLength;
  }
  double degreeSum = 0.0;
  int interior = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const ConvexPolygon& p = s.particles[i];
    bool onOutline = false;
    double perimeter = 0.0;
    for (int k = 0; k < p.count; ++k) {
      onOutline |= p[k].x <= 1e-12 || p[k].y <= 1e-12 || p[k].x >= 0.1 - 1e-12 || p[k].y >= 0.1 - 1e-12;
      perimeter += length(p[(k + 1) % p.count] - p[k]);
    }
    if (onOutline) continue;
    ++interior;
    degreeSum += degree[i];
    EXPECT_LE(shared[i], perimeter * (1.0 + 1e-12));
    EXPECT_GE(shared[i], perimeter * (1.0 - 1e-12) - p.count * specimen_tolerance::kBondEdge * a);
  }
  ASSERT_GT(interior, 700);
  const double bondsPerParticle = degreeSum / interior / 2.0;
  EXPECT_GE(bondsPerParticle, 2.8);
  EXPECT_LE(bondsPerParticle, 3.2);
}

}  // namespace
}  // namespace polycrack

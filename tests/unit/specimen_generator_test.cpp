// The specimen generator end to end (specimen/generator.hpp): parameter errors, the regular
// lattice limit, the particle count of the paper's specimen, reproducibility, seed points.
#include "polycrack/specimen/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "polycrack/specimen/outline.hpp"

namespace polycrack {
namespace {

SpecimenParameters square(double side, double a, double xi, std::uint64_t seed) {
  SpecimenParameters p;
  p.width = side;
  p.height = side;
  p.particleSize = a;
  p.disorder = xi;
  p.seed = seed;
  return p;
}

std::vector<Vec2> lShape() {
  return {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.05}, {0.05, 0.05}, {0.05, 0.1}, {0.0, 0.1}};
}

// The message of the SpecimenError that `parameters` raise ("" when none).
std::string errorOf(const SpecimenParameters& parameters) {
  try {
    generateSpecimen(parameters);
  } catch (const SpecimenError& e) {
    return e.what();
  }
  return "";
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(specimenGenerator, InvalidOutlinesNameTheKey) {
  SpecimenParameters p = square(0.1, 0.01, 1.0, 1);
  p.outline = {{0.0, 0.0}, {0.1, 0.0}, {0.0, 0.1}, {0.12, 0.12}};  // bow-tie: edges 1 and 3 cross
  EXPECT_EQ(errorOf(p), "specimen.outline: is not a simple polygon: edges 1 and 3 intersect");
  p.outline = {{0.0, 0.0}, {0.1, 0.0}};
  EXPECT_EQ(errorOf(p), "specimen.outline: needs at least 3 vertices, got 2");
  p.outline = {{0.0, 0.0}, {0.05, 0.0}, {0.1, 0.0}};  // zero area (collinear)
  EXPECT_TRUE(startsWith(errorOf(p), "specimen.outline: ")) << errorOf(p);
  p.outline = {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.0}, {0.0, 0.1}};
  EXPECT_TRUE(startsWith(errorOf(p), "specimen.outline: vertices 1 and 2 repeat the point")) << errorOf(p);
}

TEST(specimenGenerator, InvalidLatticeParametersNameTheKey) {
  EXPECT_EQ(errorOf(square(0.1, 0.2, 1.0, 1)),
            "specimen.particle_size: 0.2 m is larger than the specimen (0.1 m, the smaller side of its bounding box)");
  EXPECT_TRUE(startsWith(errorOf(square(0.1, -1e-3, 1.0, 1)), "specimen.particle_size: "));
  EXPECT_TRUE(startsWith(errorOf(square(0.1, 1e-6, 1.0, 1)), "specimen.particle_size: 1e-06 m gives 1e+10"))
      << errorOf(square(0.1, 1e-6, 1.0, 1));
  EXPECT_TRUE(startsWith(errorOf(square(0.1, 0.01, 0.0, 1)), "specimen.disorder: 0 must lie in (0, 1]"));
  EXPECT_TRUE(startsWith(errorOf(square(0.1, 0.01, 1.5, 1)), "specimen.disorder: "));
  EXPECT_TRUE(startsWith(errorOf(square(0.0, 0.01, 1.0, 1)), "specimen.width: "));
  // An outline that no lattice point falls into: a thin L (0.01 m thick) in a 2 x 2 lattice
  // whose points sit at the cell centres, 0.025 m from its edges.
  SpecimenParameters p = square(0.1, 0.05, 1e-9, 1);
  p.outline = {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.01}, {0.01, 0.01}, {0.01, 0.1}, {0.0, 0.1}};
  EXPECT_TRUE(startsWith(errorOf(p), "specimen.particle_size: 0.05 m leaves no lattice point")) << errorOf(p);
}

TEST(specimenGenerator, TinyDisorderGivesTheRegularSquareLattice) {
  // xi = 1e-9: points within 5e-10 a of the cell centres. Every particle is the lattice square
  // (each vertex within 1e-6 a of a square corner, each corner within 1e-6 a of a vertex; the
  // stubs of nearly co-circular quadruples are ~1e-9 a long), and an interior particle has
  // exactly its 4 edge neighbours as bonds, each of length a within 1e-6 a.
  const double a = 0.01;
  const Specimen s = generateSpecimen(square(0.1, a, 1e-9, 3));
  ASSERT_EQ(s.particles.size(), 100u);
  std::vector<int> degree(s.particles.size(), 0);
  for (const BondSite& b : s.bonds) {
    EXPECT_NEAR(b.sharedEdgeLength, a, 1e-6 * a);
    ++degree[b.i];
    ++degree[b.j];
  }
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const int column = s.latticeCell[i] % 10, row = s.latticeCell[i] / 10;
    const Vec2 lo{a * column, a * row};
    const Vec2 corners[4] = {lo, lo + Vec2{a, 0.0}, lo + Vec2{a, a}, lo + Vec2{0.0, a}};
    const ConvexPolygon& p = s.particles[i];
    for (int k = 0; k < p.count; ++k) {
      double nearest = INFINITY;
      for (const Vec2& c : corners) nearest = std::min(nearest, length(p[k] - c));
      EXPECT_LT(nearest, 1e-6 * a) << "particle " << i;
    }
    for (const Vec2& c : corners) {
      double nearest = INFINITY;
      for (int k = 0; k < p.count; ++k) nearest = std::min(nearest, length(p[k] - c));
      EXPECT_LT(nearest, 1e-6 * a) << "particle " << i;
    }
    const bool interior = column > 0 && column < 9 && row > 0 && row < 9;
    const bool corner = (column == 0 || column == 9) && (row == 0 || row == 9);
    EXPECT_EQ(degree[i], interior ? 4 : (corner ? 2 : 3)) << "particle " << i;
  }
}

TEST(specimenGenerator, PaperSpecimenHasAreaOverCellAreaParticles) {
  // 10 cm square, a = 1.4 mm: 0.1 / 0.0014 = 71.43, so the lattice has 72 x 72 cells and the last
  // column and row overhang the square. A point outside the square generates no particle. With
  // xi = 1 every point is uniform over its cell, so the expected number inside is the square's
  // area / a^2 = 5102.04; only the 143 partial cells fluctuate (each inside with probability
  // 0.43 or 0.18), standard deviation ~6, so 1 % (51) is a wide margin. A convex outline splits no
  // cell: the count is exactly the number of points inside.
  const double a = 0.0014;
  const double expected = (0.1 / a) * (0.1 / a);
  for (std::uint64_t seed : {1u, 2u}) {
    const Specimen s = generateSpecimen(square(0.1, a, 1.0, seed));
    EXPECT_EQ(s.latticeColumns, 72);
    EXPECT_EQ(s.latticeRows, 72);
    EXPECT_EQ(s.subParticleCount, 0u);
    std::size_t inside = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      inside += s.seedPoints[i].x < 0.1 && s.seedPoints[i].y < 0.1 ? 1 : 0;
    }
    EXPECT_EQ(inside, s.particles.size());
    EXPECT_NEAR(static_cast<double>(s.particles.size()), expected, 0.01 * expected);
  }
  // Nearly regular: the centres of the 72nd column and row lie at 71.5 a > 71.43 a, outside, so
  // exactly 71 x 71 particles.
  EXPECT_EQ(generateSpecimen(square(0.1, a, 1e-9, 1)).particles.size(), 71u * 71u);
}

bool identical(const Specimen& x, const Specimen& y) {
  if (x.particles.size() != y.particles.size() || x.bonds.size() != y.bonds.size()) return false;
  for (std::size_t i = 0; i < x.particles.size(); ++i) {
    if (x.particles[i].count != y.particles[i].count || x.latticeCell[i] != y.latticeCell[i]) return false;
    if (std::memcmp(x.particles[i].data(), y.particles[i].data(), sizeof(Vec2) * x.particles[i].count) != 0) return false;
    if (std::memcmp(&x.seedPoints[i], &y.seedPoints[i], sizeof(Vec2)) != 0) return false;
  }
  for (std::size_t k = 0; k < x.bonds.size(); ++k) {
    const BondSite &a = x.bonds[k], &b = y.bonds[k];
    if (a.i != b.i || a.j != b.j || std::memcmp(&a.sharedEdgeLength, &b.sharedEdgeLength, sizeof(double)) != 0 ||
        std::memcmp(&a.edgeMidpoint, &b.edgeMidpoint, sizeof(Vec2)) != 0) {
      return false;
    }
  }
  return true;
}

TEST(specimenGenerator, SameSeedSameSpecimenBitForBit) {
  SpecimenParameters p = square(0.1, 0.005, 1.0, 11);
  p.outline = lShape();
  const Specimen first = generateSpecimen(p);
  EXPECT_TRUE(identical(first, generateSpecimen(p)));
  p.seed = 12;
  const Specimen other = generateSpecimen(p);
  EXPECT_FALSE(identical(first, other));
  EXPECT_NE(first.seedPoints[0].x, other.seedPoints[0].x);
}

TEST(specimenGenerator, EveryUnsplitParticleHoldsItsPoint) {
  // A particle cut from a cell that was not split holds its VRL point (the point is inside the
  // outline and the trimmed cell is the part of the Voronoi cell inside it). Point-in-polygon
  // with a slack of 1e-12 a^2 on each edge's cross product.
  SpecimenParameters p = square(0.1, 0.005, 1.0, 5);
  p.outline = lShape();
  const Specimen s = generateSpecimen(p);
  ASSERT_GT(s.subParticleCount, 0u);
  std::size_t tested = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const bool split = (i > 0 && s.latticeCell[i - 1] == s.latticeCell[i]) ||
                       (i + 1 < s.particles.size() && s.latticeCell[i + 1] == s.latticeCell[i]);
    if (split) continue;
    ++tested;
    const ConvexPolygon& q = s.particles[i];
    for (int k = 0; k < q.count; ++k) {
      EXPECT_GE(cross(q[(k + 1) % q.count] - q[k], s.seedPoints[i] - q[k]), -1e-12 * 0.005 * 0.005) << i;
    }
  }
  EXPECT_EQ(tested, s.particles.size() - s.subParticleCount);
}

TEST(specimenGenerator, RecordsTheLatticeAndTheOutline) {
  // A clockwise outline away from the origin: stored CCW, lattice at its bounding box minimum.
  SpecimenParameters p = square(0.1, 0.01, 0.5, 2);
  p.outline = {{1.0, 2.0}, {1.0, 2.06}, {1.08, 2.06}, {1.08, 2.0}};
  const Specimen s = generateSpecimen(p);
  EXPECT_GT(signedArea(s.outline.data(), static_cast<int>(s.outline.size())), 0.0);
  EXPECT_EQ(s.latticeOrigin, (Vec2{1.0, 2.0}));
  EXPECT_EQ(s.latticeColumns, 8);
  EXPECT_EQ(s.latticeRows, 6);
  EXPECT_EQ(s.particleSize, 0.01);
  EXPECT_EQ(s.particles.size(), 48u);  // xi = 0.5 keeps every point inside its cell, inside the box
  double area = 0.0;
  for (const ConvexPolygon& q : s.particles) area += signedArea(q);
  EXPECT_NEAR(area, 0.08 * 0.06, 1e-12 * 0.08 * 0.06);
}

}  // namespace
}  // namespace polycrack

// The 3D specimen's cells (specimen3d/): the lattice's draw order, the cells tiling the box and
// the faceted cylinder, the welded shared faces, the bonds on them, the faces per cell, and the
// reproducibility from the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <utility>

#include "polycrack/core/rng.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/geometry3d/face_section.hpp"
#include "polycrack/specimen3d/lattice.hpp"
#include "polycrack/specimen3d/specimen.hpp"
#include "support/bonded_specimen3d.hpp"

namespace polycrack {
namespace {

SpecimenParameters cylinderParameters(double diameter, double height, double a, std::uint64_t seed) {
  SpecimenParameters p;
  p.dimensions = 3;
  p.shape = SpecimenShape::Cylinder;
  p.diameter = diameter;
  p.height = height;
  p.particleSize = a;
  p.seed = seed;
  return p;
}

double totalVolume(const Specimen3D& s) {
  double sum = 0.0;
  for (double v : s.volume) sum += v;
  return sum;
}

// Every cell a valid convex polyhedron with its generator inside; every face either on the
// outline (every vertex on its plane within `outlineTolerance` [m]) or shared with its twin:
// the neighbour names this cell, the loop is the same vertex indices reversed, the planes are
// exactly opposite, the areas and centroids agree.
void expectWeldedComplex(const Specimen3D& s, double outlineTolerance) {
  const CellComplex& cells = s.cells;
  const double a = s.particleSize;
  ConvexPolyhedron cell, other;
  for (int c = 0; c < cells.cellCount(); ++c) {
    cellPolyhedron(cells, c, &cell);
    ASSERT_TRUE(isValidConvexPolyhedron(cell, 1e-12 * a)) << "cell " << c;
    const Vec3 g = s.generators[static_cast<std::size_t>(c)];
    for (int f = 0; f < cell.faceCount; ++f) {
      ASSERT_LT(dot(cell.faces[f].normal, g), cell.faces[f].offset) << "generator outside cell " << c;
    }
    const int f0 = cells.cellFaceBegin[static_cast<std::size_t>(c)];
    for (int f = f0; f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      const int j = cells.faceNeighbour[static_cast<std::size_t>(f)];
      const int twin = cells.faceTwin[static_cast<std::size_t>(f)];
      const int n = cells.faceCornerCount(f);
      if (j < 0) {
        ASSERT_EQ(twin, -1);
        const int k = -1 - j;
        if (k < kBoxOutlineFaces) {
          const int axis = k / 2;
          const double wall = (k % 2 == 0) ? (&s.outline.lo.x)[axis] : (&s.outline.hi.x)[axis];
          for (int v = 0; v < n; ++v) {
            const Vec3 x = cells.corner(f, v);
            ASSERT_EQ((&x.x)[axis], wall) << "cell " << c << " face " << f;
          }
        } else {
          const OutlinePlane& plane = s.outline.facets[static_cast<std::size_t>(k - kBoxOutlineFaces)];
          for (int v = 0; v < n; ++v) ASSERT_NEAR(dot(plane.normal, cells.corner(f, v)), plane.offset, outlineTolerance);
        }
        continue;
      }
      ASSERT_GE(twin, 0) << "cell " << c << " face " << f;
      ASSERT_EQ(cells.faceNeighbour[static_cast<std::size_t>(twin)], c);
      ASSERT_EQ(cells.faceTwin[static_cast<std::size_t>(twin)], f);
      ASSERT_EQ(cells.faceCornerCount(twin), n);
      const int* loop = &cells.corners[static_cast<std::size_t>(cells.faceCornerBegin[static_cast<std::size_t>(f)])];
      const int* back = &cells.corners[static_cast<std::size_t>(cells.faceCornerBegin[static_cast<std::size_t>(twin)])];
      const int start = static_cast<int>(std::find(back, back + n, loop[0]) - back);
      ASSERT_LT(start, n);
      for (int v = 0; v < n; ++v) ASSERT_EQ(back[(start - v + n) % n], loop[v]);
      cellPolyhedron(cells, j, &other);
      const int fj = twin - cells.cellFaceBegin[static_cast<std::size_t>(j)];
      EXPECT_EQ(other.faces[fj].normal, -cell.faces[f - f0].normal);
      EXPECT_EQ(other.faces[fj].offset, -cell.faces[f - f0].offset);
      std::vector<Vec3> p(static_cast<std::size_t>(n)), q(static_cast<std::size_t>(n));
      for (int v = 0; v < n; ++v) {
        p[static_cast<std::size_t>(v)] = cells.corner(f, v);
        q[static_cast<std::size_t>(v)] = cells.corner(twin, v);
      }
      const FaceSection sp = faceSection(p.data(), n), sq = faceSection(q.data(), n);
      EXPECT_NEAR(sp.area, sq.area, 1e-12 * a * a);
      // Round-off of the two loops' sums (they start at different vertices), up to 1e-13 of the
      // coordinates on a small face, whose centroid divides by its area.
      EXPECT_NEAR(length(sp.centroid - sq.centroid), 0.0, 1e-11 * a);
      EXPECT_NEAR(length(sp.normal + sq.normal), 0.0, 1e-12);
    }
  }
}

// Bonds and shared faces of area > kBondFaceArea a^2 correspond one to one.
void expectBondsOnSharedFaces(const Specimen3D& s) {
  const CellComplex& cells = s.cells;
  const FaceBonds& b = s.bonds;
  std::set<std::pair<int, int>> bonded;
  for (std::size_t k = 0; k < b.size(); ++k) {
    ASSERT_LT(b.cellA[k], b.cellB[k]);
    const int f = b.faceA[k];
    ASSERT_EQ(cells.faceNeighbour[static_cast<std::size_t>(f)], b.cellB[k]);
    ASSERT_GE(f, cells.cellFaceBegin[static_cast<std::size_t>(b.cellA[k])]);
    ASSERT_LT(f, cells.cellFaceBegin[static_cast<std::size_t>(b.cellA[k]) + 1]);
    ASSERT_TRUE(bonded.insert({b.cellA[k], b.cellB[k]}).second) << "two bonds on one pair";
    // The normal points from A's generator side to B's: B's generator is beyond the face plane.
    EXPECT_GT(dot(b.normal[k], s.generators[static_cast<std::size_t>(b.cellB[k])] - b.centroid[k]), 0.0);
    EXPECT_LT(dot(b.normal[k], s.generators[static_cast<std::size_t>(b.cellA[k])] - b.centroid[k]), 0.0);
  }
  std::size_t sharedFaces = 0;
  const double minimumArea = kBondFaceArea * s.particleSize * s.particleSize;
  for (int c = 0; c < cells.cellCount(); ++c) {
    for (int f = cells.cellFaceBegin[static_cast<std::size_t>(c)]; f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      const int j = cells.faceNeighbour[static_cast<std::size_t>(f)];
      if (j <= c) continue;
      const double area = length(faceAreaVector([&] {
        static ConvexPolyhedron scratch;
        cellPolyhedron(cells, c, &scratch);
        return PolyhedronView(scratch);
      }(), f - cells.cellFaceBegin[static_cast<std::size_t>(c)]));
      if (area > minimumArea) {
        ++sharedFaces;
        EXPECT_EQ(bonded.count({c, j}), 1u) << "shared face without a bond: " << c << "-" << j;
      }
    }
  }
  EXPECT_EQ(sharedFaces, b.size());
}

TEST(specimen3dLattice, PointsFollowTheDocumentedDrawOrder) {
  const Vec3 origin{-0.3, 1.7, 0.2};
  const double a = 0.01, xi = 0.37;
  const RandomLattice3D lattice = makeRandomLattice3D(origin, origin + Vec3{0.05, 0.03, 0.021}, a, xi, 42);
  ASSERT_EQ(lattice.columns, 5);
  ASSERT_EQ(lattice.rows, 3);
  ASSERT_EQ(lattice.layers, 3);  // 2.1 cells: the last layer overhangs
  Rng rng(42);
  std::size_t index = 0;
  for (int layer = 0; layer < lattice.layers; ++layer) {
    for (int row = 0; row < lattice.rows; ++row) {
      for (int column = 0; column < lattice.columns; ++column) {
        const double ux = rng.uniform01(), uy = rng.uniform01(), uz = rng.uniform01();
        const Vec3 p = lattice.points[index++];
        EXPECT_EQ(p.x, origin.x + a * (column + 0.5 + xi * (ux - 0.5)));
        EXPECT_EQ(p.y, origin.y + a * (row + 0.5 + xi * (uy - 0.5)));
        EXPECT_EQ(p.z, origin.z + a * (layer + 0.5 + xi * (uz - 0.5)));
      }
    }
  }
}

TEST(specimen3dCells, CellsTileTheBoxAndShareWeldedFaces) {
  // 8 x 12 x 9 cells, the last layer partial (0.0215 / 0.0025 = 8.6).
  for (const double disorder : {1.0, 0.5}) {
    const Specimen3D s = generateSpecimen3D(testing::boxSpecimen3D(0.02, 0.03, 0.0215, 0.0025, 7, disorder));
    const double box = 0.02 * 0.03 * 0.0215;
    EXPECT_NEAR(totalVolume(s) / box - 1.0, 0.0, 1e-12) << "disorder " << disorder;
    for (double v : s.volume) EXPECT_GT(v, 0.0);
    expectWeldedComplex(s, 0.0);
    expectBondsOnSharedFaces(s);
  }
}

TEST(specimen3dCells, CellsTileTheFacetedCylinder) {
  const double d = 0.03, h = 0.04, a = 0.0025;
  const Specimen3D s = generateSpecimen3D(cylinderParameters(d, h, a, 3));
  const double faceted = s.outline.volume();
  const double circle = std::numbers::pi * 0.25 * d * d * h;
  EXPECT_EQ(s.outline.facets.size(), 64u);
  EXPECT_NEAR(faceted / circle - 1.0, 0.0, 0.005);
  // (N / 2) r^2 sin(2 pi / N) h, the inscribed prism.
  EXPECT_NEAR(faceted / circle, 64.0 / (2.0 * std::numbers::pi) * std::sin(2.0 * std::numbers::pi / 64.0), 1e-15);
  EXPECT_NEAR(totalVolume(s) / faceted - 1.0, 0.0, 1e-12);
  expectWeldedComplex(s, 1e-12 * a);
  expectBondsOnSharedFaces(s);
  // Every cell inside the prism (its vertices within round-off of the facets).
  for (const Vec3& v : s.cells.vertices) {
    for (const OutlinePlane& f : s.outline.facets) ASSERT_LE(dot(f.normal, v), f.offset + 1e-12 * a);
  }
}

// The Brazilian test's cylinder (specimen.disc in 3D): its axis along z, the circle in x and y, a
// vertex on the loaded diameter at y = 0 and y = D (where the strips touch), the same prism's
// volume, and the cells tiling it.
TEST(specimen3dCells, CellsTileTheCylinderLyingAlongZ) {
  const double d = 0.03, h = 0.02, a = 0.0025;
  SpecimenParameters p = cylinderParameters(d, h, a, 3);
  p.disc = true;
  const Specimen3D s = generateSpecimen3D(p);
  EXPECT_EQ(s.outline.axis, CylinderAxis::Z);
  EXPECT_EQ(s.outline.hi.x, d);
  EXPECT_EQ(s.outline.hi.y, d);
  EXPECT_EQ(s.outline.hi.z, h);
  ASSERT_EQ(s.outline.facets.size(), 64u);
  const double circle = std::numbers::pi * 0.25 * d * d * h;
  EXPECT_NEAR(s.outline.volume() / circle, 64.0 / (2.0 * std::numbers::pi) * std::sin(2.0 * std::numbers::pi / 64.0),
              1e-15);
  for (const OutlinePlane& f : s.outline.facets) EXPECT_EQ(f.normal.z, 0.0);
  // the polygon's vertices at 0.5 D (1 + cos, 1 + sin) of 2 pi k / N: k = N / 4 and 3 N / 4 are the
  // loaded diameter's ends, inside the outline's planes within round-off
  for (const Vec3 end : {Vec3{0.5 * d, d, 0.5 * h}, Vec3{0.5 * d, 0.0, 0.5 * h}}) {
    double highest = -1.0;
    for (const OutlinePlane& f : s.outline.facets) highest = std::max(highest, dot(f.normal, end) - f.offset);
    EXPECT_NEAR(highest, 0.0, 1e-15) << "a vertex of the polygon at y = " << end.y;
  }
  EXPECT_NEAR(totalVolume(s) / s.outline.volume() - 1.0, 0.0, 1e-12);
  expectWeldedComplex(s, 1e-12 * a);
  expectBondsOnSharedFaces(s);
  double lowest = d, highest = 0.0;
  for (const Vec3& v : s.cells.vertices) {
    for (const OutlinePlane& f : s.outline.facets) ASSERT_LE(dot(f.normal, v), f.offset + 1e-12 * a);
    lowest = std::min(lowest, v.y), highest = std::max(highest, v.y);
  }
  EXPECT_NEAR(lowest, 0.0, 1e-12 * a) << "the cells reach the lower generatrix";
  EXPECT_NEAR(highest, d, 1e-12 * a);
}

TEST(specimen3dCells, TheSameSeedGivesTheSameCellsBitForBit) {
  const SpecimenParameters p = testing::boxSpecimen3D(0.02, 0.02, 0.02, 0.0025, 11);
  const Specimen3D first = generateSpecimen3D(p);
  const Specimen3D second = generateSpecimen3D(p);
  ASSERT_EQ(first.cells.vertices.size(), second.cells.vertices.size());
  EXPECT_TRUE(first.cells.vertices == second.cells.vertices);
  EXPECT_TRUE(first.cells.corners == second.cells.corners);
  EXPECT_TRUE(first.cells.faceNeighbour == second.cells.faceNeighbour);
  EXPECT_TRUE(first.volume == second.volume);
  EXPECT_TRUE(first.bonds.area == second.bonds.area);
  SpecimenParameters q = p;
  q.seed = 12;
  EXPECT_FALSE(generateSpecimen3D(q).cells.vertices == first.cells.vertices);
}

// Faces per cell of the cells that touch no outline face, at full disorder: near the Poisson-
// Voronoi mean 15.54 (Meijering 1953), which the perturbed lattice at xi = 1 approaches.
TEST(specimen3dCells, InteriorCellsHaveAboutFifteenAndAHalfFacesAtFullDisorder) {
  const Specimen3D s = generateSpecimen3D(testing::boxSpecimen3D(0.05, 0.05, 0.05, 0.0025, 5));
  std::vector<int> histogram(64, 0);
  long faces = 0, interior = 0;
  for (int c = 0; c < s.cellCount(); ++c) {
    const int f0 = s.cells.cellFaceBegin[static_cast<std::size_t>(c)], f1 = s.cells.cellFaceBegin[static_cast<std::size_t>(c) + 1];
    bool onOutline = false;
    for (int f = f0; f < f1; ++f) onOutline = onOutline || s.cells.faceNeighbour[static_cast<std::size_t>(f)] < 0;
    if (onOutline) continue;
    ++interior;
    faces += f1 - f0;
    ++histogram[static_cast<std::size_t>(f1 - f0)];
  }
  const double mean = static_cast<double>(faces) / static_cast<double>(interior);
  std::printf("interior cells %ld, mean faces %.3f; distribution:", interior, mean);
  for (std::size_t k = 0; k < histogram.size(); ++k) {
    if (histogram[k] != 0) std::printf(" %zu:%d", k, histogram[k]);
  }
  std::printf("\n");
  EXPECT_NEAR(mean, 15.5, 0.3);
}

}  // namespace
}  // namespace polycrack

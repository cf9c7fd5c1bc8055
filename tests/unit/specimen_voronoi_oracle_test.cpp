// The O(N) VRL Voronoi cells against an independent library oracle: CGAL's Delaunay
// triangulation, whose dual gives each interior point's Voronoi cell as the circumcentres of
// its incident triangles in counter-clockwise order.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel>;

double nearestDistance(Vec2 x, const std::vector<Vec2>& set) {
  double best = INFINITY;
  for (const Vec2& y : set) best = std::min(best, length(x - y));
  return best;
}

TEST(specimenVoronoiOracle, InteriorCellsEqualTheDualOfCgalsDelaunayTriangulation) {
  // 20 x 20 lattice, xi = 1, several seeds. For every particle that the outline does not trim
  // (no vertex on the square's boundary): the same area to 1e-9 relative, and the same vertex
  // set (every vertex of either within 1e-9 a of a vertex of the other; nearly co-circular
  // quadruples give vertices closer than that, which both sides may hold once or twice).
  const double a = 0.005;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SpecimenParameters p;
    p.width = p.height = 0.1;
    p.particleSize = a;
    p.disorder = 1.0;
    p.seed = seed;
    const Specimen s = generateSpecimen(p);
    ASSERT_EQ(s.particles.size(), 400u);  // every point lies inside the square, no cell is split

    Delaunay delaunay;
    std::map<std::int32_t, Delaunay::Vertex_handle> vertexOfCell;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      vertexOfCell[s.latticeCell[i]] = delaunay.insert(Delaunay::Point(s.seedPoints[i].x, s.seedPoints[i].y));
    }
    int compared = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const ConvexPolygon& particle = s.particles[i];
      bool trimmed = false;
      for (int k = 0; k < particle.count; ++k) {
        const Vec2 v = particle[k];
        trimmed |= v.x <= 1e-12 || v.y <= 1e-12 || v.x >= 0.1 - 1e-12 || v.y >= 0.1 - 1e-12;
      }
      if (trimmed) continue;
      const Delaunay::Vertex_handle vh = vertexOfCell.at(s.latticeCell[i]);
      std::vector<Vec2> oracle;
      Delaunay::Face_circulator face = delaunay.incident_faces(vh), done = face;
      bool bounded = true;
      do {
        if (delaunay.is_infinite(face)) {
          bounded = false;
          break;
        }
        const Delaunay::Point c = delaunay.circumcenter(face);
        oracle.push_back({c.x(), c.y()});
      } while (++face != done);
      ASSERT_TRUE(bounded);
      const double oracleArea = signedArea(oracle.data(), static_cast<int>(oracle.size()));
      const double area = signedArea(particle);
      EXPECT_NEAR(area, oracleArea, 1e-9 * oracleArea) << "seed " << seed << " particle " << i;
      // Copied vertex by vertex: the range constructor trips GCC 12's -Wfree-nonheap-object
      // (a false positive) once inlined here.
      std::vector<Vec2> vertices;
      vertices.reserve(static_cast<std::size_t>(particle.count));
      for (int v = 0; v < particle.count; ++v) vertices.push_back(particle[v]);
      for (const Vec2& v : oracle) EXPECT_LT(nearestDistance(v, vertices), 1e-9 * a);
      for (const Vec2& v : vertices) EXPECT_LT(nearestDistance(v, oracle), 1e-9 * a);
      ++compared;
    }
    EXPECT_GT(compared, 250);
  }
}

}  // namespace
}  // namespace polycrack

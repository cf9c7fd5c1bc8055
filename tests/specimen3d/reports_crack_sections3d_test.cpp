// The crack sections of a 3D specimen (reports/crack_sections3d) against closed forms:
//  - the section of the octahedron |x| + |y| + |z| <= 1 by the plane z = h is the square
//    |x| + |y| <= 1 - |h| (area 2 (1 - |h|)^2), counter-clockwise in the plane's frame, for each
//    axis; a plane that misses or only touches the polyhedron gives none;
//  - the trace of a triangle on a plane is the segment between its edges' crossings (the closed
//    form of the crossing on each edge); a face on one side, in the plane or touching it at a
//    vertex gives none;
//  - the cells of a fresh specimen tile it: their sections through the centre add up to the
//    box's cross-section (1e-9 relative), with no broken face and both platens cut by the planes
//    that contain the load axis.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polycrack/config/config.hpp"
#include "polycrack/geometry3d/polyhedron_clip.hpp"
#include "polycrack/reports/crack_sections3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {
namespace {

double areaOf(const std::vector<Vec2>& p) { return signedArea(p.data(), static_cast<int>(p.size())); }

ConvexPolyhedron octahedron() {
  ConvexPolyhedron p = makeBox({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0});
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        const double inv = 1.0 / std::sqrt(3.0);
        EXPECT_TRUE(cutByPlane(&p, {sx * inv, sy * inv, sz * inv}, inv, 7));
      }
    }
  }
  updateBoundingSphere(&p);
  return p;
}

TEST(CrackSections3D, TheOctahedronsSectionIsItsClosedFormSquareOnEveryAxis) {
  const ConvexPolyhedron p = octahedron();
  for (int axis = 0; axis < 3; ++axis) {
    for (double h : {0.0, 0.3, -0.55}) {
      const std::vector<Vec2> section = polyhedronSection(p, {axis, h});
      ASSERT_EQ(section.size(), 4u) << "axis " << axis << " h " << h;
      const double side = 1.0 - std::abs(h);
      EXPECT_NEAR(areaOf(section), 2.0 * side * side, 1e-14) << "counter-clockwise, the square's area";
      for (const Vec2& v : section) EXPECT_NEAR(std::abs(v.x) + std::abs(v.y), side, 1e-14);
    }
    EXPECT_TRUE(polyhedronSection(p, {axis, 1.5}).empty()) << "a plane beyond it";
    EXPECT_TRUE(polyhedronSection(p, {axis, -1.0}).empty()) << "a plane through a vertex only";
  }
  const ConvexPolyhedron box = makeBox({0.0, 0.0, 0.0}, {1.0, 2.0, 3.0});
  EXPECT_TRUE(polyhedronSection(box, {1, 2.0}).empty()) << "a plane of a face touches it";
  EXPECT_NEAR(areaOf(polyhedronSection(box, {1, 0.7})), 3.0, 1e-14) << "x by z";
}

TEST(CrackSections3D, AFacesTraceJoinsItsEdgesCrossings) {
  const Vec3 triangle[] = {{0.0, 0.0, -1.0}, {1.0, 0.0, 1.0}, {0.0, 1.0, 1.0}};
  Vec2 a, b;
  ASSERT_TRUE(faceTrace(triangle, 3, {2, 0.0}, &a, &b));
  // On (0,0,-1)-(1,0,1): s = -1, 1 -> t = 1/2, (0.5, 0); on (0,1,1)-(0,0,-1): (0, 0.5).
  EXPECT_NEAR(a.x, 0.5, 1e-15);
  EXPECT_NEAR(a.y, 0.0, 1e-15);
  EXPECT_NEAR(b.x, 0.0, 1e-15);
  EXPECT_NEAR(b.y, 0.5, 1e-15);
  ASSERT_TRUE(faceTrace(triangle, 3, {2, 0.5}, &a, &b));
  EXPECT_NEAR(std::hypot(a.x - b.x, a.y - b.y), 0.75 * std::sqrt(2.0), 1e-15) << "the similar triangle's side";
  EXPECT_FALSE(faceTrace(triangle, 3, {2, 2.0}, &a, &b)) << "on one side";
  EXPECT_FALSE(faceTrace(triangle, 3, {2, -1.0}, &a, &b)) << "touching at a vertex";
  const Vec3 flat[] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  EXPECT_FALSE(faceTrace(flat, 3, {2, 0.0}, &a, &b)) << "in the plane";
  ASSERT_TRUE(faceTrace(triangle, 3, {0, 0.25}, &a, &b)) << "x = 1/4";
  // Picture frame of x = c: (z, y). On (0,0,-1)-(1,0,1) at t = 1/4: (z, y) = (-0.5, 0); on
  // (1,0,1)-(0,1,1) at t = 3/4: (1, 0.75).
  EXPECT_NEAR(a.x, -0.5, 1e-15);
  EXPECT_NEAR(a.y, 0.0, 1e-15);
  EXPECT_NEAR(b.x, 1.0, 1e-15);
  EXPECT_NEAR(b.y, 0.75, 1e-15);
}

TEST(CrackSections3D, AFreshSpecimensCellSectionsTileItsCrossSection) {
  const SimulationParameters parameters = parseConfig(R"(
[specimen]
dimensions = 3
width = 0.03
height = 0.04
depth = 0.02
particle_size = 0.005
seed = 2
)",
                                                      "sections.toml", {});
  const Specimen3D specimen = generateSpecimen3D(parameters.specimen);
  const Compression3DTest test(parameters, specimen);
  const double w = 0.03, h = 0.04, d = 0.02;
  struct Case {
    SectionPlane plane;
    double area;
    std::size_t bodies;
  };
  for (const Case& c : {Case{{2, 0.5 * d}, w * h, 2}, Case{{0, 0.5 * w}, d * h, 2}, Case{{1, 0.5 * h}, w * d, 0},
                        Case{{2, 0.001}, w * h, 2}}) {
    const CrackSection section = crackSection(test, c.plane);
    double area = 0.0;
    for (const ConvexPolygon& p : section.cells) area += signedArea(p);
    EXPECT_NEAR(area / c.area, 1.0, 1e-9) << "axis " << c.plane.axis << " at " << c.plane.offset;
    EXPECT_EQ(section.damage.size(), section.cells.size());
    for (double damage : section.damage) EXPECT_EQ(damage, 0.0);
    EXPECT_TRUE(section.traces.empty());
    EXPECT_EQ(section.bodies.size() > 0, c.bodies > 0) << "the platens lie above and below the specimen";
  }
}

}  // namespace
}  // namespace polycrack

// The prisms of a plane specimen (specimen3d/extrusion): each cell the plane particle times
// [0, t] against the closed forms of a right prism (volume A t, centroid (c, t / 2), inertia per
// unit density t J_z about z and t M_yy + A t^3 / 12, t M_xx + A t^3 / 12 about the in-plane axes,
// no product with z), each bond the plane bond's common edge times [0, t] against the rectangle
// h x t (area h t, centroid (edge midpoint, t / 2), normal in the plane from i to j, second
// moments t h^3 / 12 about z and h t^3 / 12 about the edge; to the rounding of the common edge's
// ends, 1e-12 of the particle size's a t and its moments), the complex welded (twins with the
// same vertices reversed), the z faces without bonds, the cells tiling the box, and a plane outline
// other than a rectangle refused. Tolerances: rounding of the sums (1e-12 relative; the
// polyhedron's integrals over its triangle fans against the polygon's shoelace).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "polycrack/geometry/common_edge.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/tolerances.hpp"
#include "polycrack/specimen3d/extrusion.hpp"

namespace polycrack {
namespace {

constexpr double kRelative = 1e-12;

SpecimenParameters planeParameters(std::uint64_t seed) {
  SpecimenParameters p;
  p.width = 0.04;
  p.height = 0.06;
  p.particleSize = 0.005;
  p.seed = seed;
  return p;
}

// The polygon's second moments about its centroid, int x^2 dA and int y^2 dA [m^4], by the
// edge sums of Steger 1996 (c_k = x_k y_k+1 - x_k+1 y_k) in coordinates about its first vertex,
// shifted to the centroid by the parallel-axis rule.
void polygonMoments(const ConvexPolygon& p, double* xx, double* yy) {
  double area = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0;
  for (int k = 0; k < p.count; ++k) {
    const Vec2 u = p[k] - p[0], v = p[k + 1 == p.count ? 0 : k + 1] - p[0];
    const double c = u.x * v.y - v.x * u.y;
    area += 0.5 * c;
    sx += c * (u.x + v.x) / 6.0;
    sy += c * (u.y + v.y) / 6.0;
    sxx += c * (u.x * u.x + u.x * v.x + v.x * v.x) / 12.0;
    syy += c * (u.y * u.y + u.y * v.y + v.y * v.y) / 12.0;
  }
  *xx = sxx - sx * sx / area;
  *yy = syy - sy * sy / area;
}

TEST(Specimen3DExtrusion, PrismsAreThePlaneCellsTimesTheThickness) {
  for (double t : {0.002, 0.1}) {
    const Specimen plane = generateSpecimen(planeParameters(3));
    const Specimen3D s = extrudeSpecimen(plane, t);
    ASSERT_EQ(static_cast<std::size_t>(s.cellCount()), plane.particles.size());
    double total = 0.0;
    for (std::size_t i = 0; i < plane.particles.size(); ++i) {
      const ConvexPolygon& p = plane.particles[i];
      const double area = signedArea(p);
      const Vec2 c = centroid(p);
      const double size = std::sqrt(area);
      double mxx, myy;
      polygonMoments(p, &mxx, &myy);
      EXPECT_NEAR(s.volume[i], area * t, kRelative * area * t) << i;
      EXPECT_NEAR(s.centroid[i].x, c.x, kRelative * size);
      EXPECT_NEAR(s.centroid[i].y, c.y, kRelative * size);
      EXPECT_NEAR(s.centroid[i].z, 0.5 * t, kRelative * t);
      const double polar = t * polarMomentAboutCentroid(p);
      const double slab = area * t * t * t / 12.0;
      const double scale = polar + slab;
      EXPECT_NEAR(s.inertia[i].zz, polar, kRelative * scale);
      EXPECT_NEAR(s.inertia[i].xx, t * myy + slab, kRelative * scale);
      EXPECT_NEAR(s.inertia[i].yy, t * mxx + slab, kRelative * scale);
      EXPECT_NEAR(s.inertia[i].yz, 0.0, kRelative * scale);
      EXPECT_NEAR(s.inertia[i].zx, 0.0, kRelative * scale);
      total += s.volume[i];
      // the z faces (the last two) on the outline's faces -z and +z
      const int end = s.cells.cellFaceBegin[i + 1];
      EXPECT_EQ(s.cells.faceNeighbour[static_cast<std::size_t>(end - 2)], -1 - 4);
      EXPECT_EQ(s.cells.faceNeighbour[static_cast<std::size_t>(end - 1)], -1 - 5);
      EXPECT_EQ(end - s.cells.cellFaceBegin[i], p.count + 2);
    }
    EXPECT_NEAR(total, s.outline.volume(), kRelative * s.outline.volume());
    EXPECT_DOUBLE_EQ(s.outline.volume(), 0.04 * 0.06 * t);

    ASSERT_EQ(s.bonds.size(), plane.bonds.size());
    const double a = plane.particleSize;
    for (std::size_t k = 0; k < plane.bonds.size(); ++k) {
      const BondSite& site = plane.bonds[k];
      EXPECT_EQ(s.bonds.cellA[k], static_cast<std::int32_t>(site.i));
      EXPECT_EQ(s.bonds.cellB[k], static_cast<std::int32_t>(site.j));
      const double h = site.sharedEdgeLength;
      // the plane's h sums the projections of the common pieces, the face spans the common edge's
      // ends: the two polygons' copies of a vertex differ by the clip's rounding, of a, not of h
      EXPECT_NEAR(s.bonds.area[k], h * t, kRelative * a * t);
      EXPECT_NEAR(s.bonds.centroid[k].x, site.edgeMidpoint.x, kRelative * 0.06);
      EXPECT_NEAR(s.bonds.centroid[k].y, site.edgeMidpoint.y, kRelative * 0.06);
      EXPECT_NEAR(s.bonds.centroid[k].z, 0.5 * t, kRelative * t);
      const Vec3 n = s.bonds.normal[k];
      EXPECT_EQ(n.z, 0.0);
      // from i to j: towards j's centroid
      const Vec2 chord = centroid(plane.particles[site.j]) - centroid(plane.particles[site.i]);
      EXPECT_GT(n.x * chord.x + n.y * chord.y, 0.0);
      const double aboutZ = t * h * h * h / 12.0, aboutEdge = h * t * t * t / 12.0;
      const double scale = t * a * a * a / 12.0 + a * t * t * t / 12.0;
      EXPECT_NEAR(s.bonds.secondMomentMajor[k], std::max(aboutZ, aboutEdge), kRelative * scale) << k;
      EXPECT_NEAR(s.bonds.secondMomentMinor[k], std::min(aboutZ, aboutEdge), kRelative * scale) << k;
      // the major axis is z where the face is wider than thick, the edge where thinner
      const Vec3 major = s.bonds.majorAxis[k];
      EXPECT_NEAR(std::abs(major.z), aboutZ > aboutEdge ? 1.0 : 0.0, 1e-12);
      // the bond's face is the common edge's part of cellA's side face
      const int f = s.bonds.faceA[k];
      EXPECT_GE(f, s.cells.cellFaceBegin[site.i]);
      EXPECT_LT(f, s.cells.cellFaceBegin[site.i + 1] - 2);
      EXPECT_EQ(s.cells.faceNeighbour[static_cast<std::size_t>(f)], static_cast<std::int32_t>(site.j));
    }

    // welded: every shared side face's twin names it back with the same vertices reversed
    // wherever the two plane edges coincide (both ends the same welded vertices)
    int welded = 0, shared = 0;
    for (int f = 0; f < s.cells.faceCount(); ++f) {
      const int twin = s.cells.faceTwin[static_cast<std::size_t>(f)];
      if (s.cells.faceNeighbour[static_cast<std::size_t>(f)] < 0) {
        EXPECT_EQ(twin, -1);
        continue;
      }
      ++shared;
      ASSERT_GE(twin, 0);
      EXPECT_EQ(s.cells.faceTwin[static_cast<std::size_t>(twin)], f);
      const int* a = &s.cells.corners[static_cast<std::size_t>(s.cells.faceCornerBegin[static_cast<std::size_t>(f)])];
      const int* b = &s.cells.corners[static_cast<std::size_t>(s.cells.faceCornerBegin[static_cast<std::size_t>(twin)])];
      if (a[0] == b[1] && a[1] == b[0] && a[2] == b[3] && a[3] == b[2]) ++welded;
    }
    EXPECT_GT(shared, 0);
    EXPECT_EQ(welded, shared) << "shared side faces whose plane edges do not coincide";
    // every cell a valid convex polyhedron
    ConvexPolyhedron cell;
    for (int c = 0; c < s.cellCount(); ++c) {
      cellPolyhedron(s.cells, c, &cell);
      EXPECT_TRUE(isValidConvexPolyhedron(cell, 1e-12 * s.particleSize)) << c;
    }
  }
}

TEST(Specimen3DExtrusion, RefusesAnOutlineOtherThanARectangleAndABadThickness) {
  SpecimenParameters p = planeParameters(2);
  p.outline = {{0.0, 0.0}, {0.04, 0.0}, {0.05, 0.03}, {0.0, 0.04}};
  const Specimen quadrilateral = generateSpecimen(p);
  EXPECT_THROW(extrudeSpecimen(quadrilateral, 0.01), SpecimenError);
  const Specimen box = generateSpecimen(planeParameters(2));
  EXPECT_THROW(extrudeSpecimen(box, 0.0), SpecimenError);
  EXPECT_THROW(extrudeSpecimen(box, std::nan("")), SpecimenError);
  EXPECT_NO_THROW(extrudeSpecimen(box, 0.01));
}

}  // namespace
}  // namespace polycrack

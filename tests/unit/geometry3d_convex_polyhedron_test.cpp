// Convex polyhedra (geometry3d/convex_polyhedron, geometry3d/polyhedron_clip): volume, centroid
// and inertia tensor against closed forms (cube, box, regular tetrahedron and octahedron, moved
// and turned copies) and against CGAL (PMP::volume, PMP::centroid; the inertia summed over a
// Delaunay tetrahedralisation of the vertices, a decomposition independent of the fan over the
// faces), the representation's invariants, support points, extents and the capacity check.
#include <CGAL/Delaunay_triangulation_3.h>
#include <gtest/gtest.h>

#include <cmath>

#include "geometry3d_oracle.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/geometry3d/polyhedron_clip.hpp"

namespace polycrack {
namespace {

using test3d::Kernel;

void expectTensorNear(const SymmetricMatrix3& m, const SymmetricMatrix3& expected, double tolerance) {
  EXPECT_NEAR(m.xx, expected.xx, tolerance);
  EXPECT_NEAR(m.yy, expected.yy, tolerance);
  EXPECT_NEAR(m.zz, expected.zz, tolerance);
  EXPECT_NEAR(m.xy, expected.xy, tolerance);
  EXPECT_NEAR(m.yz, expected.yz, tolerance);
  EXPECT_NEAR(m.zx, expected.zx, tolerance);
}

void expectVecNear(Vec3 v, Vec3 expected, double tolerance) {
  EXPECT_NEAR(v.x, expected.x, tolerance);
  EXPECT_NEAR(v.y, expected.y, tolerance);
  EXPECT_NEAR(v.z, expected.z, tolerance);
}

SymmetricMatrix3 isotropic(double value) { return {value, value, value, 0.0, 0.0, 0.0}; }

// The cube [-1, 1]^3 cut by the planes n_k . x <= d (n_k = s_k / sqrt 3).
ConvexPolyhedron cubeCutBy(const Vec3* directions, int count, double d) {
  ConvexPolyhedron p = makeBox({-1, -1, -1}, {1, 1, 1});
  for (int k = 0; k < count; ++k) cutByPlane(&p, normalized(directions[k]), d, static_cast<std::uint16_t>(6 + k));
  return p;
}

// Regular tetrahedron with vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1) (edge 2 sqrt 2):
// its four face planes pass through corners of the cube, the clip's degenerate case.
ConvexPolyhedron regularTetrahedron() {
  const Vec3 d[4] = {{-1, -1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}};
  return cubeCutBy(d, 4, 1.0 / std::sqrt(3.0));
}

// Regular octahedron |x| + |y| + |z| <= 1 (edge sqrt 2): its vertices lie at the centres of the
// cube's faces, which shrink to points and are dropped.
ConvexPolyhedron regularOctahedron() {
  Vec3 d[8];
  for (int k = 0; k < 8; ++k) d[k] = {(k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0};
  return cubeCutBy(d, 8, 1.0 / std::sqrt(3.0));
}

TEST(PolyhedronMass, UnitCube) {
  const ConvexPolyhedron cube = makeBox({0, 0, 0}, {1, 1, 1});
  ASSERT_TRUE(isValidConvexPolyhedron(cube, 1e-15));
  const PolyhedronMassProperties m = massProperties(cube);
  EXPECT_NEAR(m.volume, 1.0, 1e-15);
  expectVecNear(m.centroid, {0.5, 0.5, 0.5}, 1e-15);
  expectTensorNear(m.inertia, isotropic(1.0 / 6.0), 1e-15);  // m (a^2 + a^2) / 12
}

TEST(PolyhedronMass, Box) {
  const double a = 0.3, b = 1.7, c = 0.9;
  const Vec3 lo{-2.0, 5.0, 1.5};
  const ConvexPolyhedron box = makeBox(lo, lo + Vec3{a, b, c});
  const PolyhedronMassProperties m = massProperties(box);
  const double v = a * b * c;
  EXPECT_NEAR(m.volume, v, 1e-15 * v);
  expectVecNear(m.centroid, lo + 0.5 * Vec3{a, b, c}, 1e-14);
  expectTensorNear(m.inertia, {v * (b * b + c * c) / 12, v * (a * a + c * c) / 12, v * (a * a + b * b) / 12, 0, 0, 0}, 1e-15);
  Vec3 l, h;
  extents(box, &l, &h);
  EXPECT_EQ(l, lo);
  const Vec3 hi = lo + Vec3{a, b, c};
  EXPECT_EQ(h, hi);
  EXPECT_NEAR(boundingRadius(box, m.centroid), 0.5 * std::sqrt(a * a + b * b + c * c), 1e-15);
  const Vec3 corner = lo + Vec3{a, 0, c};
  EXPECT_EQ(supportPoint(box, Vec3{1, -2, 3}), corner);
}

// A regular polyhedron about the origin: its counts, volume and isotropic inertia V edge^2 / k.
void expectRegular(const ConvexPolyhedron& p, int vertices, int faces, double volume, double edge, double k) {
  ASSERT_TRUE(isValidConvexPolyhedron(p, 1e-14));
  EXPECT_EQ(p.vertexCount, vertices);
  EXPECT_EQ(p.faceCount, faces);
  const PolyhedronMassProperties m = massProperties(p);
  EXPECT_NEAR(m.volume, volume, 1e-14);
  expectVecNear(m.centroid, {0, 0, 0}, 1e-15);
  expectTensorNear(m.inertia, isotropic(volume * edge * edge / k), 1e-14);
}

// V = a^3 / (6 sqrt 2) = 8/3 for a = 2 sqrt 2, I = m a^2 / 20.
TEST(PolyhedronMass, RegularTetrahedron) {
  const double edge = 2.0 * std::sqrt(2.0);
  expectRegular(regularTetrahedron(), 4, 4, edge * edge * edge / (6.0 * std::sqrt(2.0)), edge, 20.0);
}

// V = sqrt 2 / 3 a^3 = 4/3 for a = sqrt 2, I = m a^2 / 10.
TEST(PolyhedronMass, RegularOctahedron) {
  const double edge = std::sqrt(2.0);
  expectRegular(regularOctahedron(), 6, 8, std::sqrt(2.0) / 3.0 * edge * edge * edge, edge, 10.0);
}

// A shape placed anywhere and turned: the volume is kept, the centroid is the position, the
// inertia tensor turns as R I R^T (the box's is anisotropic, so the rotation shows).
TEST(PolyhedronMass, MovedAndTurnedCopies) {
  Rng rng(7);
  const ConvexPolyhedron shapes[3] = {makeBox({0, 0, 0}, {0.3, 1.7, 0.9}), regularTetrahedron(), regularOctahedron()};
  for (const ConvexPolyhedron& world : shapes) {
    Vec3 c;
    const PolyhedronShape shape = makePolyhedronShape(world, &c);
    const PolyhedronMassProperties reference = massProperties(world);
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 position{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
      const Matrix3 rotation = test3d::randomRotation(rng);
      ConvexPolyhedron placed;
      placeShape(shape, position, rotation, &placed);
      ASSERT_TRUE(isValidConvexPolyhedron(placed, 1e-13));
      const PolyhedronMassProperties m = massProperties(placed);
      EXPECT_NEAR(m.volume, reference.volume, 1e-14 * reference.volume);
      expectVecNear(m.centroid, position, 1e-14 * 10);
      expectTensorNear(m.inertia, rotated(rotation, reference.inertia), 1e-13 * reference.inertia.trace());
      EXPECT_NEAR(placed.boundingRadius, boundingRadius(placed, position), 1e-13);
    }
  }
}

// A translated copy is the same solid moved: valid, with the volume and inertia unchanged (to
// rounding, 1e-14 relative), the centroid and bounding centre moved by the shift, and every
// vertex on its faces' moved planes.
TEST(PolyhedronMass, TranslatedCopies) {
  Rng rng(11);
  const ConvexPolyhedron shapes[3] = {makeBox({0, 0, 0}, {0.3, 1.7, 0.9}), regularTetrahedron(), regularOctahedron()};
  for (const ConvexPolyhedron& p : shapes) {
    const PolyhedronMassProperties reference = massProperties(p);
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 shift{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
      const ConvexPolyhedron moved = translated(p, shift);
      ASSERT_TRUE(isValidConvexPolyhedron(moved, 1e-13));
      const PolyhedronMassProperties m = massProperties(moved);
      EXPECT_NEAR(m.volume, reference.volume, 1e-14 * reference.volume);
      expectVecNear(m.centroid, reference.centroid + shift, 1e-14 * 10);
      expectTensorNear(m.inertia, reference.inertia, 1e-13 * reference.inertia.trace());
      expectVecNear(moved.centre, p.centre + shift, 1e-14 * 10);
      EXPECT_EQ(moved.boundingRadius, p.boundingRadius);
    }
  }
}

// Random hulls and Voronoi-like cells at specimen scale (radius 0.5..2 mm, anywhere in a 10 cm
// cube): volume and centroid against CGAL's PMP::volume / PMP::centroid of the triangulated
// mesh (relative to the cell's nominal centre), the inertia tensor against the sum over CGAL's Delaunay tetrahedralisation of the
// vertices (each tetrahedron's second moment V/20 (sum p_i p_i^T + s s^T), s = sum p_i, about the
// CGAL centroid). Relative to V (volume), r (centroid) and V r^2 (inertia), r the bounding radius.
TEST(PolyhedronMass, RandomAgainstCgal) {
  Rng rng(11);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 centre{rng.uniform(0, 0.1), rng.uniform(0, 0.1), rng.uniform(0, 0.1)};
    const double r = 1e-3 * rng.uniform(0.5, 2.0);
    const ConvexPolyhedron p = test3d::randomPolyhedron(rng, centre, r);
    // Planes to the rounding of coordinates below 0.2 m.
    ASSERT_TRUE(isValidConvexPolyhedron(p, 1e-15)) << trial;
    const PolyhedronMassProperties m = massProperties(p);
    test3d::Mesh mesh = test3d::toMesh(p, centre);
    test3d::PMP::triangulate_faces(mesh);
    const double volume = test3d::PMP::volume(mesh);
    const Vec3 c = centre + test3d::fromCgal(test3d::PMP::centroid(mesh));
    EXPECT_NEAR(m.volume, volume, 1e-12 * volume) << trial;
    expectVecNear(m.centroid, c, 1e-12 * r);

    std::vector<test3d::Point3> points;
    for (int i = 0; i < p.vertexCount; ++i) points.push_back(test3d::toCgal(p.vertices[static_cast<std::size_t>(i)]));
    CGAL::Delaunay_triangulation_3<Kernel> dt(points.begin(), points.end());
    double tetraVolume = 0.0;
    SymmetricMatrix3 second;
    for (auto cell = dt.finite_cells_begin(); cell != dt.finite_cells_end(); ++cell) {
      Vec3 q[4], s;
      for (int k = 0; k < 4; ++k) {
        q[k] = test3d::fromCgal(cell->vertex(k)->point()) - c;
        s += q[k];
      }
      const double v = CGAL::volume(cell->vertex(0)->point(), cell->vertex(1)->point(), cell->vertex(2)->point(),
                                    cell->vertex(3)->point());
      tetraVolume += v;
      SymmetricMatrix3 sum = outer(s);
      for (const Vec3& x : q) sum += outer(x);
      second += (v / 20.0) * sum;
    }
    EXPECT_NEAR(tetraVolume, volume, 1e-12 * volume);
    const double t = second.trace();
    const SymmetricMatrix3 inertia{t - second.xx, t - second.yy, t - second.zz, -second.xy, -second.yz, -second.zx};
    expectTensorNear(m.inertia, inertia, 1e-12 * volume * r * r);
  }
}

// Voronoi-like cells from the clip: faces with at least 3 edges at every vertex, no vertex
// unused; the support point is the vertex of greatest height.
TEST(PolyhedronClip, CellsAreValidAndSupportIsHighest) {
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexPolyhedron p = test3d::randomCell(rng, {0.05, 0.02, 0.07}, 1e-3);
    ASSERT_TRUE(isValidConvexPolyhedron(p, 1e-15)) << trial;
    const Vec3 u = test3d::randomUnit(rng);
    const Vec3 s = supportPoint(p, u);
    for (int i = 0; i < p.vertexCount; ++i) EXPECT_LE(dot(p.vertices[static_cast<std::size_t>(i)], u), dot(s, u));
    Vec3 lo, hi;
    extents(p, &lo, &hi);
    EXPECT_EQ(hi.x, supportPoint(p, {1, 0, 0}).x);
    EXPECT_EQ(lo.z, supportPoint(p, {0, 0, -1}).z);
  }
}

// A plane that leaves the polyhedron whole or takes all of it.
TEST(PolyhedronClip, UnchangedAndEmpty) {
  const ConvexPolyhedron cube = makeBox({0, 0, 0}, {1, 1, 1});
  ConvexPolyhedron out;
  EXPECT_EQ(clipByPlane(cube, {1, 0, 0}, 1.0, 99, 1e-14, &out), ClipOutcome::Touching);  // the +x face on it
  EXPECT_EQ(clipByPlane(cube, {-1, 0, 0}, 0.0, 99, 1e-14, &out), ClipOutcome::Touching);
  EXPECT_EQ(clipByPlane(cube, {1, 0, 0}, 1.5, 99, 1e-14, &out), ClipOutcome::Unchanged);
  EXPECT_EQ(clipByPlane(cube, {1, 0, 0}, 0.0, 99, 1e-14, &out), ClipOutcome::Empty);       // only the -x face on it
  EXPECT_EQ(clipByPlane(cube, normalized({1, 1, 1}), 0.0, 99, 1e-14, &out), ClipOutcome::Empty);  // a vertex on it
  ASSERT_EQ(clipByPlane(cube, {0, 0, 1}, 0.25, 99, 1e-14, &out), ClipOutcome::Clipped);
  EXPECT_NEAR(massProperties(out).volume, 0.25, 1e-16);
  EXPECT_EQ(out.faces[static_cast<std::size_t>(out.faceCount - 1)].label, 99);
}

// More faces than the capacity stops the program in every build type.
TEST(PolyhedronClipDeathTest, FaceCapacityIsChecked) {
  EXPECT_DEATH(
      {
        ConvexPolyhedron p = makeBox({-1, -1, -1}, {1, 1, 1});
        Rng rng(3);
        for (int k = 0; k < 400; ++k) cutByPlane(&p, test3d::randomUnit(rng), 0.9, static_cast<std::uint16_t>(k));
      },
      "capacity exceeded");
}

}  // namespace
}  // namespace polycrack

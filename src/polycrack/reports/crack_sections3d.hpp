#pragma once
// The crack pattern of a 3D test on plane sections (docs/tests.md, "Compression in 3D"): the
// specimen cut by an axis-aligned plane, each cell's section filled by the cell's damage (the
// broken fraction of its bonds), the traces of the broken faces on the plane as red lines, the
// platens' sections dark; PNG pictures through reports/picture. Sections through the centre show
// the inner cracks (a cone, a splitting plane), sections just inside a face what a laboratory sees
// on the specimen's surface.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/core/vec3.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"

namespace polycrack {

// An axis-aligned plane x_axis = offset (axis 0, 1, 2 for x, y, z), drawn in its own 2D frame:
// the section of the plane z = c (or x = c) shows (x, y) (or (z, y)), the load axis y up; that of
// y = c shows (x, z).
struct SectionPlane {
  int axis = 2;
  double offset = 0.0;  // [m]
  // The picture's coordinates of a point of the plane, and its normal.
  Vec2 project(Vec3 x) const;
  Vec3 normal() const;
};

// The section of a placed convex polyhedron by the plane: the cap face of its clip by the plane
// (geometry3d/polyhedron_clip), in the plane's 2D frame, counter-clockwise; empty when the plane
// misses the polyhedron or only touches it. A convex polygon of at most one vertex per face.
std::vector<Vec2> polyhedronSection(PolyhedronView polyhedron, const SectionPlane& plane);

// The trace of a planar convex loop (a face) on the plane: the segment between the two points
// where its edges cross the plane (x = v_a + s_a / (s_a - s_b) (v_b - v_a) on the edge (a, b)
// with signed distances s_a, s_b of opposite signs), in the plane's 2D frame. False when the
// face lies on one side of the plane, or in it.
bool faceTrace(const Vec3* loop, int n, const SectionPlane& plane, Vec2* from, Vec2* to);

// What a section picture draws, in the plane's 2D frame: the cut cells' sections (split into
// fans of at most kMaxPolygonVertices vertices, each with its cell's damage), the traces of the
// broken faces (pairs of end points) and the platens' sections.
struct CrackSection {
  std::vector<ConvexPolygon> cells;
  std::vector<double> damage;   // per entry of `cells` [-]
  std::vector<int> cellOf;      // per entry of `cells`: the cell
  std::vector<Vec2> traces;     // broken faces: [2k], [2k + 1] the k-th trace's ends [m]
  std::vector<std::uint32_t> traceBond;  // per trace: the bond of the face
  std::vector<ConvexPolygon> bodies;
};

// The section of the test's current state: the cells placed from their state as the step places
// them (geometry3d placeShape), the broken faces moved rigidly with their first cell, the
// platens' boxes at their positions.
CrackSection crackSection(const Compression3DTest& test, const SectionPlane& plane);

// The pictures of the crack pattern at the end of a run into `dir` (pictures/):
// crack_section_xy.png, crack_section_zy.png, crack_section_xz.png (the planes z, x and y through
// the centre) and crack_face_xy.png, crack_face_zy.png (the planes a quarter of a particle size
// inside the faces z = min and x = min). Throws std::runtime_error naming a file it cannot write.
void writeCrackSections3D(const std::filesystem::path& dir, const Compression3DTest& test);

}  // namespace polycrack

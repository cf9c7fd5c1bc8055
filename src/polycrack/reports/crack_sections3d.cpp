#include "polycrack/reports/crack_sections3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "polycrack/geometry3d/polyhedron_clip.hpp"
#include "polycrack/reports/picture.hpp"

namespace polycrack {
namespace fs = std::filesystem;

namespace {

double component(Vec3 x, int axis) { return axis == 0 ? x.x : (axis == 1 ? x.y : x.z); }

// The polygon's signed area (positive counter-clockwise) [m^2].
double signedAreaOf(const std::vector<Vec2>& p) { return p.size() < 3 ? 0.0 : signedArea(p.data(), static_cast<int>(p.size())); }

// A convex polygon as fans of at most kMaxPolygonVertices vertices about its first vertex (the
// picture's polygons have that capacity; a section of a cell of many faces may exceed it).
// Returns the number of fans appended.
std::size_t appendFans(const std::vector<Vec2>& polygon, std::vector<ConvexPolygon>* into) {
  const std::size_t n = polygon.size();
  std::size_t first = 1, fans = 0;
  while (first + 1 < n) {
    ConvexPolygon fan;
    fan.push(polygon[0]);
    const std::size_t last = std::min(n - 1, first + static_cast<std::size_t>(kMaxPolygonVertices) - 2);
    for (std::size_t k = first; k <= last; ++k) fan.push(polygon[k]);
    into->push_back(fan);
    ++fans;
    first = last;
  }
  return fans;
}

}  // namespace

Vec2 SectionPlane::project(Vec3 x) const {
  switch (axis) {
    case 0: return {x.z, x.y};
    case 1: return {x.x, x.z};
    default: return {x.x, x.y};
  }
}

Vec3 SectionPlane::normal() const {
  return {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
}

std::vector<Vec2> polyhedronSection(PolyhedronView polyhedron, const SectionPlane& plane) {
  std::vector<Vec2> section;
  const Vec3 n = plane.normal();
  ConvexPolyhedron kept;
  const ClipOutcome outcome =
      clipByPlane(polyhedron, n, plane.offset, 0, defaultClipTolerance(polyhedron, plane.offset), &kept);
  if (outcome != ClipOutcome::Clipped) return section;
  // The cap: the one face of the plane (n, d) exactly (polyhedron_clip gives it that plane).
  for (int f = 0; f < kept.faceCount; ++f) {
    const PolyhedronFace& face = kept.faces[static_cast<std::size_t>(f)];
    if (!(face.normal == n) || face.offset != plane.offset) continue;
    const PolyhedronView view(kept);
    for (int k = 0; k < face.cornerCount; ++k) section.push_back(plane.project(view.corner(face, k)));
    break;
  }
  if (signedAreaOf(section) < 0.0) std::reverse(section.begin(), section.end());
  return section;
}

bool faceTrace(const Vec3* loop, int n, const SectionPlane& plane, Vec2* from, Vec2* to) {
  Vec3 points[2];
  int found = 0;
  for (int k = 0; k < n && found < 2; ++k) {
    const Vec3 a = loop[k], b = loop[(k + 1) % n];
    const double sa = component(a, plane.axis) - plane.offset, sb = component(b, plane.axis) - plane.offset;
    // A vertex on the plane counts once, as the start of its edge; a crossing strictly inside.
    if (sa == 0.0) {
      if (sb == 0.0) return false;  // an edge in the plane: the face lies in it or touches it
      points[found++] = a;
    } else if ((sa < 0.0) != (sb < 0.0) && sb != 0.0) {
      points[found++] = a + (sa / (sa - sb)) * (b - a);
    }
  }
  if (found < 2) return false;
  *from = plane.project(points[0]);
  *to = plane.project(points[1]);
  return true;
}

CrackSection crackSection(const Compression3DTest& test, const SectionPlane& plane) {
  CrackSection out;
  const System3D& s = test.system();
  const Specimen3D& specimen = test.specimen();
  const std::size_t n = s.particleCount();
  ConvexPolyhedron placed;
  for (std::size_t c = 0; c < n; ++c) {
    placeShape(s.constants.shape[c], s.state.position[c], toMatrix(s.state.orientation[c]), &placed);
    const std::vector<Vec2> section = polyhedronSection(placed, plane);
    if (section.size() < 3) continue;
    const std::uint32_t first = s.constants.bondStart[c], last = s.constants.bondStart[c + 1];
    std::uint32_t broken = 0;
    for (std::uint32_t b = first; b < last; ++b) broken += s.state.bondBroken[s.constants.bondOfParticle[b]];
    const double damage = last > first ? static_cast<double>(broken) / static_cast<double>(last - first) : 0.0;
    const std::size_t fans = appendFans(section, &out.cells);
    out.damage.insert(out.damage.end(), fans, damage);
    out.cellOf.insert(out.cellOf.end(), fans, static_cast<int>(c));
  }
  // The broken faces, moved rigidly with their first cell: x + R(q) R(q0)^T (v - x0).
  const CellComplex& cells = specimen.cells;
  const FaceBonds& bonds = specimen.bonds;
  std::vector<Vec3> loop;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (s.state.bondBroken[k] == 0) continue;
    const std::size_t c = static_cast<std::size_t>(bonds.cellA[k]);
    const int face = bonds.faceA[k];
    const Quaternion turn = s.state.orientation[c] * conjugate(test.initialOrientation()[c]);
    const Vec3 x0 = specimen.centroid[c], x = s.state.position[c];
    loop.clear();
    for (int corner = 0; corner < cells.faceCornerCount(face); ++corner) {
      loop.push_back(x + rotate(turn, cells.corner(face, corner) - x0));
    }
    Vec2 a, b;
    if (faceTrace(loop.data(), static_cast<int>(loop.size()), plane, &a, &b)) {
      out.traces.push_back(a);
      out.traces.push_back(b);
      out.traceBond.push_back(static_cast<std::uint32_t>(k));
    }
  }
  for (std::size_t b = 0; b < s.constants.bodySpec.size(); ++b) {
    const RigBody3DSpec& spec = s.constants.bodySpec[b];
    ConvexPolyhedron body = makeBox(spec.lo + s.state.bodies[b].position, spec.hi + s.state.bodies[b].position);
    updateBoundingSphere(&body);
    const std::vector<Vec2> section = polyhedronSection(body, plane);
    if (section.size() >= 3) appendFans(section, &out.bodies);
  }
  return out;
}

void writeCrackSections3D(const fs::path& dir, const Compression3DTest& test) {
  const Specimen3D& specimen = test.specimen();
  Vec3 lo = specimen.cells.vertices.front(), hi = lo;
  for (const Vec3& v : specimen.cells.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const double inside = 0.25 * specimen.particleSize;
  struct Picture {
    const char* file;
    SectionPlane plane;
    const char* where;
  };
  const Picture pictures[] = {
      {"crack_section_xy.png", {2, centre.z}, "z = %.1f mm (centre)"},
      {"crack_section_zy.png", {0, centre.x}, "x = %.1f mm (centre)"},
      {"crack_section_xz.png", {1, centre.y}, "y = %.1f mm (mid-height)"},
      {"crack_face_xy.png", {2, lo.z + inside}, "z = %.2f mm (under the face)"},
      {"crack_face_zy.png", {0, lo.x + inside}, "x = %.2f mm (under the face)"},
  };
  for (const Picture& p : pictures) {
    const CrackSection section = crackSection(test, p.plane);
    PictureScene scene;
    char where[128];
    std::snprintf(where, sizeof where, p.where, 1e3 * p.plane.offset);
    scene.title = std::string("section ") + where + ": broken faces red, step " + std::to_string(test.counts().steps);
    scene.polygons = section.cells;
    scene.values = section.damage;
    scene.valueMin = 0.0;
    scene.valueMax = 1.0;
    scene.valueName = "damage (broken bonds of the cell)";
    scene.valueUnit = "-";
    scene.traces = section.traces;
    scene.bodies = section.bodies;
    // The platens as bars beside the specimen: a window of the specimen's extent and a tenth of it.
    const Vec2 a = p.plane.project(lo), b = p.plane.project(hi);
    const Vec2 low{std::min(a.x, b.x), std::min(a.y, b.y)}, high{std::max(a.x, b.x), std::max(a.y, b.y)};
    const Vec2 margin = 0.1 * (high - low);
    scene.bodyWindow = WorldBox{low - margin, high + margin};
    writePicture(dir / p.file, scene);
  }
}

}  // namespace polycrack

#include "polycrack/specimen3d/extrusion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "polycrack/geometry/common_edge.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/geometry3d/face_section.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"
#include "polycrack/specimen/tolerances.hpp"

namespace polycrack {
namespace {

// The plane vertex index of each polygon corner (offset[i] + k), welded: corners within
// `tolerance` [m] of each other in both coordinates share the index of the first in (x, y) order.
std::vector<int> weldCorners(const Specimen& plane, const std::vector<int>& offset, double tolerance,
                             std::vector<Vec2>* vertices) {
  const std::size_t count = static_cast<std::size_t>(offset.back());
  std::vector<Vec2> corner(count);
  for (std::size_t i = 0; i < plane.particles.size(); ++i) {
    const ConvexPolygon& p = plane.particles[i];
    for (int k = 0; k < p.count; ++k) corner[static_cast<std::size_t>(offset[i] + k)] = p[k];
  }
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec2 u = corner[static_cast<std::size_t>(a)], v = corner[static_cast<std::size_t>(b)];
    return u.x < v.x || (u.x == v.x && (u.y < v.y || (u.y == v.y && a < b)));
  });
  std::vector<int> index(count, -1);
  for (std::size_t s = 0; s < count; ++s) {
    const int a = order[s];
    const Vec2 u = corner[static_cast<std::size_t>(a)];
    // an earlier corner within the tolerance (sorted by x: the scan stops beyond it)
    for (std::size_t r = s; r-- > 0;) {
      const int b = order[r];
      const Vec2 v = corner[static_cast<std::size_t>(b)];
      if (u.x - v.x > tolerance) break;
      if (std::abs(u.y - v.y) <= tolerance) {
        index[static_cast<std::size_t>(a)] = index[static_cast<std::size_t>(b)];
        break;
      }
    }
    if (index[static_cast<std::size_t>(a)] < 0) {
      index[static_cast<std::size_t>(a)] = static_cast<int>(vertices->size());
      vertices->push_back(u);
    }
  }
  return index;
}

// The edge of p on whose line both a and b lie (within `tolerance` [m]) and whose span holds
// their midpoint; -1 when none.
int edgeHolding(const ConvexPolygon& p, Vec2 a, Vec2 b, double tolerance) {
  const Vec2 mid = 0.5 * (a + b);
  for (int k = 0; k < p.count; ++k) {
    const Vec2 e0 = p[k], e = p[k + 1 == p.count ? 0 : k + 1] - e0;
    const double len = length(e);
    if (len == 0.0) continue;
    const Vec2 u = (1.0 / len) * e;
    if (std::abs(cross(u, a - e0)) > tolerance || std::abs(cross(u, b - e0)) > tolerance) continue;
    const double along = dot(mid - e0, u);
    if (along >= 0.0 && along <= len) return k;
  }
  return -1;
}

}  // namespace

Specimen3D extrudeSpecimen(const Specimen& plane, double t) {
  if (!(t > 0.0) || !std::isfinite(t)) throw SpecimenError("extruded specimen: the thickness must be positive and finite");
  if (plane.particles.empty()) throw SpecimenError("extruded specimen: the plane specimen has no particle");
  const double a = plane.particleSize;
  const double tolerance = specimen_tolerance::kCollinearEdge * a;
  Vec2 lo, hi;
  outlineBounds(plane.outline, &lo, &hi);
  for (const Vec2& v : plane.outline) {
    const bool corner = (std::abs(v.x - lo.x) <= tolerance || std::abs(v.x - hi.x) <= tolerance) &&
                        (std::abs(v.y - lo.y) <= tolerance || std::abs(v.y - hi.y) <= tolerance);
    if (!corner || plane.outline.size() != 4) {
      throw SpecimenError("extruded specimen: the plane outline must be a rectangle (its bounding box)");
    }
  }
  Specimen3D s;
  s.outline.shape = Outline3DShape::Box;
  s.outline.lo = {lo.x, lo.y, 0.0};
  s.outline.hi = {hi.x, hi.y, t};
  s.particleSize = a;
  const std::size_t n = plane.particles.size();
  for (std::size_t i = 0; i < n; ++i) s.generators.push_back({plane.seedPoints[i].x, plane.seedPoints[i].y, 0.5 * t});

  // The plane vertices, welded; plane vertex v is 3D vertex 2 v at z = 0 and 2 v + 1 at z = t.
  std::vector<int> offset(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + plane.particles[i].count;
  std::vector<Vec2> planeVertex;
  const std::vector<int> vertexOf = weldCorners(plane, offset, tolerance, &planeVertex);
  CellComplex& cells = s.cells;
  for (const Vec2& v : planeVertex) {
    cells.vertices.push_back({v.x, v.y, 0.0});
    cells.vertices.push_back({v.x, v.y, t});
  }

  // Each side face's neighbour: from the bonds' common edges first, then (an edge shared below
  // the bond's length) from any polygon that shares a piece of it, else the box face it lies on.
  std::vector<int> sideNeighbour(static_cast<std::size_t>(offset.back()), -1 - kBoxOutlineFaces);
  std::vector<Vec2> bondStart(plane.bonds.size()), bondEnd(plane.bonds.size());
  std::vector<int> bondEdge(plane.bonds.size(), -1);
  for (std::size_t k = 0; k < plane.bonds.size(); ++k) {
    const BondSite& site = plane.bonds[k];
    const ConvexPolygon& p = plane.particles[site.i];
    const ConvexPolygon& q = plane.particles[site.j];
    if (!commonEdge(p, q, tolerance, &bondStart[k], &bondEnd[k])) {
      throw SpecimenError("extruded specimen: a bond's particles share no edge");
    }
    bondEdge[k] = edgeHolding(p, bondStart[k], bondEnd[k], tolerance);
    const int back = edgeHolding(q, bondStart[k], bondEnd[k], tolerance);
    if (bondEdge[k] < 0 || back < 0) throw SpecimenError("extruded specimen: a bond's common edge lies on no edge of its particles");
    sideNeighbour[static_cast<std::size_t>(offset[site.i] + bondEdge[k])] = static_cast<int>(site.j);
    sideNeighbour[static_cast<std::size_t>(offset[site.j] + back)] = static_cast<int>(site.i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const ConvexPolygon& p = plane.particles[i];
    for (int k = 0; k < p.count; ++k) {
      int& neighbour = sideNeighbour[static_cast<std::size_t>(offset[i] + k)];
      if (neighbour >= 0) continue;
      const Vec2 mid = 0.5 * (p[k] + p[k + 1 == p.count ? 0 : k + 1]);
      if (std::abs(mid.x - lo.x) <= tolerance) neighbour = -1 - 0;
      else if (std::abs(mid.x - hi.x) <= tolerance) neighbour = -1 - 1;
      else if (std::abs(mid.y - lo.y) <= tolerance) neighbour = -1 - 2;
      else if (std::abs(mid.y - hi.y) <= tolerance) neighbour = -1 - 3;
      if (neighbour >= 0 || neighbour != -1 - kBoxOutlineFaces) continue;
      // an inner edge without a bond (shorter than specimen_tolerance::kBondEdge a): its partner
      for (std::size_t j = 0; j < n && neighbour < 0; ++j) {
        if (j == i) continue;
        Vec2 start, end;
        if (commonEdge(p, plane.particles[j], tolerance, &start, &end) &&
            edgeHolding(p, start, end, tolerance) == k) {
          neighbour = static_cast<int>(j);
        }
      }
      if (neighbour < 0) throw SpecimenError("extruded specimen: an inner edge has no neighbour");
    }
  }

  // The faces: per cell its side faces in edge order, then z = 0 (outline face 4), z = t (5).
  cells.cellFaceBegin.push_back(0);
  cells.faceCornerBegin.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    const ConvexPolygon& p = plane.particles[i];
    const auto planeIndex = [&](int k) { return vertexOf[static_cast<std::size_t>(offset[i] + (k % p.count))]; };
    for (int k = 0; k < p.count; ++k) {
      const int v0 = planeIndex(k), v1 = planeIndex(k + 1);
      for (int corner : {2 * v0, 2 * v1, 2 * v1 + 1, 2 * v0 + 1}) cells.corners.push_back(corner);
      cells.faceNeighbour.push_back(sideNeighbour[static_cast<std::size_t>(offset[i] + k)]);
      cells.faceCornerBegin.push_back(static_cast<std::int32_t>(cells.corners.size()));
    }
    for (int k = p.count; k-- > 0;) cells.corners.push_back(2 * planeIndex(k));
    cells.faceNeighbour.push_back(-1 - 4);
    cells.faceCornerBegin.push_back(static_cast<std::int32_t>(cells.corners.size()));
    for (int k = 0; k < p.count; ++k) cells.corners.push_back(2 * planeIndex(k) + 1);
    cells.faceNeighbour.push_back(-1 - 5);
    cells.faceCornerBegin.push_back(static_cast<std::int32_t>(cells.corners.size()));
    cells.cellFaceBegin.push_back(static_cast<std::int32_t>(cells.faceNeighbour.size()));
  }
  // Twins: the side face of the neighbour whose neighbour is this cell.
  cells.faceTwin.assign(cells.faceNeighbour.size(), -1);
  for (int c = 0; c < cells.cellCount(); ++c) {
    for (int f = cells.cellFaceBegin[static_cast<std::size_t>(c)]; f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      const int j = cells.faceNeighbour[static_cast<std::size_t>(f)];
      if (j < 0) continue;
      for (int g = cells.cellFaceBegin[static_cast<std::size_t>(j)]; g < cells.cellFaceBegin[static_cast<std::size_t>(j) + 1]; ++g) {
        if (cells.faceNeighbour[static_cast<std::size_t>(g)] == c) {
          cells.faceTwin[static_cast<std::size_t>(f)] = g;
          break;
        }
      }
    }
  }

  s.volume.resize(n);
  s.centroid.resize(n);
  s.inertia.resize(n);
  ConvexPolyhedron cell;
  for (std::size_t c = 0; c < n; ++c) {
    cellPolyhedron(cells, static_cast<int>(c), &cell);
    const PolyhedronMassProperties m = massProperties(cell);
    s.volume[c] = m.volume;
    s.centroid[c] = m.centroid;
    s.inertia[c] = m.inertia;
  }

  // The bonds in the plane's order, each on its common edge times [0, t].
  FaceBonds& bonds = s.bonds;
  for (std::size_t k = 0; k < plane.bonds.size(); ++k) {
    const BondSite& site = plane.bonds[k];
    const Vec2 u = bondStart[k], v = bondEnd[k];
    const Vec3 loop[4] = {{u.x, u.y, 0.0}, {v.x, v.y, 0.0}, {v.x, v.y, t}, {u.x, u.y, t}};
    const FaceSection section = faceSection(loop, 4);
    bonds.cellA.push_back(static_cast<std::int32_t>(site.i));
    bonds.cellB.push_back(static_cast<std::int32_t>(site.j));
    bonds.faceA.push_back(cells.cellFaceBegin[site.i] + bondEdge[k]);
    bonds.area.push_back(section.area);
    bonds.centroid.push_back(section.centroid);
    bonds.normal.push_back(section.normal);
    bonds.secondMomentMajor.push_back(section.secondMomentMajor);
    bonds.secondMomentMinor.push_back(section.secondMomentMinor);
    bonds.majorAxis.push_back(section.majorAxis);
    bonds.minorAxis.push_back(section.minorAxis);
  }
  return s;
}

}  // namespace polycrack

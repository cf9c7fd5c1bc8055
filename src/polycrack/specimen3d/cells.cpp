#include "polycrack/specimen3d/cells.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <voro++.hh>

#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

// Two copies of a vertex closer than this (in lattice units, i.e. relative to a) are one vertex.
constexpr double kWeldTolerance = 1e-9;
// voro++'s blocks: about 5 generators per block (its documentation's advice).
constexpr double kBlockSide = 1.7;  // [lattice units]

int blocksAlong(double extent) { return std::max(1, static_cast<int>(extent / kBlockSide)); }

// The vertices of one cell as voro++ gives them, and its faces (neighbour, loop).
struct RawCell {
  std::vector<double> xyz;
  std::vector<int> faceVertices;  // per face: n, then n vertex indices
  std::vector<int> neighbours;
};

}  // namespace

CellComplex buildCellComplex(const std::vector<Vec3>& generators, const Outline3D& outline, double a) {
  const double inverse = 1.0 / a;
  const Vec3 extent = inverse * (outline.hi - outline.lo);
  auto toLattice = [&](Vec3 p) { return inverse * (p - outline.lo); };
  voro::container container(0.0, extent.x, 0.0, extent.y, 0.0, extent.z, blocksAlong(extent.x),
                            blocksAlong(extent.y), blocksAlong(extent.z), false, false, false, 8);
  voro::particle_order order;
  for (std::size_t i = 0; i < generators.size(); ++i) {
    const Vec3 u = toLattice(generators[i]);
    container.put(order, static_cast<int>(i), u.x, u.y, u.z);
  }
  // The facets in lattice units: n . u <= (offset - n . lo) / a.
  std::vector<OutlinePlane> facets;
  for (const OutlinePlane& f : outline.facets) facets.push_back({f.normal, inverse * (f.offset - dot(f.normal, outline.lo))});

  CellComplex cells;
  cells.cellFaceBegin.reserve(generators.size() + 1);
  cells.cellFaceBegin.push_back(0);
  cells.faceCornerBegin.push_back(0);
  std::vector<Vec3> latticeVertices;  // welded, lattice units
  voro::voronoicell_neighbor vc;
  voro::c_loop_order loop(container, order);
  RawCell raw;
  std::vector<int> global;  // local vertex -> welded index
  int expected = 0;
  if (loop.start()) {
    do {
      if (!container.compute_cell(vc, loop)) throw SpecimenError("3D specimen: voro++ returned an empty cell");
      const int id = loop.pid();
      if (id != expected) throw SpecimenError("3D specimen: voro++ visited the cells out of order");
      ++expected;
      double x = 0.0, y = 0.0, z = 0.0;
      loop.pos(x, y, z);
      // The facets that can reach the cell: closer to the generator than its farthest vertex
      // (max_radius_squared is a bound on that distance squared).
      for (std::size_t k = 0; k < facets.size(); ++k) {
        const double distance = facets[k].offset - (facets[k].normal.x * x + facets[k].normal.y * y + facets[k].normal.z * z);
        if (distance * distance >= vc.max_radius_squared() && distance > 0.0) continue;
        if (!vc.nplane(facets[k].normal.x, facets[k].normal.y, facets[k].normal.z, 2.0 * distance,
                       -1 - kBoxOutlineFaces - static_cast<int>(k))) {
          throw SpecimenError("3D specimen: a generator outside the outline");
        }
      }
      vc.vertices(x, y, z, raw.xyz);
      vc.face_vertices(raw.faceVertices);
      vc.neighbors(raw.neighbours);
      const int vertexCount = static_cast<int>(raw.xyz.size() / 3);
      global.assign(static_cast<std::size_t>(vertexCount), -1);
      auto rawVertex = [&](int k) {
        return Vec3{raw.xyz[3 * static_cast<std::size_t>(k)], raw.xyz[3 * static_cast<std::size_t>(k) + 1],
                    raw.xyz[3 * static_cast<std::size_t>(k) + 2]};
      };
      // Weld to the cells of lower index across this cell's faces.
      std::size_t at = 0;
      for (std::size_t f = 0; f < raw.neighbours.size(); ++f) {
        const int n = raw.faceVertices[at];
        const int j = raw.neighbours[f];
        if (j >= 0 && j < id) {
          for (int k = 0; k < n; ++k) {
            const int local = raw.faceVertices[at + 1 + static_cast<std::size_t>(k)];
            if (global[static_cast<std::size_t>(local)] >= 0) continue;
            const Vec3 v = rawVertex(local);
            for (int g = cells.faceCornerBegin[static_cast<std::size_t>(cells.cellFaceBegin[static_cast<std::size_t>(j)])];
                 g < cells.faceCornerBegin[static_cast<std::size_t>(cells.cellFaceBegin[static_cast<std::size_t>(j) + 1])]; ++g) {
              const int candidate = cells.corners[static_cast<std::size_t>(g)];
              if (lengthSquared(latticeVertices[static_cast<std::size_t>(candidate)] - v) <= kWeldTolerance * kWeldTolerance) {
                global[static_cast<std::size_t>(local)] = candidate;
                break;
              }
            }
          }
        }
        at += 1 + static_cast<std::size_t>(n);
      }
      // The rest are new vertices, put on the box walls they lie on.
      for (int k = 0; k < vertexCount; ++k) {
        if (global[static_cast<std::size_t>(k)] >= 0) continue;
        Vec3 v = rawVertex(k);
        double* c[3] = {&v.x, &v.y, &v.z};
        const double hi[3] = {extent.x, extent.y, extent.z};
        for (int axis = 0; axis < 3; ++axis) {
          if (std::abs(*c[axis]) <= kWeldTolerance) *c[axis] = 0.0;
          if (std::abs(*c[axis] - hi[axis]) <= kWeldTolerance) *c[axis] = hi[axis];
        }
        global[static_cast<std::size_t>(k)] = static_cast<int>(latticeVertices.size());
        latticeVertices.push_back(v);
      }
      // The faces: loops of welded indices, counter-clockwise seen from outside, without the
      // repeats that welding may leave; a loop of fewer than three vertices is no face.
      const Vec3 p{x, y, z};
      at = 0;
      for (std::size_t f = 0; f < raw.neighbours.size(); ++f) {
        const int n = raw.faceVertices[at];
        const std::size_t first = cells.corners.size();
        for (int k = 0; k < n; ++k) {
          const int g = global[static_cast<std::size_t>(raw.faceVertices[at + 1 + static_cast<std::size_t>(k)])];
          if (cells.corners.size() > first && cells.corners.back() == g) continue;
          cells.corners.push_back(g);
        }
        while (cells.corners.size() > first + 1 && cells.corners.back() == cells.corners[first]) cells.corners.pop_back();
        at += 1 + static_cast<std::size_t>(n);
        const std::size_t count = cells.corners.size() - first;
        if (count < 3) {
          cells.corners.resize(first);
          continue;
        }
        // Orientation: the area vector points away from the generator, which lies inside.
        const Vec3 o = latticeVertices[static_cast<std::size_t>(cells.corners[first])];
        Vec3 s;
        for (std::size_t k = 1; k + 1 < count; ++k) {
          s += cross(latticeVertices[static_cast<std::size_t>(cells.corners[first + k])] - o,
                     latticeVertices[static_cast<std::size_t>(cells.corners[first + k + 1])] - o);
        }
        if (dot(s, o - p) < 0.0) std::reverse(cells.corners.begin() + static_cast<std::ptrdiff_t>(first), cells.corners.end());
        cells.faceNeighbour.push_back(raw.neighbours[f]);
        cells.faceCornerBegin.push_back(static_cast<std::int32_t>(cells.corners.size()));
      }
      cells.cellFaceBegin.push_back(static_cast<std::int32_t>(cells.faceNeighbour.size()));
    } while (loop.inc());
  }
  if (expected != static_cast<int>(generators.size())) throw SpecimenError("3D specimen: voro++ left out cells");

  cells.vertices.resize(latticeVertices.size());
  for (std::size_t k = 0; k < latticeVertices.size(); ++k) {
    const Vec3 u = latticeVertices[k];
    cells.vertices[k] = outline.lo + a * u;
  }
  // Box walls exactly (a u may round off the wall by an ulp).
  const double lo[3] = {outline.lo.x, outline.lo.y, outline.lo.z}, hi[3] = {outline.hi.x, outline.hi.y, outline.hi.z};
  const double ext[3] = {extent.x, extent.y, extent.z};
  for (std::size_t k = 0; k < latticeVertices.size(); ++k) {
    const double u[3] = {latticeVertices[k].x, latticeVertices[k].y, latticeVertices[k].z};
    double* w[3] = {&cells.vertices[k].x, &cells.vertices[k].y, &cells.vertices[k].z};
    for (int axis = 0; axis < 3; ++axis) {
      if (u[axis] == 0.0) *w[axis] = lo[axis];
      if (u[axis] == ext[axis]) *w[axis] = hi[axis];
    }
  }

  // Twins: the face of the neighbour that names this cell, with the same loop reversed.
  cells.faceTwin.assign(cells.faceNeighbour.size(), -1);
  for (int c = 0; c < cells.cellCount(); ++c) {
    for (int f = cells.cellFaceBegin[static_cast<std::size_t>(c)]; f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      const int j = cells.faceNeighbour[static_cast<std::size_t>(f)];
      if (j < 0 || cells.faceTwin[static_cast<std::size_t>(f)] >= 0) continue;
      int twin = -1;
      for (int g = cells.cellFaceBegin[static_cast<std::size_t>(j)]; g < cells.cellFaceBegin[static_cast<std::size_t>(j) + 1]; ++g) {
        if (cells.faceNeighbour[static_cast<std::size_t>(g)] == c) twin = g;
      }
      const int n = cells.faceCornerCount(f);
      bool same = twin >= 0 && cells.faceCornerCount(twin) == n;
      if (same) {
        const std::int32_t* a0 = &cells.corners[static_cast<std::size_t>(cells.faceCornerBegin[static_cast<std::size_t>(f)])];
        const std::int32_t* b0 = &cells.corners[static_cast<std::size_t>(cells.faceCornerBegin[static_cast<std::size_t>(twin)])];
        const std::int32_t* start = std::find(b0, b0 + n, a0[0]);
        same = start != b0 + n;
        const int s = static_cast<int>(start - b0);
        for (int k = 0; same && k < n; ++k) same = b0[(s - k + n) % n] == a0[k];
      }
      if (!same) {
        throw SpecimenError("3D specimen: cells " + std::to_string(c) + " and " + std::to_string(j) +
                            " disagree on their shared face: nearly co-spherical points, which voro++ resolves differently in each cell "
                            "(specimen.disorder below about 1e-3 gives them; a larger disorder or another seed does not)");
      }
      cells.faceTwin[static_cast<std::size_t>(f)] = twin;
      cells.faceTwin[static_cast<std::size_t>(twin)] = f;
    }
  }
  return cells;
}

void facePlane(const CellComplex& cells, int face, Vec3* normal, double* offset) {
  const int n = cells.faceCornerCount(face);
  const Vec3 o = cells.corner(face, 0);
  Vec3 s;
  Vec3 sum = o;
  for (int k = 1; k < n; ++k) sum += cells.corner(face, k);
  for (int k = 1; k + 1 < n; ++k) s += cross(cells.corner(face, k) - o, cells.corner(face, k + 1) - o);
  *normal = normalized(s);
  *offset = dot(*normal, (1.0 / n) * sum);
}

void cellPolyhedron(const CellComplex& cells, int cell, ConvexPolyhedron* out) {
  out->clear();
  const int f0 = cells.cellFaceBegin[static_cast<std::size_t>(cell)];
  const int f1 = cells.cellFaceBegin[static_cast<std::size_t>(cell) + 1];
  if (f1 - f0 > kMaxPolyhedronFaces) {
    throw SpecimenError("3D specimen: cell " + std::to_string(cell) + " has " + std::to_string(f1 - f0) +
                        " faces, more than the " + std::to_string(kMaxPolyhedronFaces) + " a particle holds");
  }
  // Global vertex -> local, by a linear search of the few vertices seen so far.
  int globalOf[ConvexPolyhedron::kMaxVertices];
  for (int f = f0; f < f1; ++f) {
    Vec3 normal;
    double offset = 0.0;
    const int twin = cells.faceTwin[static_cast<std::size_t>(f)];
    if (twin >= 0 && cells.faceNeighbour[static_cast<std::size_t>(f)] < cell) {
      facePlane(cells, twin, &normal, &offset);
      normal = -normal;
      offset = -offset;
    } else {
      facePlane(cells, f, &normal, &offset);
    }
    out->beginFace(normal, offset, static_cast<std::uint16_t>(f - f0));
    for (int k = 0; k < cells.faceCornerCount(f); ++k) {
      const int g = cells.corners[static_cast<std::size_t>(cells.faceCornerBegin[static_cast<std::size_t>(f)] + k)];
      int local = -1;
      for (int v = 0; v < out->vertexCount; ++v) {
        if (globalOf[v] == g) {
          local = v;
          break;
        }
      }
      if (local < 0) {
        if (out->vertexCount >= ConvexPolyhedron::kMaxVertices) {
          throw SpecimenError("3D specimen: cell " + std::to_string(cell) + " has more vertices than a particle holds");
        }
        globalOf[out->vertexCount] = g;
        local = out->addVertex(cells.vertices[static_cast<std::size_t>(g)]);
      }
      out->addCorner(local);
    }
  }
  updateBoundingSphere(out);
}

}  // namespace polycrack

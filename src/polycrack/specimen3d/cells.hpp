#pragma once
// The cells of a 3D specimen: the Voronoi tessellation of the lattice points, cut to the
// outline, as one welded cell complex (docs/model.md section 11). Welded: a face that two cells
// share is one list of the same vertices (the same coordinates, bit for bit), run in opposite
// directions, so that the two normals are opposite. Stored flat (compressed rows), index-stable:
// cell c's faces are cellFaceBegin[c] .. cellFaceBegin[c + 1], face f's loop is
// corners[faceCornerBegin[f] .. faceCornerBegin[f + 1]).
#include <cstdint>
#include <vector>

#include "polycrack/core/vec3.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/specimen3d/outline.hpp"

namespace polycrack {

struct CellComplex {
  std::vector<Vec3> vertices;                 // [m], each Voronoi vertex once
  std::vector<std::int32_t> cellFaceBegin;    // cellCount + 1
  std::vector<std::int32_t> faceCornerBegin;  // faceCount + 1
  // The cell on the other side of the face (>= 0), or -1 - k on outline face k (outline.hpp).
  std::vector<std::int32_t> faceNeighbour;
  // The same face as stored in the neighbouring cell (its loop reversed), -1 on the outline.
  std::vector<std::int32_t> faceTwin;
  std::vector<std::int32_t> corners;          // vertex indices, each loop counter-clockwise seen from outside

  int cellCount() const { return static_cast<int>(cellFaceBegin.size()) - 1; }
  int faceCount() const { return static_cast<int>(faceNeighbour.size()); }
  int faceCornerCount(int face) const { return faceCornerBegin[face + 1] - faceCornerBegin[face]; }
  Vec3 corner(int face, int k) const { return vertices[static_cast<std::size_t>(corners[faceCornerBegin[face] + k])]; }
};

// The Voronoi cells of `generators` (inside `outline`, at least one) cut to the outline, by
// voro++ (Rycroft 2009, "VORO++: a three-dimensional Voronoi cell library in C++", Chaos 19),
// in lattice units (coordinates / cellSize, so that voro++'s absolute tolerance of 1e-11 is
// relative to a cell). Each cell is voro++'s, cut by the box walls and by those facets of the
// outline that can reach it (a facet farther from the generator than the cell's farthest vertex
// cannot cut it). Welding: a vertex of cell i that lies on a face shared with a cell j < i takes
// the index of the vertex of j within 1e-9 a (voro++ computes each cell on its own, so the two
// copies differ by round-off, ~1e-14 a); a vertex within 1e-9 a of a box wall is put on it.
// Serial (voro++'s container computes one cell at a time), cells in generator order.
// Throws SpecimenError (specimen/generator.hpp) when two cells disagree on a shared face: five or
// more nearly co-spherical points, whose degenerate vertex voro++ resolves in each cell on its own
// (a lattice close to regular: measured on 12^3 cells, disorder 1e-3 and above never, 1e-4 for one
// seed of three, 3e-5 and below always).
CellComplex buildCellComplex(const std::vector<Vec3>& generators, const Outline3D& outline, double cellSize);

// Cell c as a polyhedron (world coordinates): its vertices, its faces in order (label = the
// face's position in the cell), each face's plane from its loop's area vector; the two sides of a
// shared face get exactly opposite planes (computed once, from the cell of the lower index).
// Throws SpecimenError when the cell exceeds the polyhedron's capacity (kMaxPolyhedronFaces).
void cellPolyhedron(const CellComplex& cells, int cell, ConvexPolyhedron* out);

// The plane (unit normal, offset) of a face from its loop: n = S / |S| with S the area vector
// (1/2) sum (x_k - x_0) x (x_k+1 - x_0), offset = n . (vertex mean of the loop).
void facePlane(const CellComplex& cells, int face, Vec3* normal, double* offset);

}  // namespace polycrack

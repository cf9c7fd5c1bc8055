#pragma once
// Convex polyhedron value type with fixed capacity (no heap), and its closed-form properties:
// the 3D counterpart of geometry/convex_polygon.hpp (docs/model.md section 11).
//
// Flat representation, fit for the step's hot path: a vertex array, a face array and one array of
// corners (vertex indices) that holds every face's vertex loop in turn. A face stores its outward
// unit normal n and plane offset d (the face lies in n . x = d, the solid in n . x <= d), the range
// of its loop in the corner array, and a label (where the face came from: the index of a Voronoi
// neighbour, or the polyhedron and face a clip took it from). Each loop runs counter-clockwise
// seen from outside (right-handed about n). A particle's reference shape stores its vertices
// relative to its centroid; a placed (world) polyhedron uses the same type.
#include <array>
#include <cstdint>

#include "polycrack/core/assert.hpp"
#include "polycrack/core/vec3.hpp"

namespace polycrack {

// A Poisson-Voronoi cell has 15.5 faces and 27 vertices on average, and in samples of 10^6
// cells up to about 35 faces (the random lattice at full disorder stays below); a cell cut by the
// specimen outline gains a few. Capacity 50 faces leaves a margin of about 40 %. Every vertex of
// a convex polyhedron has at least three edges, so 2E >= 3V, and with Euler's E = V + F - 2
// V <= 2F - 4: the vertex capacity follows from the face capacity, and the corner (half-edge)
// capacity is 2E = 2 (V + F - 2).
inline constexpr int kMaxPolyhedronFaces = 50;
// The overlap of two polyhedra has at most the faces of both.
inline constexpr int kMaxOverlapFaces = 2 * kMaxPolyhedronFaces;

struct PolyhedronFace {
  Vec3 normal;                     // outward unit normal
  double offset = 0.0;             // plane n . x = offset [m]
  std::uint16_t firstCorner = 0;   // the loop is corners[firstCorner .. firstCorner + cornerCount)
  std::uint16_t cornerCount = 0;   // >= 3
  std::uint16_t label = 0;         // origin of the face (see above); kept through clips
};

namespace detail {
// Checked in every build type (not a POLYCRACK_ASSERT): a buffer must never overflow.
inline void checkPolyhedronCapacity(bool fits, const char* what) {
  if (!fits) assertFailed("count < capacity", __FILE__, __LINE__, what);
}
}  // namespace detail

template <int MaxFaces>
struct PolyhedronBuffer {
  static constexpr int kMaxFaces = MaxFaces;
  static constexpr int kMaxVertices = 2 * MaxFaces - 4;
  static constexpr int kMaxCorners = 2 * (kMaxVertices + MaxFaces - 2);

  std::array<Vec3, kMaxVertices> vertices;
  std::array<PolyhedronFace, MaxFaces> faces;
  std::array<std::uint16_t, kMaxCorners> corners;
  int vertexCount = 0;
  int faceCount = 0;
  int cornerCount = 0;
  // Bounding sphere: every vertex lies within boundingRadius of centre [m]. Set by
  // updateBoundingSphere (centre = the vertex mean) or by whoever places a shape.
  Vec3 centre;
  double boundingRadius = 0.0;

  void clear() { vertexCount = faceCount = cornerCount = 0; }
  int addVertex(Vec3 v) {
    detail::checkPolyhedronCapacity(vertexCount < kMaxVertices, "polyhedron vertex capacity exceeded");
    vertices[static_cast<std::size_t>(vertexCount)] = v;
    return vertexCount++;
  }
  // Opens a face of the given plane; its loop follows through addCorner.
  void beginFace(Vec3 normal, double offset, std::uint16_t label) {
    detail::checkPolyhedronCapacity(faceCount < MaxFaces, "polyhedron face capacity exceeded");
    PolyhedronFace& f = faces[static_cast<std::size_t>(faceCount++)];
    f.normal = normal;
    f.offset = offset;
    f.firstCorner = static_cast<std::uint16_t>(cornerCount);
    f.cornerCount = 0;
    f.label = label;
  }
  void addCorner(int vertex) {
    detail::checkPolyhedronCapacity(cornerCount < kMaxCorners, "polyhedron corner capacity exceeded");
    corners[static_cast<std::size_t>(cornerCount++)] = static_cast<std::uint16_t>(vertex);
    ++faces[static_cast<std::size_t>(faceCount - 1)].cornerCount;
  }
  // Drops the face opened last (a loop that came out with fewer than three corners).
  void dropLastFace() {
    cornerCount -= faces[static_cast<std::size_t>(faceCount - 1)].cornerCount;
    --faceCount;
  }
};

using ConvexPolyhedron = PolyhedronBuffer<kMaxPolyhedronFaces>;
using OverlapPolyhedron = PolyhedronBuffer<kMaxOverlapFaces>;

// Read-only view of a polyhedron wherever it is stored; the kernels take views.
struct PolyhedronView {
  const Vec3* vertices = nullptr;
  const PolyhedronFace* faces = nullptr;
  const std::uint16_t* corners = nullptr;
  int vertexCount = 0;
  int faceCount = 0;
  Vec3 centre;
  double boundingRadius = 0.0;

  constexpr PolyhedronView() = default;
  template <int F>
  constexpr PolyhedronView(const PolyhedronBuffer<F>& p)  // NOLINT: implicit by design
      : vertices(p.vertices.data()), faces(p.faces.data()), corners(p.corners.data()),
        vertexCount(p.vertexCount), faceCount(p.faceCount), centre(p.centre), boundingRadius(p.boundingRadius) {}
  Vec3 corner(const PolyhedronFace& f, int k) const { return vertices[corners[f.firstCorner + k]]; }
};

// Volume, centroid and inertia tensor of a uniform solid of unit density.
struct PolyhedronMassProperties {
  double volume = 0.0;        // [m^3]
  Vec3 centroid;              // [m]
  // Inertia tensor about the centroid per unit density, integral of (|r|^2 E - r r^T) dV with
  // r = x - centroid [m^5]; times the density [kg/m^3] it is the inertia tensor [kg m^2].
  SymmetricMatrix3 inertia;
};

// Exact mass properties by the divergence theorem (Mirtich 1996, "Fast and accurate computation
// of polyhedral mass properties", J. Graphics Tools 1(2); Eberly 2002, "Polyhedral Mass
// Properties (Revisited)"): the solid is the signed sum of the tetrahedra (r, f_0, f_k, f_k+1)
// over a fan triangulation of every face (f_0 its first corner), r a reference point (the vertex
// mean, so that the terms are of the polyhedron's size). With a, b, c the corners less r and
// D = a . (b x c) = 6 V_t, each tetrahedron adds (Tonon 2004, "Explicit exact formulas for the
// 3-D tetrahedron inertia tensor in terms of its vertex coordinates", J. Math. Stat. 1(1)):
//   volume        D / 6
//   first moment  D / 24 (a + b + c)
//   second moment D / 120 (a a^T + b b^T + c c^T + (a + b + c)(a + b + c)^T)
// The second moment C about r is carried to the centroid (C_c = C - V g g^T, g = centroid - r)
// and I = tr(C_c) E - C_c.
PolyhedronMassProperties massProperties(PolyhedronView p);
// Volume [m^3] and centroid (same sums, first moments only).
double volumeAndCentroid(PolyhedronView p, Vec3* centroidOut);
// Area vector of a face, (1/2) sum (f_k - f_0) x (f_k+1 - f_0) = area times the outward normal
// for a planar loop [m^2].
Vec3 faceAreaVector(PolyhedronView p, int face);
// The vertex farthest along `direction` (the support point h(u) = max v . u; the first of ties).
Vec3 supportPoint(PolyhedronView p, Vec3 direction);
// Axis-aligned extents: the smallest box [lo, hi] that holds every vertex [m].
void extents(PolyhedronView p, Vec3* lo, Vec3* hi);
// Largest distance from the point c to a vertex [m].
double boundingRadius(PolyhedronView p, Vec3 c);
template <int F>
void updateBoundingSphere(PolyhedronBuffer<F>* p) {
  Vec3 sum;
  for (int i = 0; i < p->vertexCount; ++i) sum += p->vertices[static_cast<std::size_t>(i)];
  p->centre = (1.0 / p->vertexCount) * sum;
  p->boundingRadius = boundingRadius(*p, p->centre);
}

// The polyhedron moved by `shift` [m]: vertices and the bounding sphere's centre x + s, the
// planes n . x = d + n . s (normals, loops and bounding radius unchanged).
template <int F>
PolyhedronBuffer<F> translated(const PolyhedronBuffer<F>& p, Vec3 shift) {
  PolyhedronBuffer<F> out = p;
  for (int i = 0; i < p.vertexCount; ++i) out.vertices[static_cast<std::size_t>(i)] += shift;
  for (int f = 0; f < p.faceCount; ++f) {
    PolyhedronFace& face = out.faces[static_cast<std::size_t>(f)];
    face.offset += dot(face.normal, shift);
  }
  out.centre += shift;
  return out;
}

// Checks the representation (costly; for tests and debug validation): every loop has >= 3
// corners and lies in its plane within `tolerance` [m], every normal is a unit vector, every
// vertex lies inside every face plane within `tolerance`, and every directed edge (u, v) of a
// loop is matched by exactly one (v, u) of another loop (closed, consistently oriented).
bool isValidConvexPolyhedron(PolyhedronView p, double tolerance);

// The box [lo, hi] (lo < hi componentwise); face labels 0..5 for -x, +x, -y, +y, -z, +z.
ConvexPolyhedron makeBox(Vec3 lo, Vec3 hi);

// Reference shape of a particle: the polyhedron relative to its centroid and its closed-form data.
struct PolyhedronShape {
  ConvexPolyhedron local;    // vertices relative to the centroid; centre = 0 [m]
  double volume = 0.0;       // [m^3]
  SymmetricMatrix3 inertia;  // per unit density about the centroid [m^5]
  double boundingRadius = 0.0;  // max |vertex| [m]
};

// Builds the shape of a convex polyhedron given in world coordinates; returns its centroid
// through `centroidOut`.
PolyhedronShape makePolyhedronShape(const ConvexPolyhedron& world, Vec3* centroidOut);
// World polyhedron of a shape placed at `position` and rotated by `rotation`: vertices
// x + R v, normals R n, offsets d + (R n) . x, bounding sphere about x.
void placeShape(const PolyhedronShape& shape, Vec3 position, const Matrix3& rotation, ConvexPolyhedron* out);

}  // namespace polycrack

#pragma once
// Contact detection for rigid polyhedra on plain arrays (docs/model.md section 12, "Detection in
// 3D"), the 3D counterpart of contact/neighbour_list: a Verlet list with a skin, built by linked
// cells over the bounding spheres,
//   candidates: i < j with |x_i - x_j| < R_i + R_j + skin,
// valid while no centroid has moved more than skin / 2 since the build (two particles then approach
// by at most the skin; R is the bounding radius about the centroid, so rotation does not matter).
// The pairs are sorted by (first, second), so the slot order, and with it the order of a gather
// by particle, is the same whatever superset of the touching pairs the list holds: the sums do
// not depend on when the list was built, nor on the thread count of a sweep over it. Each pair
// keeps its narrow phase's memory (contact3d/narrow_phase3d) across builds. A build allocates
// only while its arrays grow; the check allocates nothing.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "polycrack/contact3d/narrow_phase3d.hpp"
#include "polycrack/core/vec3.hpp"

namespace polycrack {

struct NeighbourPair3D {
  std::uint32_t first = 0;   // i
  std::uint32_t second = 0;  // j > i
  friend constexpr bool operator==(NeighbourPair3D, NeighbourPair3D) = default;
};

struct NeighbourList3D {
  double skin = 0.0;                    // [m]
  std::vector<Vec3> referencePosition;  // centroids at the last build [m]
  bool valid = false;                   // false: build before the next use
  std::int64_t builds = 0;              // builds so far (statistics)
  std::vector<NeighbourPair3D> pairs;   // sorted by (first, second)
  std::vector<PairMemory3D> memory;     // per pair, aligned with `pairs`
  // Incidence for a gather by particle: particle i is the first of the pairs [firstStart[i],
  // firstStart[i + 1]) and the second of the pairs asSecond[secondStart[i] .. secondStart[i + 1]),
  // both in increasing pair order.
  std::vector<std::uint32_t> firstStart, secondStart, asSecond;
  // scratch of a build (kept, reused)
  std::vector<std::uint32_t> cellStart, cellParticle, cellOf;
  std::vector<NeighbourPair3D> previousPairs;
  std::vector<PairMemory3D> previousMemory;
};

// True when the list must be rebuilt: never built, another particle count, or some centroid has
// moved more than skin / 2 since the build.
bool neighbourList3DIsStale(const NeighbourList3D& list, const Vec3* position, std::size_t count);

// Builds the list of `count` particles (centroids, bounding radii about them [m]) with the given
// skin [m] > 0: linked cells of side at least 2 R_max + skin over the centroids' bounding box (so
// that every candidate lies in a cell's own or one of its 26 neighbours; the side grows where
// that would make more than 8 cells a particle), each particle against the particles after it in
// those cells, the pairs of each first particle sorted by second; the memory of a pair in the old
// list is carried over, a new pair starts with none.
void buildNeighbourList3D(const Vec3* position, const double* boundingRadius, std::size_t count, double skin,
                          NeighbourList3D* list);

}  // namespace polycrack

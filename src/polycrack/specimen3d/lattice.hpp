#pragma once
// The random lattice in three dimensions (docs/model.md section 11): one random point per cubic
// cell of size a, drawn uniformly in the centred sub-cube of side xi a, the 3D counterpart of
// specimen/random_lattice.hpp (Moukarzel & Herrmann 1992).
#include <cstdint>
#include <vector>

#include "polycrack/core/vec3.hpp"

namespace polycrack {

struct RandomLattice3D {
  Vec3 origin;              // lower corner of cell (0, 0, 0) [m]
  double cellSize = 0.0;    // a [m]
  double disorder = 1.0;    // xi [-] in (0, 1]
  int columns = 0;          // cells along x
  int rows = 0;             // along y
  int layers = 0;           // along z
  std::vector<Vec3> points; // one per cell, index (layer * rows + row) * columns + column [m]

  std::int64_t cellCount() const { return static_cast<std::int64_t>(columns) * rows * layers; }
};

// The lattice over the box [boxMin, boxMax]: latticeCellsAlong (specimen/random_lattice.hpp) cells
// per axis, starting at boxMin; where an extent is not a multiple of a the last cells overhang the
// box and the caller leaves out the points outside the specimen (uniform density, as in 2D).
// Draw order (part of the reproducible output): layers (z) bottom to top, rows (y), columns (x),
// per cell x, y, z, each u = Rng::uniform01() of one Rng(seed):
//   point = origin + a (column + 1/2 + xi (u_x - 1/2), row + ..., layer + ...).
RandomLattice3D makeRandomLattice3D(Vec3 boxMin, Vec3 boxMax, double cellSize, double disorder, std::uint64_t seed);

}  // namespace polycrack

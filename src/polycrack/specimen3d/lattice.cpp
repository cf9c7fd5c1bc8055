#include "polycrack/specimen3d/lattice.hpp"

#include "polycrack/core/assert.hpp"
#include "polycrack/core/rng.hpp"
#include "polycrack/specimen/random_lattice.hpp"

namespace polycrack {

RandomLattice3D makeRandomLattice3D(Vec3 boxMin, Vec3 boxMax, double cellSize, double disorder, std::uint64_t seed) {
  POLYCRACK_ASSERT(cellSize > 0.0 && disorder > 0.0 && disorder <= 1.0, "lattice parameters");
  RandomLattice3D lattice;
  lattice.origin = boxMin;
  lattice.cellSize = cellSize;
  lattice.disorder = disorder;
  lattice.columns = latticeCellsAlong(boxMax.x - boxMin.x, cellSize);
  lattice.rows = latticeCellsAlong(boxMax.y - boxMin.y, cellSize);
  lattice.layers = latticeCellsAlong(boxMax.z - boxMin.z, cellSize);
  lattice.points.resize(static_cast<std::size_t>(lattice.cellCount()));
  Rng rng(seed);
  std::size_t index = 0;
  for (int layer = 0; layer < lattice.layers; ++layer) {
    for (int row = 0; row < lattice.rows; ++row) {
      for (int column = 0; column < lattice.columns; ++column) {
        const double ux = rng.uniform01();
        const double uy = rng.uniform01();
        const double uz = rng.uniform01();
        lattice.points[index++] = {boxMin.x + cellSize * (column + 0.5 + disorder * (ux - 0.5)),
                                   boxMin.y + cellSize * (row + 0.5 + disorder * (uy - 0.5)),
                                   boxMin.z + cellSize * (layer + 0.5 + disorder * (uz - 0.5))};
      }
    }
  }
  return lattice;
}

}  // namespace polycrack

#pragma once
// A generated 3D specimen (docs/model.md section 11): the lattice points, their cells cut to the
// outline (one welded cell complex), each cell's mass properties, and the bonds on shared faces.
// Flat arrays by cell index (the generator's order), index-stable.
#include <cstdint>
#include <vector>

#include "polycrack/core/vec3.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/specimen3d/bond_topology.hpp"
#include "polycrack/specimen3d/cells.hpp"
#include "polycrack/specimen3d/outline.hpp"

namespace polycrack {

struct Specimen3D {
  Outline3D outline;
  double particleSize = 0.0;          // a [m]
  std::vector<Vec3> generators;       // the lattice point of each cell [m]
  CellComplex cells;
  std::vector<double> volume;         // [m^3]
  std::vector<Vec3> centroid;         // [m]
  std::vector<SymmetricMatrix3> inertia;  // per unit density about the centroid [m^5]
  FaceBonds bonds;

  int cellCount() const { return cells.cellCount(); }
};

// The outline of the parameters (box or cylinder, shape and sizes as the config reader checked).
Outline3D specimenOutline3D(const SpecimenParameters& parameters);

// Generates the specimen of specimen.dimensions = 3: the lattice over the outline's bounding box
// (specimen3d/lattice.hpp; the points strictly inside the outline kept, in draw order), the cells
// (specimen3d/cells.hpp), the mass properties of each (geometry3d massProperties), the bonds; with
// specimen.notch_depth > 0 (the bending prism) the notch cut from the box (specimen3d/notch3d.hpp).
// Bit-reproducible from the seed; serial. Throws SpecimenError (no point inside the outline, a
// cell beyond the polyhedron's capacity, an inconsistent tessellation).
Specimen3D generateSpecimen3D(const SpecimenParameters& parameters);

}  // namespace polycrack

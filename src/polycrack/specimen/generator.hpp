#pragma once
// The specimen generator (docs/model.md sections 2 and 3): VRL points, their Voronoi cells, the
// particle trim to the outline, and the bond sites.
#include <stdexcept>

#include "polycrack/model/parameters.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

// Invalid [specimen] parameters. The message starts with the config key, e.g.
// "specimen.particle_size: 0.2 m is larger than the specimen (0.1 m, ...)".
class SpecimenError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Generates the specimen of `parameters`: deterministic, bit for bit, for a given parameter set
// on every platform (fixed random stream and draw order, no FMA contraction, no parallelism).
// Steps (generator.cpp):
//  1. validate; the outline is discOutline(diameter) for the disc, else parameters.outline, else
//     rectangleOutline(width, height), made CCW;
//  2. VRL points on the lattice over the outline's bounding box (random_lattice.hpp); a point
//     outside the outline is switched off;
//  3. Voronoi cell of every active point, cut to the outline into convex particles (trim.hpp);
//  4. bond sites between particles that share an edge (bond_topology.hpp).
// Particles are ordered by lattice cell, the pieces of a split cell in the order of the outline's
// convex pieces. Throws SpecimenError on invalid parameters.
Specimen generateSpecimen(const SpecimenParameters& parameters);

}  // namespace polycrack

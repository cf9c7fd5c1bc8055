#pragma once
// A 3D specimen of one layer of prisms: each particle of a plane specimen (specimen/) extruded by
// a thickness t along z (docs/model.md section 12, "Prisms: consistency with the plane model").
// The layer is the plane specimen per unit thickness: cell i is plane particle i, bond k is plane
// bond k (the same pair, its face the plane bond's common edge times [0, t]), and the layer's z
// faces carry no bonds (they lie on the outline's faces -z and +z).
#include "polycrack/specimen/specimen.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {

// The prisms of `plane` between z = 0 and z = thickness t [m] (t > 0, finite):
//  - outline: the plane outline's bounding box times [0, t]; the plane outline must be that box
//    (a rectangle, as the rig's tests cut it), else SpecimenError;
//  - cells: each polygon P_i times [0, t], in the plane's particle order, its faces the side
//    faces of its edges in the polygon's order (edge k from vertex k to k + 1; the loop
//    (v_k, 0), (v_k+1, 0), (v_k+1, t), (v_k, t), counter-clockwise seen from outside), then the
//    face z = 0 and the face z = t; a plane vertex shared by several polygons (within
//    specimen_tolerance::kCollinearEdge a) is one vertex of the complex, so a shared side face is
//    one loop, welded as buildCellComplex welds;
//  - a side face's neighbour: the particle across the edge (a bond's common edge on it, or any
//    polygon with an antiparallel edge on its line), else the box face it lies on;
//  - mass properties of each prism (geometry3d massProperties): V = A t, centroid (c_i, t / 2);
//  - bonds: one per plane bond site, in the plane's order, on the face (start, 0), (end, 0),
//    (end, t), (start, t) of the common edge start -> end (geometry/common_edge commonEdge, start
//    before end in P_i's order: the normal runs from i to j), its section by faceSection: area
//    h t, centroid at (edge midpoint, t / 2), second moments t h^3 / 12 about z and h t^3 / 12
//    about the edge.
// generators: the plane's seed points at z = t / 2. Serial, deterministic.
Specimen3D extrudeSpecimen(const Specimen& plane, double thickness);

}  // namespace polycrack

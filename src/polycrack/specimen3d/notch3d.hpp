#pragma once
// The notch of the 3D bending prism (docs/model.md section 12, "The bending test in 3D"): the
// plane beam's rectangular notch, specimen.notch_depth a0 deep and specimen.notch_width w wide
// (a when 0), at mid-span from the bottom face, through the prism's width (z). The 3D outlines
// are convex (specimen3d/outline.hpp: every cell cut by them stays convex), so the notch is not
// part of the outline; it is cut from the cells of the box in two rules:
//   the slot     the cells whose centroid lies in the slot |x - L/2| < w/2, y < a0 are removed
//                (their faces towards the kept cells become free faces, kNotchOutlineFace);
//   the seam     no bond joins two kept cells whose centroids lie on opposite sides of the
//                mid-span plane x = L/2 when the segment between them crosses it below the notch
//                tip (y < a0): a cell's centroid may lie outside a slot one cell wide on either
//                side, and their shared face would bridge it.
// Together: no bond crosses the plane x = L/2 below a0, and every bond of the unnotched box that
// crosses it above a0 (the ligament h - a0) is kept with its face unchanged (the kept cells are
// the box's cells, bit for bit).
#include <vector>

#include "polycrack/core/vec3.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/specimen3d/bond_topology.hpp"
#include "polycrack/specimen3d/cells.hpp"
#include "polycrack/specimen3d/outline.hpp"

namespace polycrack {

// A cell face towards a removed cell of the slot has the neighbour -1 - kNotchOutlineFace: the
// outline face after the box's six (a box has no facets).
inline constexpr int kNotchOutlineFace = kBoxOutlineFaces;

struct Notch3D {
  double midSpan = 0.0;    // x of the mid-span plane, L / 2 [m]
  double halfWidth = 0.0;  // w / 2 [m]
  double tip = 0.0;        // y of the notch tip, a0 above the bottom face [m]
  bool inSlot(Vec3 point) const {
    return point.x > midSpan - halfWidth && point.x < midSpan + halfWidth && point.y < tip;
  }
  // Whether the segment from a to b crosses the plane x = midSpan below the tip (the seam rule).
  bool crossedBelowTip(Vec3 a, Vec3 b) const;
};

// The notch of the box [0, L] x [0, h] x [0, b] of the parameters (specimen.notch_depth > 0).
Notch3D notch3D(const SpecimenParameters& parameters);

// The cell complex without the cells marked in `removed` (one entry per cell), their faces towards
// the kept cells free (neighbour -1 - kNotchOutlineFace, no twin), the kept cells renumbered in
// their order and the vertices no kept cell uses dropped (the rest in their order).
// `newIndex` receives each old cell's new index, -1 for a removed one.
CellComplex removeCells(const CellComplex& cells, const std::vector<std::uint8_t>& removed,
                        std::vector<std::int32_t>* newIndex);

// The bonds without those whose cells' centroids the seam rule separates (Notch3D::crossedBelowTip).
void removeBondsAcrossNotch(const Notch3D& notch, const std::vector<Vec3>& centroid, FaceBonds* bonds);

}  // namespace polycrack

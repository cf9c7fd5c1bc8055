#include "polycrack/specimen3d/specimen.hpp"

#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen3d/lattice.hpp"
#include "polycrack/specimen3d/notch3d.hpp"

namespace polycrack {

Outline3D specimenOutline3D(const SpecimenParameters& p) {
  if (p.shape == SpecimenShape::Cylinder) {
    // the Brazilian test's cylinder lies with its axis along z, loaded across it along y
    return cylinderOutline(p.diameter, p.height, cylinderFacetCount(p.diameter, p.particleSize),
                           p.disc ? CylinderAxis::Z : CylinderAxis::Y);
  }
  return boxOutline(p.width, p.height, p.depth);
}

Specimen3D generateSpecimen3D(const SpecimenParameters& p) {
  Specimen3D s;
  s.outline = specimenOutline3D(p);
  s.particleSize = p.particleSize;
  const RandomLattice3D lattice = makeRandomLattice3D(s.outline.lo, s.outline.hi, p.particleSize, p.disorder, p.seed);
  for (const Vec3& point : lattice.points) {
    if (s.outline.contains(point)) s.generators.push_back(point);
  }
  if (s.generators.empty()) throw SpecimenError("3D specimen: no lattice point inside the outline");
  s.cells = buildCellComplex(s.generators, s.outline, p.particleSize);
  const auto count = static_cast<std::size_t>(s.cells.cellCount());
  s.volume.resize(count);
  s.centroid.resize(count);
  s.inertia.resize(count);
  ConvexPolyhedron cell;
  for (std::size_t c = 0; c < count; ++c) {
    cellPolyhedron(s.cells, static_cast<int>(c), &cell);
    const PolyhedronMassProperties m = massProperties(cell);
    s.volume[c] = m.volume;
    s.centroid[c] = m.centroid;
    s.inertia[c] = m.inertia;
  }
  if (p.notchDepth > 0.0 && p.shape == SpecimenShape::Box) {
    // the bending prism's notch (specimen3d/notch3d.hpp): the slot's cells removed, the seam's bonds not made
    const Notch3D notch = notch3D(p);
    std::vector<std::uint8_t> removed(count, 0);
    for (std::size_t c = 0; c < count; ++c) removed[c] = notch.inSlot(s.centroid[c]) ? 1 : 0;
    std::vector<std::int32_t> newIndex;
    s.cells = removeCells(s.cells, removed, &newIndex);
    std::size_t kept = 0;
    for (std::size_t c = 0; c < count; ++c) {
      if (removed[c] != 0) continue;
      s.generators[kept] = s.generators[c], s.volume[kept] = s.volume[c];
      s.centroid[kept] = s.centroid[c], s.inertia[kept] = s.inertia[c];
      ++kept;
    }
    s.generators.resize(kept), s.volume.resize(kept), s.centroid.resize(kept), s.inertia.resize(kept);
    s.bonds = faceBonds(s.cells, p.particleSize);
    removeBondsAcrossNotch(notch, s.centroid, &s.bonds);
    return s;
  }
  s.bonds = faceBonds(s.cells, p.particleSize);
  return s;
}

}  // namespace polycrack

#include "polycrack/contact3d/narrow_phase3d.hpp"

namespace polycrack {

bool narrowPhase3D(PolyhedronView a, PolyhedronView b, PairMemory3D* memory,
                   PolyhedronOverlapScratch* scratch, PolyhedronOverlap* out, NarrowPhase3DCounts* counts) {
  NarrowPhase3DCounts ignored;
  NarrowPhase3DCounts& n = counts ? *counts : ignored;
  const double reach = a.boundingRadius + b.boundingRadius;
  if (lengthSquared(b.centre - a.centre) >= reach * reach) {
    ++n.spheresApart;
    memory->state = PairMemory3D::kNone;
    return false;
  }
  if (memory->state != PairMemory3D::kOverlap) {
    if (memory->state == PairMemory3D::kPlane && separates(memory->plane, a, b)) {
      ++n.planeKept;
      return false;
    }
    if (findSeparatingPlane(a, b, &memory->plane)) {
      ++n.planeFound;
      memory->state = PairMemory3D::kPlane;
      return false;
    }
  }
  ++n.clipped;
  if (intersectPolyhedra(a, b, scratch, out)) {
    ++n.overlaps;
    memory->state = PairMemory3D::kOverlap;
    return true;
  }
  memory->state = PairMemory3D::kNone;
  return false;
}

}  // namespace polycrack

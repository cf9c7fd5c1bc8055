#include "polycrack/specimen3d/bond_topology.hpp"

#include "polycrack/geometry3d/face_section.hpp"

namespace polycrack {

FaceBonds faceBonds(const CellComplex& cells, double particleSize) {
  FaceBonds bonds;
  const double minimumArea = kBondFaceArea * particleSize * particleSize;
  std::vector<Vec3> loop;
  for (int c = 0; c < cells.cellCount(); ++c) {
    for (int f = cells.cellFaceBegin[static_cast<std::size_t>(c)]; f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      const int j = cells.faceNeighbour[static_cast<std::size_t>(f)];
      if (j <= c) continue;  // the outline, or the pair seen from its lower cell already
      const int n = cells.faceCornerCount(f);
      loop.resize(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) loop[static_cast<std::size_t>(k)] = cells.corner(f, k);
      const FaceSection s = faceSection(loop.data(), n);
      if (!(s.area > minimumArea)) continue;
      bonds.cellA.push_back(c);
      bonds.cellB.push_back(j);
      bonds.faceA.push_back(f);
      bonds.area.push_back(s.area);
      bonds.centroid.push_back(s.centroid);
      bonds.normal.push_back(s.normal);
      bonds.secondMomentMajor.push_back(s.secondMomentMajor);
      bonds.secondMomentMinor.push_back(s.secondMomentMinor);
      bonds.majorAxis.push_back(s.majorAxis);
      bonds.minorAxis.push_back(s.minorAxis);
    }
  }
  return bonds;
}

}  // namespace polycrack

#include "polycrack/specimen3d/notch3d.hpp"

#include "polycrack/specimen/outline.hpp"

namespace polycrack {

bool Notch3D::crossedBelowTip(Vec3 a, Vec3 b) const {
  const double da = a.x - midSpan, db = b.x - midSpan;
  if (!((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))) return false;
  // the height where the segment a + t (b - a) meets x = midSpan: t = da / (da - db)
  const double y = a.y + (b.y - a.y) * (da / (da - db));
  return y < tip;
}

Notch3D notch3D(const SpecimenParameters& p) { return {0.5 * p.width, 0.5 * notchWidth(p), p.notchDepth}; }

CellComplex removeCells(const CellComplex& cells, const std::vector<std::uint8_t>& removed,
                        std::vector<std::int32_t>* newIndex) {
  const int count = cells.cellCount();
  newIndex->assign(static_cast<std::size_t>(count), -1);
  std::int32_t kept = 0;
  for (int c = 0; c < count; ++c) {
    if (removed[static_cast<std::size_t>(c)] == 0) (*newIndex)[static_cast<std::size_t>(c)] = kept++;
  }
  // the vertices of the kept cells, in their order
  std::vector<std::int32_t> vertexIndex(cells.vertices.size(), -1);
  for (int c = 0; c < count; ++c) {
    if (removed[static_cast<std::size_t>(c)] != 0) continue;
    for (int f = cells.cellFaceBegin[static_cast<std::size_t>(c)];
         f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      for (int k = cells.faceCornerBegin[static_cast<std::size_t>(f)];
           k < cells.faceCornerBegin[static_cast<std::size_t>(f) + 1]; ++k) {
        vertexIndex[static_cast<std::size_t>(cells.corners[static_cast<std::size_t>(k)])] = 0;
      }
    }
  }
  CellComplex out;
  for (std::size_t v = 0; v < cells.vertices.size(); ++v) {
    if (vertexIndex[v] < 0) continue;
    vertexIndex[v] = static_cast<std::int32_t>(out.vertices.size());
    out.vertices.push_back(cells.vertices[v]);
  }
  // the faces of the kept cells, their neighbours renumbered; the twins after every face has its index
  std::vector<std::int32_t> faceIndex(static_cast<std::size_t>(cells.faceCount()), -1);
  out.cellFaceBegin.push_back(0);
  out.faceCornerBegin.push_back(0);
  for (int c = 0; c < count; ++c) {
    if (removed[static_cast<std::size_t>(c)] != 0) continue;
    for (int f = cells.cellFaceBegin[static_cast<std::size_t>(c)];
         f < cells.cellFaceBegin[static_cast<std::size_t>(c) + 1]; ++f) {
      const std::int32_t j = cells.faceNeighbour[static_cast<std::size_t>(f)];
      faceIndex[static_cast<std::size_t>(f)] = static_cast<std::int32_t>(out.faceNeighbour.size());
      out.faceNeighbour.push_back(j < 0 ? j
                                        : ((*newIndex)[static_cast<std::size_t>(j)] >= 0
                                               ? (*newIndex)[static_cast<std::size_t>(j)]
                                               : -1 - kNotchOutlineFace));
      for (int k = cells.faceCornerBegin[static_cast<std::size_t>(f)];
           k < cells.faceCornerBegin[static_cast<std::size_t>(f) + 1]; ++k) {
        out.corners.push_back(
            vertexIndex[static_cast<std::size_t>(cells.corners[static_cast<std::size_t>(k)])]);
      }
      out.faceCornerBegin.push_back(static_cast<std::int32_t>(out.corners.size()));
    }
    out.cellFaceBegin.push_back(static_cast<std::int32_t>(out.faceNeighbour.size()));
  }
  out.faceTwin.assign(out.faceNeighbour.size(), -1);
  for (int f = 0; f < cells.faceCount(); ++f) {
    const std::int32_t g = faceIndex[static_cast<std::size_t>(f)];
    if (g < 0 || out.faceNeighbour[static_cast<std::size_t>(g)] < 0) continue;
    out.faceTwin[static_cast<std::size_t>(g)] =
        faceIndex[static_cast<std::size_t>(cells.faceTwin[static_cast<std::size_t>(f)])];
  }
  return out;
}

void removeBondsAcrossNotch(const Notch3D& notch, const std::vector<Vec3>& centroid, FaceBonds* bonds) {
  FaceBonds& b = *bonds;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const Vec3 first = centroid[static_cast<std::size_t>(b.cellA[k])],
               second = centroid[static_cast<std::size_t>(b.cellB[k])];
    if (notch.crossedBelowTip(first, second)) continue;
    b.cellA[kept] = b.cellA[k], b.cellB[kept] = b.cellB[k], b.faceA[kept] = b.faceA[k];
    b.area[kept] = b.area[k], b.centroid[kept] = b.centroid[k], b.normal[kept] = b.normal[k];
    b.secondMomentMajor[kept] = b.secondMomentMajor[k], b.secondMomentMinor[kept] = b.secondMomentMinor[k];
    b.majorAxis[kept] = b.majorAxis[k], b.minorAxis[kept] = b.minorAxis[k];
    ++kept;
  }
  for (auto* column : {&b.cellA, &b.cellB, &b.faceA}) column->resize(kept);
  for (auto* column : {&b.area, &b.secondMomentMajor, &b.secondMomentMinor}) column->resize(kept);
  for (auto* column : {&b.centroid, &b.normal, &b.majorAxis, &b.minorAxis}) column->resize(kept);
}

}  // namespace polycrack

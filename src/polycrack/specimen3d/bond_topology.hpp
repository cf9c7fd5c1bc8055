#pragma once
// The bonds of a 3D specimen: one per face shared by two cells (docs/model.md section 11), with
// the face's section (geometry3d/face_section.hpp), the data a 3D beam needs. Structure of
// arrays, index-stable: bond b joins cellA[b] < cellB[b]; bonds are in the order of cellA, then
// of cellA's faces.
#include <cstdint>
#include <vector>

#include "polycrack/core/vec3.hpp"
#include "polycrack/specimen3d/cells.hpp"

namespace polycrack {

struct FaceBonds {
  std::vector<std::int32_t> cellA;
  std::vector<std::int32_t> cellB;
  std::vector<std::int32_t> faceA;  // the face in cellA's list (CellComplex); its twin is cellB's
  std::vector<double> area;         // A [m^2]
  std::vector<Vec3> centroid;       // [m]
  std::vector<Vec3> normal;         // unit, from cellA to cellB (cellA's outward normal)
  std::vector<double> secondMomentMajor;  // [m^4], about majorAxis
  std::vector<double> secondMomentMinor;  // [m^4], about minorAxis; major + minor = the polar moment
  std::vector<Vec3> majorAxis;      // unit, in the face; (minorAxis, majorAxis, normal) right-handed
  std::vector<Vec3> minorAxis;

  std::size_t size() const { return cellA.size(); }
};

// A shared face is a bond when its area exceeds this * a^2 (the 3D counterpart of
// specimen_tolerance::kBondEdge: a face of side ~1e-6 a would carry a bond 1e-12 as stiff).
inline constexpr double kBondFaceArea = 1e-12;

// The bonds of every shared face of area > kBondFaceArea a^2, each from cellA's copy of the face.
FaceBonds faceBonds(const CellComplex& cells, double particleSize);

}  // namespace polycrack

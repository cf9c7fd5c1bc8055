#include "polycrack/force3d/bond_surface3d.hpp"

#include <algorithm>
#include <cmath>

#include "polycrack/core/assert.hpp"

namespace polycrack {

BondFaceExtent3D bondFaceExtent3D(const BondSection3D& section, Vec3 centroid, const Vec3* corners, std::size_t count) {
  POLYCRACK_ASSERT(count >= 3, "a face has three corners or more");
  BondFaceExtent3D e;
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 p = corners[k] - centroid;
    e.alongY = std::max(e.alongY, std::abs(dot(p, section.axisY)));
    e.alongZ = std::max(e.alongZ, std::abs(dot(p, section.axisZ)));
    e.radius = std::max(e.radius, length(p));
  }
  return e;
}

BondSurface3D makeBondSurface3D(const BondFailureConstants& constants, double modulus, double restLength,
                                const BondSection3D& section, const BondFaceExtent3D& extent, double strengthFactor) {
  POLYCRACK_ASSERT(section.area > 0.0 && section.momentY > 0.0 && section.momentZ > 0.0,
                   "a bond's face has an area and second moments");
  BondSurface3D s;
  s.softening = bondSoftening(constants, modulus, restLength, strengthFactor);
  const double shearModulus = constants.stiffnessRatio * modulus;  // alpha E [Pa]
  s.shearPerForce = 1.0 / (shearModulus * section.area);
  s.shearPerTorque = extent.radius / (shearModulus * section.polarMoment);
  s.bendingPerMomentY = extent.alongZ / (modulus * section.momentY);
  s.bendingPerMomentZ = extent.alongY / (modulus * section.momentZ);
  return s;
}

}  // namespace polycrack

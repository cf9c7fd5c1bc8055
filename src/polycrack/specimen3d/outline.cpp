#include "polycrack/specimen3d/outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace polycrack {

bool Outline3D::contains(Vec3 p) const {
  if (!(p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y && p.z > lo.z && p.z < hi.z)) return false;
  for (const OutlinePlane& f : facets) {
    if (!(dot(f.normal, p) < f.offset)) return false;
  }
  return true;
}

double Outline3D::volume() const {
  const Vec3 e = hi - lo;
  if (shape == Outline3DShape::Box) return e.x * e.y * e.z;
  const double r = 0.5 * e.x;
  const double n = static_cast<double>(facets.size());
  return 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n) * (axis == CylinderAxis::Y ? e.y : e.z);
}

Outline3D boxOutline(double width, double height, double depth) {
  Outline3D o;
  o.shape = Outline3DShape::Box;
  o.hi = {width, height, depth};
  return o;
}

Outline3D cylinderOutline(double diameter, double height, int facetCount, CylinderAxis axis) {
  Outline3D o;
  o.shape = Outline3DShape::Cylinder;
  o.axis = axis;
  const bool alongY = axis == CylinderAxis::Y;
  o.hi = alongY ? Vec3{diameter, height, diameter} : Vec3{diameter, diameter, height};
  const double r = 0.5 * diameter;
  const Vec3 centre = alongY ? Vec3{r, 0.0, r} : Vec3{r, r, 0.0};
  const double apothem = r * std::cos(std::numbers::pi / facetCount);
  for (int k = 0; k < facetCount; ++k) {
    const double angle = 2.0 * std::numbers::pi * (k + 0.5) / facetCount;
    const Vec3 n = alongY ? Vec3{std::cos(angle), 0.0, std::sin(angle)} : Vec3{std::cos(angle), std::sin(angle), 0.0};
    o.facets.push_back({n, dot(n, centre) + apothem});
  }
  return o;
}

int cylinderFacetCount(double diameter, double particleSize) {
  const int n = static_cast<int>(std::ceil(std::numbers::pi * diameter / particleSize / 4.0)) * 4;
  return std::max(64, n);
}

}  // namespace polycrack

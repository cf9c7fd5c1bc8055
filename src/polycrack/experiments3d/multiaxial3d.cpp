#include "polycrack/experiments3d/multiaxial3d.hpp"

#include <algorithm>

#include "polycrack/experiments/biaxial.hpp"
#include "polycrack/experiments3d/compression3d.hpp"

namespace polycrack {

bool multiaxialKind3D(TestKind kind) { return kind == TestKind::Biaxial || kind == TestKind::Triaxial; }

bool confined3D(const SimulationParameters& p) {
  const LoadingParameters& l = p.loading;
  if (!multiaxialKind3D(p.test.kind)) return false;
  const bool ratioZ = p.test.kind == TestKind::Triaxial && l.stressRatioZ > 0.0;
  return l.stressRatio > 0.0 || ratioZ || l.lateralPressure > 0.0;
}

std::vector<RigBody3DSpec> multiaxialPlatens3D(const SimulationParameters& parameters, const Specimen3D& specimen) {
  std::vector<RigBody3DSpec> bodies = compressionPlatens3D(parameters, specimen);
  const LoadingParameters& l = parameters.loading;
  if (l.lateralPressure > 0.0) bodies[kUpperPlaten3D].velocity = {};
  const Vec3 lo = specimen.outline.lo, hi = specimen.outline.hi;
  const Vec3 size = hi - lo;
  const double t = 0.5 * std::min({size.x, size.y, size.z});
  const double modulus = parameters.bonds.stiffness, density = parameters.material.density;
  // One servo platen, the box [boxLo, boxHi] pressing along `axis` (into the specimen) on a face of
  // area `area` across the extent `crossing`, following the upper platen with ratio A / A_y.
  const auto lateral = [&](const char* name, Vec3 boxLo, Vec3 boxHi, Vec3 axis, double area, double crossing,
                           double ratio) {
    RigBody3DSpec body = bodies[kLowerPlaten3D];
    body.name = name;
    body.lo = boxLo;
    body.hi = boxHi;
    body.velocity = {};
    body.control = RigControl3D::Servo;
    body.axis = axis;
    body.servo = confiningServo(modulus * area / crossing, crossing, modulus, density, l.velocity);
    if (l.lateralPressure > 0.0) {
      body.servo.targetForce = l.lateralPressure * area;
    } else {
      body.servo.follow = static_cast<std::int32_t>(kUpperPlaten3D);
      body.servo.followRatio = ratio * area / (size.x * size.z);
    }
    bodies.push_back(body);
  };
  const double areaX = size.y * size.z, areaZ = size.x * size.y;
  lateral("lateral_x_low", {lo.x - t, lo.y, lo.z - t}, {lo.x, hi.y, hi.z + t}, {1.0, 0.0, 0.0}, areaX, size.x,
          l.stressRatio);
  lateral("lateral_x_high", {hi.x, lo.y, lo.z - t}, {hi.x + t, hi.y, hi.z + t}, {-1.0, 0.0, 0.0}, areaX, size.x,
          l.stressRatio);
  if (parameters.test.kind == TestKind::Triaxial) {
    lateral("lateral_z_low", {lo.x, lo.y, lo.z - t}, {hi.x, hi.y, lo.z}, {0.0, 0.0, 1.0}, areaZ, size.z,
            l.stressRatioZ);
    lateral("lateral_z_high", {lo.x, lo.y, hi.z}, {hi.x, hi.y, hi.z + t}, {0.0, 0.0, -1.0}, areaZ, size.z,
            l.stressRatioZ);
  }
  return bodies;
}

}  // namespace polycrack

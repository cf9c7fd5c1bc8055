#include "polycrack/model/system.hpp"

#include <cmath>

namespace polycrack {

std::size_t BondArrays::brokenCount() const {
  std::size_t n = 0;
  for (std::uint8_t b : broken) n += b;
  return n;
}

std::uint32_t addParticle(System& system, const ConvexPolygon& worldPolygon, double density) {
  POLYCRACK_ASSERT(isConvexCounterClockwise(worldPolygon.data(), worldPolygon.count, 1e-9),
                   "particle polygon must be convex and counter-clockwise");
  POLYCRACK_ASSERT(system.thickness > 0.0, "set the System's thickness before adding particles");
  Vec2 c;
  ParticleShape shape = makeParticleShape(worldPolygon, &c);
  const double mass = density * shape.area * system.thickness;          // m = rho A d
  const double inertia = density * system.thickness * shape.polarMoment;  // theta = rho d J_z
  system.position.push_back(c);
  system.velocity.push_back({});
  system.angle.push_back(0.0);
  system.angularVelocity.push_back(0.0);
  system.externalForce.push_back({});
  system.force.push_back({});
  system.torque.push_back(0.0);
  system.worldPolygon.push_back(worldPolygon);
  system.mass.push_back(mass);
  system.inverseMass.push_back(1.0 / mass);
  system.inverseInertia.push_back(1.0 / inertia);
  system.equivalentRadius.push_back(std::sqrt(shape.area / M_PI));
  system.boundingRadius.push_back(shape.boundingRadius);
  system.initialPosition.push_back(c);
  system.shape.push_back(shape);
  system.localPolygon.push_back(shape.local);
  return static_cast<std::uint32_t>(system.position.size() - 1);
}

double kineticEnergy(const System& s) {
  double e = 0.0;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) e += particleKineticEnergy(s, i);
  return e;
}

}  // namespace polycrack

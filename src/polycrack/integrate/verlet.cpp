#include "polycrack/integrate/verlet.hpp"

#include <cstdint>

#include "polycrack/model/system.hpp"
#include "polycrack/core/parallel.hpp"

namespace polycrack {
namespace {

// v += h (F/m + g), omega += h tau/theta for particle i.
inline void kick(System& s, std::size_t i, double h) {
  s.velocity[i] += h * (s.inverseMass[i] * s.force[i] + s.gravity);
  s.angularVelocity[i] += h * s.inverseInertia[i] * s.torque[i];
}

// x += dt v, phi += dt omega for particle i.
inline void move(System& s, std::size_t i, double dt) {
  s.position[i] += dt * s.velocity[i];
  s.angle[i] += dt * s.angularVelocity[i];
}

void moveWalls(System& s) {
  const double dt = s.timeStep;
  for (Body& w : s.bodies) {
    const Vec2 shift = dt * w.velocity;
    for (int v = 0; v < w.polygon.count; ++v) w.polygon[v] += shift;
    w.displacement += shift;
  }
}

}  // namespace

void halfKick(System& s) {
  const double h = 0.5 * s.timeStep;
  const std::int64_t n = s.particleCount();
#pragma omp parallel for schedule(static) if (n >= parallelMinimumItems())
  for (std::int64_t ii = 0; ii < n; ++ii) kick(s, static_cast<std::size_t>(ii), h);
}

void halfKickAndDrift(System& s) {
  const double h = 0.5 * s.timeStep;
  const double dt = s.timeStep;
  const std::int64_t n = s.particleCount();
#pragma omp parallel for schedule(static) if (n >= parallelMinimumItems())
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    kick(s, i, h);
    move(s, i, dt);
  }
  moveWalls(s);
}

}  // namespace polycrack

#pragma once
// Velocity Stoermer-Verlet (Griebel et al. 2004), docs/model.md section 6, for x, y and the angle.
#include <cstddef>

#include "polycrack/model/system.hpp"

namespace polycrack {

// v += h (F/m + g), omega += h tau/theta for particle i [h in s]. Reads its force and torque.
inline void kickParticle(System& s, std::size_t i, double h) {
  s.velocity[i] += h * (s.inverseMass[i] * s.force[i] + s.gravity);
  s.angularVelocity[i] += h * s.inverseInertia[i] * s.torque[i];
}

// x += dt v, phi += dt omega for particle i [dt in s].
inline void driftParticle(System& s, std::size_t i, double dt) {
  s.position[i] += dt * s.velocity[i];
  s.angle[i] += dt * s.angularVelocity[i];
}

// The first half kick v += dt/2 (F/m + g), omega += dt/2 tau/theta, then the drift
// x += dt v, phi += dt omega, in one pass over the particles (a
// particle's drift reads only its own new velocity); the bodies advance with their prescribed
// velocity (moveBodies). Writes velocities and positions. (The second half kick is step()'s sweep:
// sim/particle_sweep.)
void halfKickAndDrift(System& system);
// The bodies' drift: each body's polygon and displacement advance by dt times its velocity.
void moveBodies(System& system);

}  // namespace polycrack

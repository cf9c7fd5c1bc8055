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

// (The step's placement, sim/step, runs kickParticle with h = dt/2 and driftParticle over the
// particles in one pass, then moveBodies; its sweep, sim/particle_sweep, the second half kick.)
// The bodies' drift: each body's polygon and displacement advance by dt times its velocity.
void moveBodies(System& system);

}  // namespace polycrack

#pragma once
// Velocity Stoermer-Verlet (Griebel et al. 2004), MODEL.md section 6, for x, y and the angle.
namespace polycrack {
struct System;

// v += dt/2 (F/m + g), omega += dt/2 tau/theta. Reads force, torque; writes velocities.
void halfKick(System& system);
// x += dt v, phi += dt omega; walls advance with their prescribed velocity. Writes positions.
void drift(System& system);
// halfKick then drift in one pass over the particles (the same operations per particle, so the
// same bits: a particle's drift reads only its own new velocity). One sweep of the particle
// arrays instead of two.
void halfKickAndDrift(System& system);

}  // namespace polycrack

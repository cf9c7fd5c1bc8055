#pragma once
// Velocity Stoermer-Verlet (Griebel et al. 2004), docs/model.md section 6, for x, y and the angle.
namespace polycrack {
struct System;

// v += dt/2 (F/m + g), omega += dt/2 tau/theta. Reads force, torque; writes velocities.
void halfKick(System& system);
// halfKick, then the drift x += dt v, phi += dt omega, in one pass over the particles (a
// particle's drift reads only its own new velocity); the bodies advance with their prescribed
// velocity. Writes velocities and positions.
void halfKickAndDrift(System& system);

}  // namespace polycrack

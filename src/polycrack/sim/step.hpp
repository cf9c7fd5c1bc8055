#pragma once
// The time step: velocity Stoermer-Verlet (docs/model.md section 6) around the force pipeline.
//   halfKick   v += dt/2 * (F/m + g),  omega += dt/2 * tau/theta         (reads forces at t)
//   drift      x += dt v,  phi += dt omega,  bodies move with their velocity
//   forces     world polygons -> broad phase -> narrow phase -> contact law -> bodies
//              -> bonds -> gather -> grip reactions        (positions t+dt, velocities t+dt/2)
//   halfKick   with the forces at t+dt
//   controls   the bodies' velocities for the next drift (fixed, prescribed, servo; grips)
// Velocity-dependent forces (damping, friction) see the half-step velocities. The first half
// kick, the drift, the world polygons, the travel and the list's staleness test run in one pass
// over the particles, and the second half kick of each particle right after its gather in the
// sweep (sim/particle_sweep): fewer passes and fork-joins, the same arithmetic per particle.
namespace polycrack {
struct System;

// Stage "world polygons": reads positions, angles and the flat local vertices, writes the flat
// world vertices x_v = x_i + R(phi_i) l_v (placeShape's arithmetic). Both arrays share one row
// layout: entry i of localPolygon and of worldPolygon have the same vertex count. Also used to
// rebuild them on restoring a checkpoint.
void updateWorldPolygons(System& system);

// Computes every force and torque from the current state (used once before the first step and
// inside step()).
void computeForces(System& system);

// Advances the system by one time step of system.timeStep.
void step(System& system);

}  // namespace polycrack

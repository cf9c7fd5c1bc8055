#pragma once
// The time step: velocity Stoermer-Verlet (MODEL.md section 6) around the force pipeline.
//   halfKick   v += dt/2 * (F/m + g),  omega += dt/2 * tau/theta         (reads forces at t)
//   drift      x += dt v,  phi += dt omega,  walls move with their velocity
//   forces     world polygons -> broad phase -> narrow phase -> contact law -> walls
//              -> bonds -> gather                          (positions t+dt, velocities t+dt/2)
//   halfKick   with the forces at t+dt
// Velocity-dependent forces (damping, friction) see the half-step velocities.
namespace polycrack {
struct System;

// Computes every force and torque from the current state (used once before the first step and
// inside step()).
void computeForces(System& system);

// Advances the system by one time step of system.timeStep.
void step(System& system);

}  // namespace polycrack

#pragma once
// The 3D time step (docs/architecture.md, "The 3D System and its step"; docs/model.md section 12):
//   half kick and drift   integrate/rigid_rotation (Verlet for the centroid, NO_SQUISH for q)
//   bodies                x_b += dt v_b (a prescribed velocity, or a servo's of the last controls)
//   grips                 each gripped particle at its grip: x_i = x_b + its offset, v_i = v_b,
//                         no spin (its zero inverse mass and inertia leave the kicks nothing)
//   forces                computeForces3D:
//     placement           the world polyhedra from the shapes, x and q; the world angular velocity
//     neighbour list      rebuilt when a centroid moved more than skin / 2 (contact3d)
//     pairs               per pair k: narrow phase (contact3d/narrow_phase3d) -> the overlap-volume
//                         law (force3d/contact_law3d) -> slot k
//     bodies              per (body, particle): sphere against the box, narrow phase, bodyContact3D
//                         with its tangential spring -> the (body, particle) slot
//     bonds               per intact bond: evaluateBond3D -> slot; the break rule marks it
//     breaks              in bond order: the bonds marked now break for good (carrying nothing)
//     gather              per particle: its pairs as first, as second, its body slots, its bonds,
//                         each in increasing index (the sums of a sequential sweep)
//     reactions           each body's, over the particles in index order, and a grip's the
//                         forces on its particles, in increasing index
//   half kick
//   controls              updateRigBodyControls3D: each servo body's velocity from this step's
//                         reactions (in body order)
// Every stage writes only its own slots, so the result is bit-identical for any thread count
// (OpenMP over particles, pairs, bonds with num_threads(System3D::threadCount)). Nothing is
// allocated once the System is built (the arrays are sized or reserved by buildSystem3D).
#include "polycrack/sim3d/system3d.hpp"

namespace polycrack {

// The forces and torques at the current positions and orientations (the state's force, torque,
// the bodies' reactions, the breaks of this evaluation).
void computeForces3D(System3D& system);

// Stage "controls", after the last half kick of a step (and once when a test is built, after its
// first forces): the velocity of every servo body from its reaction along its axis and its
// leader's (model/body.hpp servoSpeed with the state's filters), in body order, and the particles
// it grips at that velocity; a body of RigControl3D::Velocity keeps its velocity.
void updateRigBodyControls3D(System3D& system);

// One step of dt = state.timeStep.
void step3D(System3D& system);

}  // namespace polycrack

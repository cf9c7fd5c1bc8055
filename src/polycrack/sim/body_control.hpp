#pragma once
// The rig's stages (model/body.hpp): the grips' reactions after the forces, and the controls that
// set every body's velocity for the next drift. Called by the step (sim/step.cpp); the order of
// the bodies is the order of their indices, so the results do not depend on the thread count.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {
struct System;

// Glues `particles` to body `body`: they get infinite mass (zero inverse mass and inertia), and
// from now on move with the body's velocity without rotating; what the rest of the specimen
// exerts on them is added to the body's reaction. A particle may be gripped by one body only.
// Throws std::invalid_argument for an index out of range, a particle gripped twice, or a System
// with gravity (the kick would accelerate the glued particles away from their grip).
void gripParticles(System& system, std::size_t body, std::vector<std::uint32_t> particles);

// Stage "grip reactions", after the particle sweep: reaction += sum of force[i] over the body's
// gripped particles, in increasing particle index.
void addGripReactions(System& system);

// Stage "controls", after the last half kick of a step (and once when a test is assembled): the
// velocity of every body from its control (model/body.hpp: a servo from the reactions of this
// step), and the velocity of the particles it grips.
void updateBodyControls(System& system);

// A new prescribed velocity [m/s] of a body of BodyControlKind::Velocity between two steps: its
// control, its current velocity (the next drift) and that of the particles it grips, as
// updateBodyControls would have set them (a loading path, experiments/loading_path.hpp).
void prescribeBodyVelocity(System& system, std::size_t body, Vec2 velocity);

}  // namespace polycrack

#pragma once
// How far each particle's points have travelled, summed step by step over the run (docs/model.md
// section 5 level 0): at every force evaluation
//   T_i += |x_i - x_i,last|_1 + R_i |phi_i - phi_i,last|,   then x_i,last = x_i, phi_i,last = phi_i   [m]
// rounded upwards. A point of particle i at distance r <= R_i (the bounding radius) from its
// centroid moves between two evaluations by at most |delta x|_2 + r |delta phi| (a rotation moves
// it along a chord no longer than its arc; the 1-norm is at least the 2-norm), so between any two
// evaluations t_c < t every vertex of i has moved by at most T_i(t) - T_i(t_c). A pair separated
// by a gap g at t_c is therefore still separated at t while
//   T_i(t) + T_j(t) < T_i(t_c) + T_j(t_c) + g,
// which its clearance (contact/pair_memory) records. The motion is read off the state itself, so
// any change of the positions between two evaluations counts (the integrator's drift, a test
// that moves particles, a restore), and T never decreases.
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

struct ParticleTravel {
  std::vector<double> travel;        // T_i [m], from the first evaluation on
  std::vector<Vec2> lastPosition;    // x_i at the last evaluation [m]
  std::vector<double> lastAngle;     // phi_i at the last evaluation [rad]
};

// The smallest double above a + b for a, b >= 0 finite: the sum rounded upwards (and one unit
// of the last place beyond, when a + b is exact), so that T_i never falls below the exact sum
// of its increments however many steps it adds up.
inline double sumRoundedUp(double a, double b) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(a + b) + 1u);
}

// True when `travel` keeps n particles (startParticleTravel has sized it for them).
inline bool travelStarted(const ParticleTravel& travel, std::size_t n) { return travel.travel.size() == n; }

// Sizes the travel for n particles (allocates; at the first evaluation or a new particle count):
// each particle's T_i then starts with restartParticleTravel.
inline void startParticleTravel(ParticleTravel* t, std::size_t n) {
  t->travel.assign(n, 0.0);
  t->lastPosition.resize(n);
  t->lastAngle.resize(n);
}

// T_i = 0 from particle i's state now (x [m], phi [rad]): its first evaluation.
inline void restartParticleTravel(ParticleTravel* t, std::size_t i, Vec2 position, double angle) {
  t->travel[i] = 0.0;
  t->lastPosition[i] = position;
  t->lastAngle[i] = angle;
}

// Adds particle i's motion since the last evaluation to T_i (above), from its state now
// (x [m], phi [rad], R_i [m]); the travel must be started. Called per particle by the step's
// placement (sim/step), which visits the particles anyway.
inline void addParticleTravel(ParticleTravel* t, std::size_t i, Vec2 position, double angle, double boundingRadius) {
  const Vec2 shift = position - t->lastPosition[i];
  const double turn = angle - t->lastAngle[i];
  const double moved = (std::abs(shift.x) + std::abs(shift.y)) + boundingRadius * std::abs(turn);
  t->travel[i] = sumRoundedUp(t->travel[i], moved);
  t->lastPosition[i] = position;
  t->lastAngle[i] = angle;
}

}  // namespace polycrack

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
#include <vector>

#include "polycrack/core/vec2.hpp"

namespace polycrack {

struct ParticleTravel {
  std::vector<double> travel;        // T_i [m], from the first evaluation on
  std::vector<Vec2> lastPosition;    // x_i at the last evaluation [m]
  std::vector<double> lastAngle;     // phi_i at the last evaluation [rad]
};

// Adds the motion since the last call to every T_i (above). The first call, or a call with a
// different particle count, starts every T_i at 0 from the current state (allocates then only).
void updateParticleTravel(const std::vector<Vec2>& position, const std::vector<double>& angle,
                          const std::vector<double>& boundingRadius, ParticleTravel* travel);

}  // namespace polycrack

#pragma once
// The data of the overlap-area contact law (docs/model.md section 4): its constants, which the
// System holds, and the history of a contact with a tangential spring. The law itself, the
// forces from an overlap, is force/contact_law.
#include "polycrack/core/vec2.hpp"

namespace polycrack {

struct ContactLaw {
  double stiffness = 0.0;          // k [Pa]
  double thickness = 0.0;          // d [m]
  double normalDamping = 0.0;      // gamma_n [1/s]
  double tangentialDamping = 0.0;  // gamma_t [1/s]
  double friction = 0.0;           // mu between particles [-]
};

// Elastic tangential displacement of one contact, kept from step to step (the contact's history).
struct ShearSpring {
  Vec2 elongation{};  // xi [m], in the contact's tangent line
};

}  // namespace polycrack

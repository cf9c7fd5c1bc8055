#pragma once
// The registry of the contact kinds (force/contact_kind.hpp): the kinds whose slots a particle's
// gather sums, and their incidences joined for the sweep's deferral (sim/particle_sweep
// partnersFrom). A new kind is one unit (its struct) plus its name in ContactKinds.
#include <cstdint>

#include "polycrack/force/body_contact.hpp"
#include "polycrack/force/particle_contact.hpp"

namespace polycrack {

template <class... Kinds>
struct ContactKindList {
  // Every contact of every kind in which particle i is the second body has its first at or
  // above a (evaluated in the kinds' order, short-circuit).
  static bool partnersFrom(const StepWorkspace& w, std::uint32_t i, std::uint32_t a) {
    return (Kinds::partnersFrom(w, i, a) && ...);
  }
};

using ContactKinds = ContactKindList<ParticleContact, BodyContact>;

}  // namespace polycrack

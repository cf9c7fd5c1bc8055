#pragma once
// The contact kind of two particles (force/contact_kind.hpp): the overlap-area law of
// force/contact_law.hpp between the candidate pairs (i, j), i < j, of the neighbour list, with
// the pair's reduced mass, the velocities of both particles at the force point, l = r_i + r_j
// and the particles' friction coefficient.
//   evaluation     evaluate (the sweep's row of the pair's first particle, sim/particle_sweep,
//                  after the pair's detection wrote its geometry)
//   time step      pairRows (an edge shared with a bonded neighbour), freeEdgeRows (an edge with
//                  no neighbour: a partner like the particle itself), sim/time_step addContacts
//   state          the slots (ContactList::particlePairs, one per candidate) and the narrow
//                  phase's pair memory: the workspace's visit, "particle contacts" and "pair
//                  memory" (sim/system_state visitStepWorkspace); the law's constants
//                  (ContactLaw) with the constants ("contact stiffness", ...)
//   incidence      NeighbourList::lowestFirst (contact/neighbour_list)
#include <cstdint>

#include "polycrack/force/contact_kind.hpp"
#include "polycrack/force/contact_law.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack {

struct ParticleContact {
  static constexpr const char* kSlotsField = "particle contacts";
  static constexpr const char* kMemoryField = "pair memory";

  // The law's force on q (p gets -force) and the torques about both centroids, for the active
  // slot of the pair (p, q) with its geometry.
  static void evaluate(const System& s, std::uint32_t p, std::uint32_t q, ContactSlot* c) {
    const double reducedMass = s.mass[p] * s.mass[q] / (s.mass[p] + s.mass[q]);
    const Vec2 relativeVelocity = pointVelocity(s, q, c->point) - pointVelocity(s, p, c->point);
    const double l = characteristicLength(s.equivalentRadius[p], s.equivalentRadius[q]);
    c->force = contactForce(s.contactLaw, c->area, c->normal, l, reducedMass, relativeVelocity, s.contactLaw.friction);
    c->torqueSecond = cross(c->point - s.position[q], c->force);
    c->torqueFirst = -cross(c->point - s.position[p], c->force);
  }

  // Rows of a contact line of length w [m] between particles i and j:
  //   k d w / l (l = r_i + r_j), m_red gamma_n, m_red gamma_t (m_red = m_i m_j / (m_i + m_j)).
  static ContactRows pairRows(const System& s, std::uint32_t i, std::uint32_t j, double w) {
    const ContactLaw& law = s.contactLaw;
    const double l = characteristicLength(s.equivalentRadius[i], s.equivalentRadius[j]);
    const double reducedMass = s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]);
    return {law.stiffness * law.thickness * w / l, reducedMass * law.normalDamping, reducedMass * law.tangentialDamping,
            0.0};
  }

  // Rows of a contact line of length w [m] of particle i against a partner like i itself (a
  // fragment of its size; the bound's loops mirror the partner's lever arms): l = 2 r_i,
  // m_red = m_i / 2.
  static ContactRows freeEdgeRows(const System& s, std::uint32_t i, double w) {
    const ContactLaw& law = s.contactLaw;
    const double l = characteristicLengthBody(s.equivalentRadius[i]);
    return {law.stiffness * law.thickness * w / l, 0.5 * s.mass[i] * law.normalDamping,
            0.5 * s.mass[i] * law.tangentialDamping, 0.0};
  }

  // Every pair of particle i as second has its first at or above a (the lowest first of each
  // particle, kept by the neighbour list).
  static bool partnersFrom(const StepWorkspace& w, std::uint32_t i, std::uint32_t a) {
    return w.neighbours.lowestFirst[i] >= a;
  }
};

}  // namespace polycrack

#pragma once
// The contact kind of a particle against a rig body (a platen, a support; force/contact_kind.hpp):
// the overlap-area law of force/contact_law.hpp with the particle's mass, the body mirrored
// (l = 2 r_i), the body's friction coefficient and, where the body has one, its tangential
// spring k_s (shearSpringForce, with its history per particle).
//   evaluation     evaluate (sim/step's body stage, before the sweep, after the clip wrote the
//                  slot's geometry); prepareHistory sizes the springs' history once
//   time step      freeEdgeRows (an edge of a particle with no bonded neighbour across it),
//                  sim/time_step addContacts
//   state          the body slots (ContactList::bodyPairs, "body contacts", and their candidates)
//                  in the workspace's visit, the springs' history (Body::shearHistory, "shear
//                  history") in the state's visit (sim/system_state); constants: the ContactLaw
//                  and the body's friction and k_s
//   incidence      none: the bodies are evaluated before the sweep, so every particle's body slots
//                  are written before its gather
#include <algorithm>
#include <cstdint>

#include "polycrack/force/contact_kind.hpp"
#include "polycrack/force/contact_law.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack {

struct BodyContact {
  static constexpr const char* kSlotsField = "body contacts";
  static constexpr const char* kHistoryField = "shear history";

  // The springs' history, one per particle, for every body with a tangential spring: allocated
  // once, at the first evaluation.
  static void prepareHistory(System& s) {
    for (Body& body : s.bodies) {
      if (body.shearStiffness > 0.0 && body.shearHistory.size() != s.particleCount()) {
        body.shearHistory.assign(s.particleCount(), BodyShearHistory{});
      }
    }
  }

  // The law's force on particle q (the body gets -force) and the torque about q's centroid, for
  // the active slot of (body, q) with its geometry; advances q's spring history with the body
  // (one candidate per (body, particle): no two evaluations share a history).
  static void evaluate(const System& s, Body& body, std::uint32_t q, ContactSlot* c) {
    const Vec2 relativeVelocity = pointVelocity(s, q, c->point) - body.velocity;
    const double l = characteristicLengthBody(s.equivalentRadius[q]);
    if (body.shearStiffness > 0.0) {
      BodyShearHistory& h = body.shearHistory[q];
      if (h.step != s.stepCount) h.before = h.step == s.stepCount - 1 ? h.after : ShearSpring{};
      h.after = h.before;
      c->force = shearSpringForce(s.contactLaw, body.shearStiffness, c->area, c->normal, l, s.mass[q], relativeVelocity,
                                  body.friction, s.timeStep, &h.after);
      h.step = s.stepCount;
    } else {
      c->force = contactForce(s.contactLaw, c->area, c->normal, l, s.mass[q], relativeVelocity, body.friction);
    }
    c->torqueSecond = cross(c->point - s.position[q], c->force);
    c->torqueFirst = 0.0;
  }

  // Rows of a contact line of length w [m] of particle i against the stiffest of the bodies: its
  // tangential spring k_s d (the largest k_s; the body is rigid and has no rows of its own). Its
  // normal spring k d w / (2 r_i) and dampers m_i gamma are not added again: the same edge's
  // particle contact against a partner like i (ParticleContact::freeEdgeRows: the same k d w /
  // (2 r_i), m_i gamma / 2, each counted twice by the mirrored partner's column) bounds them row by
  // row (tests/unit/force_contact_kind_test.cpp).
  static ContactRows freeEdgeRows(const System& s, std::uint32_t /*i*/, double /*w*/) {
    double shearStiffness = 0.0;  // k_s [Pa], the largest
    for (const Body& body : s.bodies) shearStiffness = std::max(shearStiffness, body.shearStiffness);
    return {0.0, 0.0, 0.0, shearStiffness * s.contactLaw.thickness};
  }

  // No body contact defers a gather: the body slots are written before the sweep.
  static constexpr bool partnersFrom(const StepWorkspace& /*w*/, std::uint32_t /*i*/, std::uint32_t /*a*/) {
    return true;
  }
};

}  // namespace polycrack

#pragma once
// What every contact kind provides (a contact kind: an interaction between two bodies that touch,
// as opposed to the bond kinds of force/bond_kind.hpp, which join two particles from the start).
// The kinds are one unit each (force/particle_contact.hpp: the particle pairs' overlap-area law;
// force/body_contact.hpp: a particle against a rig body), registered in force/contact_kinds.hpp;
// docs/architecture.md, "Interaction kinds", says how a new one is added.
//
// A kind K is a struct of static members (no virtual call, no allocation: the step's loops call
// them inline):
//   K::evaluate(system, ..., &slot)
//                        the pair's force on the slot's second body and the torques about both
//                        centroids from the slot's geometry (area, normal, point; the detection
//                        of contact/ wrote them), written to the slot (contact/contact_list.hpp)
//   K::...Rows(system, i, ..., w) -> ContactRows
//                        its rows of the time-step bound (sim/time_step addContacts): the
//                        derivatives of its force for a straight contact line of length w [m]
//                        (dA/d delta = w, docs/model.md section 6), which the bound's loops
//                        place at the line's midpoint
//   K::partnersFrom(workspace, i, a) -> bool
//                        its incidence for the sweep's deferral (sim/particle_sweep): whether
//                        every contact of this kind in which particle i is the second body has
//                        its first at or above a, so that a sweep that started at a has
//                        evaluated it before i's gather
//   K::kSlotsField, ... the names under which its slots and history are visited
//                        (sim/system_state: the workspace's and the state's visits)
// Its constants are the System's ContactLaw (model/contact_law.hpp, visited with the constants)
// and, for a rig body, the body's columns.

namespace polycrack {

// The rows of the time-step bound of one contact along a straight contact line: what the bound's
// loops (sim/time_step) turn into rank-one element matrices along the contact's generalised
// normal and tangent directions.
struct ContactRows {
  double normalStiffness = 0.0;     // dF_n / d delta [N/m] (delta: the overlap depth)
  double normalDamper = 0.0;        // -dF_n / dv_n [kg/s]
  double tangentialDamper = 0.0;    // -dF_t / dv_t below the Coulomb cap [kg/s]
  double tangentialSpring = 0.0;    // -dF_t / d xi of a tangential spring [N/m] (0: none)
};

}  // namespace polycrack

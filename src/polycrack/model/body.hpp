#pragma once
// The rigid bodies of a test rig (docs/model.md section 9): platens, loading strips, supports, a
// loading nose, grips. A body is a convex polygon of infinite mass that translates (no rotation)
// under a control: fixed, a prescribed velocity, or a servo on the force it exerts on the
// specimen. A body may also grip particles: they are glued to it (infinite mass, moved with the
// body), and what the specimen pulls on them is the grip's reaction. The control stage
// (sim/body_control) updates the velocities once per step, after the forces.
#include <cstdint>
#include <string>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/model/contact_law.hpp"
#include "polycrack/geometry/convex_polygon.hpp"

namespace polycrack {

// The tangential spring of one particle against a body: xi before and after the force
// evaluation of step `step`. Evaluating the same step twice gives the same force, and a contact
// that was not active in the step before starts from xi = 0.
struct BodyShearHistory {
  ShearSpring before;
  ShearSpring after;
  std::int64_t step = -2;
};

enum class BodyControlKind : std::uint8_t { Fixed, Velocity, Servo };
const char* bodyControlName(BodyControlKind kind);

// A servo on the body's axial force F = -reaction . axis (the force with which the specimen
// pushes back against the body's loading direction, compressive positive; a grip pulled by the
// specimen gives F < 0). Each step, after the forces (a first-order filter, then a proportional
// law with a speed cap; the PFC servo on walls, Itasca 2008, with the filter against the
// contacts' rattle):
//   F_f <- F_f + min(dt / tau_f, 1) (F - F_f)           (tau_f = 0: F_f = F)
//   L_f <- L_f + min(dt / tau_f, 1) (L - L_f)           (L: the axial force of body `follow`)
//   target = F_0 + ratio * L_f
//   v = clamp(G (target - F_f), -v_max, v_max) * axis
// The leader's force L passes the same filter as the body's own force F: setpoint and
// measurement then carry the same lag and the same smoothing, so a follower whose force is
// already in proportion (F = ratio L) is not moved, and the leader's contact rattle does not
// reach the follower's speed through the gain unfiltered. The target follows a step of L as
// 1 - exp(-t / tau_f) and a ramp of L with the lag tau_f (tests/physics/rig_bodies_test.cpp).
// A body pressed against an elastic specimen of stiffness k [N/m] then reaches the target with
// the time constant 1 / (k G) (servoGain below) once the speed cap no longer binds.
struct ServoControl {
  double targetForce = 0.0;     // F_0 [N]
  std::int32_t follow = -1;     // index of the body whose axial force scales the target; -1: none
  double followRatio = 0.0;     // ratio [-]
  double gain = 0.0;            // G [m/(N s)] > 0
  double maxSpeed = 0.0;        // v_max [m/s] > 0
  double filterTime = 0.0;      // tau_f [s] >= 0, of both filters
  double filteredForce = 0.0;   // F_f [N] (state: saved with the checkpoint)
  double filteredFollowForce = 0.0;  // L_f [N], 0 without `follow` (state: saved with the checkpoint)
};

struct BodyControl {
  BodyControlKind kind = BodyControlKind::Fixed;
  Vec2 velocity{};              // prescribed velocity of BodyControlKind::Velocity [m/s]
  ServoControl servo;           // BodyControlKind::Servo
};

// One step of the servo law above, shared by the plane bodies (sim/body_control) and the 3D rig
// bodies (sim3d/step3d): the two filters F_f, L_f advanced over dt [s] in place (*filteredForce,
// *filteredFollowForce), and the body's speed along its axis [m/s] returned. `measured` is the
// body's axial force F [N], `leader` the axial force L of body `follow` [N] (read only when
// follow >= 0). The law's settings are read from `law` (its own filtered forces are not).
double servoSpeed(const ServoControl& law, double measured, double leader, double dt, double* filteredForce,
                  double* filteredFollowForce);

// Gain G [m/(N s)] of a servo that reaches its target with the time constant `relaxationTime`
// [s] against a specimen of stiffness `stiffness` [N/m]: G = 1 / (k tau).
double servoGain(double stiffness, double relaxationTime);

struct Body {
  std::string name;             // e.g. "upper_platen"; channels and pictures name bodies by it
  ConvexPolygon polygon;        // current world polygon [m]; may be empty for a grip (no contacts)
  Vec2 axis{0.0, 1.0};          // loading direction, unit, pointing into the specimen [-]
  BodyControl control;
  Vec2 velocity{};              // current velocity [m/s]: set by the control stage
  double friction = 0.0;        // Coulomb coefficient against particles [-]
  // k_s [Pa] of a tangential spring per contact (force/contact_law.hpp shearSpringForce, static
  // friction); 0: the paper's viscous, Coulomb-capped law (contactForce).
  double shearStiffness = 0.0;
  Vec2 displacement{};          // travel since the start [m]
  // Force that the particles exert on the body in the last evaluation [N]: the contacts with its
  // polygon plus the forces on its gripped particles.
  Vec2 reaction{};
  std::vector<std::uint32_t> gripped;            // particles glued to the body, increasing
  std::vector<BodyShearHistory> shearHistory;    // per particle, when shearStiffness > 0

  // The axial force F = -reaction . axis [N] (compressive positive).
  double axialForce() const { return -dot(reaction, axis); }
};

// The bodies' current polygons, in body order (the snapshots and pictures carry them).
inline std::vector<ConvexPolygon> bodyPolygons(const std::vector<Body>& bodies) {
  std::vector<ConvexPolygon> polygons;
  polygons.reserve(bodies.size());
  for (const Body& body : bodies) polygons.push_back(body.polygon);
  return polygons;
}

}  // namespace polycrack

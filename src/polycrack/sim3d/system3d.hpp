#pragma once
// The 3D engine's System (docs/model.md section 12, "The 3D engine"; docs/architecture.md,
// "The 3D System and its step"): the rigid polyhedra of a Specimen3D, their bonds on shared faces
// (force3d/bond_laws3d), their contacts (contact3d, force3d/contact_law3d) and the rig's bodies
// (platens: boxes of infinite mass translating at a prescribed velocity or as servos on their
// reaction), in the plane System's three parts:
//   System3DState      what a run advances (positions, velocities, orientations and their
//                      momenta, forces, the bonds' broken flags and breaks, the bodies' motion and
//                      their tangential springs, dt, time, step count): saved, loaded, compared;
//   System3DConstants  what a run never changes (masses, principal inertia, shapes, bond rest
//                      data, the laws): fingerprinted, compared;
//   Step3DWorkspace    the step's own data (neighbour list with its pair memory, slots, world
//                      polyhedra, scratch): what a resume needs of it is saved (the list's build
//                      positions and pairs and their memory), the rest is rebuilt by the step.
// Each part has one visit on core/state_archive.hpp. Plain arrays by particle, pair and bond index.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "polycrack/contact3d/neighbour_list3d.hpp"
#include "polycrack/core/quaternion.hpp"
#include "polycrack/core/state_archive.hpp"
#include "polycrack/core/vec3.hpp"
#include "polycrack/force3d/bond_laws3d.hpp"
#include "polycrack/force3d/bond_surface3d.hpp"
#include "polycrack/force3d/contact_law3d.hpp"
#include "polycrack/geometry3d/convex_polyhedron.hpp"
#include "polycrack/geometry3d/polyhedron_overlap.hpp"
#include "polycrack/model/body.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {

// The 3D model's parameters (SI units).
struct System3DParameters {
  double density = 2400.0;  // rho [kg/m^3]
  BondLaw3DKind bondKind = BondLaw3DKind::RigidBodySpring;
  BondMaterial3D bondMaterial{30e9};
  double bondDamping = 0.0;            // c [1/s]: F_d = m_red c (rate of the normal gap)
  double bondStrainLimit = 1.0;        // eps_max [-] (bondReachesBreakRule3D)
  double bondRotationLimit = 1.0;      // th_max [rad]
  double bondTwistLimit = 1.0;         // tw_max [rad]
  // How a bond fails: the paper's rule extended by torsion (bondReachesBreakRule3D, the limits
  // above), or the failure surface with softening (force3d/bond_surface3d) of these parameters.
  BondFailure bondFailure = BondFailure::Paper;
  BondFailureParameters bondSurface;
  // Under the surface: each bond's strength factor s_k, a random multiplier of mean 1 and
  // coefficient of variation `bondStrengthSpread` drawn in bond order (force/strength_scatter,
  // the plane's mesostructure.strength_spread); 0: s_k = 1 without a draw.
  double bondStrengthSpread = 0.0;                                     // c [-] [0, 1]
  StrengthDistribution bondStrengthDistribution = StrengthDistribution::Weibull;
  std::uint64_t bondStrengthSeed = 1;                                  // [-]
  ContactLaw3D contact{30e9, 0.0, 0.0, 0.0};  // between particles: k [Pa], gamma_n, gamma_t [1/s]; k_s unused
  double friction = 0.0;                      // mu between particles [-]
  double skinFraction = 0.1;                  // the neighbour list's skin / the largest bounding radius [-]
  double timeStepSafety = 0.5;                // c: dt = c times the Gershgorin bound's limit [-]
  Vec3 gravity{};                             // [m/s^2]
  int threads = 0;                            // the run's thread count; 0: OpenMP's default
};

// How a rig body moves. Velocity: at its state's velocity (set when built from `velocity`; a test
// may prescribe another between steps, e.g. an axial platen that waits for the confinement).
// Servo: a servo on its reaction along `axis` (model/body.hpp ServoControl, the plane bodies' law:
// v = clamp(G (F_0 + ratio L_f - F_f), -v_max, v_max) axis with F = -reaction . axis, compressive
// positive, and L the axial force of body `servo.follow`), set by the controls stage after each
// step's forces (sim3d/step3d updateRigBodyControls3D).
enum class RigControl3D : std::uint8_t { Velocity, Servo };

// A rig body: a box [lo, hi] about its position, of infinite mass, translating; it may grip
// particles (a tension test's grip, as the plane bodies of model/body.hpp do): they are glued to
// it, of infinite mass (zero inverse mass and inertia), placed at its position plus their offset
// after every drift and moving at its velocity without spin (sim3d/step3d), and what the specimen
// exerts on them is part of its reaction.
struct RigBody3DSpec {
  std::string name;
  Vec3 lo, hi;                  // the box's corners relative to `position` [m]
  Vec3 position{};              // [m]
  Vec3 velocity{};              // the initial velocity [m/s]
  ContactLaw3D law{30e9, 0.0, 0.0, 0.0};  // k [Pa], damping [1/s], k_s [N/m] of the tangential spring
  double friction = 0.0;                   // mu [-]
  RigControl3D control = RigControl3D::Velocity;
  Vec3 axis{0.0, 1.0, 0.0};     // loading direction, unit, pointing into the specimen [-] (Servo)
  // The servo's settings (Servo): F_0 [N], follow, ratio [-], G [m/(N s)], v_max [m/s], tau_f [s];
  // its filtered forces are the state's (RigBody3DState), not these.
  ServoControl servo;
  // The particles it grips, in increasing index (each by one body at most; buildSystem3D checks),
  // and their offsets x_i - position at the start [m] (set by buildSystem3D).
  std::vector<std::uint32_t> gripped;
  std::vector<Vec3> gripOffset;
};

// A bond broken by the step: which, and when.
struct BondBreak3D {
  std::uint32_t bond = 0;
  std::int64_t step = 0;  // the step that broke it
  double time = 0.0;      // [s] at the end of that step
};

struct RigBody3DState {
  Vec3 position{};  // [m]
  Vec3 velocity{};  // [m/s]
  Vec3 reaction{};  // the particles' force on the body at the last evaluation [N]
  // A servo's filters (RigControl3D::Servo; saved only for servo bodies): F_f, its own axial force
  // filtered, and L_f, its leader's [N].
  double filteredForce = 0.0, filteredFollowForce = 0.0;
};

struct System3DState {
  std::vector<Vec3> position, velocity, force, torque;   // per particle, world [m, m/s, N, N m]
  std::vector<Quaternion> orientation, rotationMomentum;  // q (principal -> world), p = 2 q (0, L_b)
  std::vector<std::uint8_t> bondBroken;                   // per bond, 1 once broken
  std::vector<BondBreak3D> breaks;                        // in the order of breaking, bond order within a step
  // Per bond under the failure surface (empty under the paper's rule): its damage d and the
  // largest loading ratio reached (force/bond_failure_surface BondFailureState).
  std::vector<BondFailureState> bondFailure;
  std::vector<RigBody3DState> bodies;
  std::vector<ShearSpring3D> bodySpring;  // per (body, particle): body * n + i
  double timeStep = 0.0;                  // dt [s]
  double time = 0.0;                      // [s]
  std::int64_t step = 0;
  std::size_t particleCount() const { return position.size(); }
};

struct System3DConstants {
  std::vector<double> mass, inverseMass;         // [kg, 1/kg]
  std::vector<Vec3> inversePrincipalInertia;     // 1 / I_k [1/(kg m^2)]
  std::vector<double> equivalentRadius;          // (3 V / 4 pi)^(1/3) [m]
  std::vector<PolyhedronShape> shape;            // in the principal frame, about the centroid
  std::vector<std::uint32_t> bondFirst, bondSecond;  // i < j
  std::vector<BondRest3D> bondRest;
  // The failure surface's constants and each bond's (empty under the paper's rule).
  BondFailureConstants surface;
  std::vector<BondSurface3D> bondSurface;
  std::vector<double> bondStrengthFactor;  // s_k per bond under a strength scatter (else empty)
  // The bonds of each particle in increasing bond index (for the gather): particle i's bonds are
  // bondOfParticle[bondStart[i] .. bondStart[i + 1]).
  std::vector<std::uint32_t> bondStart, bondOfParticle;
  std::vector<RigBody3DSpec> bodySpec;
  System3DParameters parameters;
};

// A contact slot: what pair k exerts at this evaluation (zero when apart).
struct ContactSlot3D {
  PairForce3D force;
  double volume = 0.0;  // the overlap V [m^3] (the stability guard's depth)
  std::uint8_t active = 0;
};

// A particle's contact with a body (per (body, particle)): force and torque on the particle.
struct BodySlot3D {
  Vec3 force, torque;
  double volume = 0.0;  // the overlap V [m^3]
  std::uint8_t active = 0;
};

struct Step3DWorkspace {
  NeighbourList3D list;
  std::vector<ContactSlot3D> pairSlot;       // aligned with list.pairs
  std::vector<BodySlot3D> bodySlot;          // body * n + i
  std::vector<PairMemory3D> bodyMemory;      // body * n + i
  std::vector<BondForces3D> bondSlot;        // per bond
  std::vector<std::uint8_t> bondBreaking;    // per bond: reached the break rule at this evaluation
  std::vector<ConvexPolyhedron> world;       // per particle, placed
  std::vector<ConvexPolyhedron> bodyWorld;   // per body, placed
  std::vector<Vec3> angularVelocity;         // per particle, world [rad/s]
  std::vector<double> boundingRadius;        // per particle, about the centroid [m]
  std::vector<PolyhedronOverlapScratch> scratch;  // one per thread
  bool forcesValid = false;                  // false: the next step evaluates the forces first
  std::int64_t activeContacts = 0, activeBodyContacts = 0;  // at the last evaluation (statistics)
};

struct System3D {
  System3DState state;
  System3DConstants constants;
  Step3DWorkspace workspace;
  int threadCount = 1;  // the run's team size (not model data)
  std::size_t particleCount() const { return state.position.size(); }
};

// The face of bond k of a specimen, as the bond laws take it.
BondFace3D bondFace3D(const FaceBonds& bonds, std::size_t k);

// The System of a specimen: every cell a rigid body of density rho in its principal frame, every
// bond of parameters.bondKind, the bodies as given (their gripped particles glued to them; throws
// std::invalid_argument for a gripped index out of range or gripped twice); the time step from
// timeStep3D.
System3D buildSystem3D(const Specimen3D& specimen, const System3DParameters& parameters,
                       const std::vector<RigBody3DSpec>& bodies);

// dt = c times the limit of the Gershgorin bound (force3d/stiffness_rows3d) over the intact bonds
// and a contact site at each bond's face (k_n = k A / l, the contact the face becomes when the
// pair presses) and at each particle the bodies may touch (k_n = k pi R^2 / (2 r): the bounding
// radius's disc, an upper bound on the pressed face) [s].
double timeStep3D(const System3D& system);

// The deepest contact of the last evaluation: the overlap volume over the smaller particle's
// volume (a body's contact: over the particle's), the largest over the active pair and body slots,
// and the particle it belongs to (the smaller one of a pair; the first of equal ones).
struct DeepestOverlap3D {
  double fraction = 0.0;  // V / V_smaller [-]
  std::uint32_t particle = 0;
};
DeepestOverlap3D deepestOverlap3D(const System3D& system);

// The visits' uses (core/state_archive.hpp).
std::string saveSystem3DState(const System3D& system);           // the state's visit, then the workspace's
void loadSystem3DState(const std::string& bytes, System3D* system);  // into the existing storage
std::uint64_t system3DFingerprint(const System3D& system);        // the constants' visit
std::uint64_t system3DStateDigest(const System3D& system);        // FNV-1a of saveSystem3DState
std::optional<FieldDifference> firstState3DDifference(const System3D& a, const System3D& b);
std::optional<FieldDifference> firstConstant3DDifference(const System3D& a, const System3D& b);
std::optional<FieldDifference> firstWorkspace3DDifference(const System3D& a, const System3D& b);

}  // namespace polycrack

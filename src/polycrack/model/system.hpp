#pragma once
// The System owns every array of a simulation (docs/style.md: plain arrays addressed by uint32_t
// index, hot state apart from cold reference data, scratch buffers reused by every step), in
// three parts: the state a run advances, the constants it never changes, the step's workspace.
// The step pipeline (sim/step) reads and writes it; analysis only reads it.
#include <cstdint>
#include <vector>

#include "polycrack/contact/body_reach.hpp"
#include "polycrack/contact/contact_list.hpp"
#include "polycrack/contact/narrow_phase.hpp"
#include "polycrack/contact/neighbour_list.hpp"
#include "polycrack/contact/pair_memory.hpp"
#include "polycrack/contact/particle_travel.hpp"
#include "polycrack/model/bonds.hpp"
#include "polycrack/model/contact_law.hpp"
#include "polycrack/model/body.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/geometry/polygon_array.hpp"

namespace polycrack {

// Bonds of each particle (CSR), for the gather by particle: entries[start[i] .. start[i + 1])
// = 2 k + role (0: first, 1: second of bond k), in increasing k. And the bonds each particle is
// the first of, for their evaluation: asFirst[firstStart[i] .. firstStart[i + 1]) = k, increasing.
struct BondIncidence {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> entries;
  std::vector<std::uint32_t> firstStart;
  std::vector<std::uint32_t> asFirst;
  std::vector<std::uint32_t> lowestFirst;  // per particle: the lowest first end of its bonds as
                                           // second, broken or not (itself when none)
  std::size_t bondCount = 0;  // bonds when built
  std::vector<std::uint32_t> written;  // per bond: the force evaluation that wrote its force slot
                                       // (SweepRanges::evaluation), for the gather's check
};

// The sweep's contiguous particle ranges, thread t taking [start[t], start[t + 1]), where each
// range's deferred gathers end, and the seconds each thread spent in its range at the last sweep (sim/particle_sweep balances the
// ranges by them; which thread evaluates what never changes a result).
struct SweepRanges {
  std::vector<std::uint32_t> start;  // threads + 1 entries, start[0] = 0, start[threads] = n
  std::vector<double> seconds;       // per thread [s]
  std::vector<std::uint32_t> deferredEnd;  // per thread: past the last particle its gather deferred
  std::vector<std::uint32_t> previous;  // scratch of the balancing
  int team = 0;                         // the threads that ran the last sweep (its OpenMP team)
  std::uint32_t evaluation = 0;         // the force evaluations so far (wrapping): the stamp every
                                        // slot gets when written, which the gather checks
};

// The System in three parts (sim/system_state.hpp: each part's visit saves, loads, fingerprints
// and compares it). A field belongs to the part whose visit names it; a new field is one line
// in that visit (docs/architecture.md, "The System in three parts").

// What a run advances and a checkpoint saves (visitSystemState). Experiments write it between
// rows (a body's prescribed velocity); analysis reads it.
struct SystemState {
  // --- particles: hot state (read/written every step) ---
  std::vector<Vec2> position;         // centroid [m]
  std::vector<Vec2> velocity;         // [m/s]
  std::vector<double> angle;          // rotation since the reference shape [rad]
  std::vector<double> angularVelocity;  // [rad/s]
  std::vector<Vec2> externalForce;    // prescribed point load at the centroid [N], usually 0
  std::vector<Vec2> force;            // total force of the last evaluation [N]
  std::vector<double> torque;         // about the centroid [N m]
  PolygonArray worldPolygon;          // cached world vertices of the current positions (flat):
                                      // derived (placeShape of position and angle), not saved

  // --- the rig's rigid bodies (model/body.hpp): their motion and control state; their constant
  // columns (name, axis, servo settings, grip) are visited with the constants ---
  std::vector<Body> bodies;

  // --- bonds (bars or beams), flagged when broken, never erased: broken flags, strains and force
  // slots are state; ends, rest geometry, stiffness and strength are visited with the constants ---
  BondArrays bonds;
  std::vector<BondBreak> breaks;      // every break in the order it happened

  // --- clock ---
  double timeStep = 0.0;              // dt [s]
  double time = 0.0;                  // [s]
  std::int64_t stepCount = 0;

  std::uint32_t particleCount() const { return static_cast<std::uint32_t>(position.size()); }
};

// What a run never changes: built from the specimen and the parameters (sim/system_builder) and
// fingerprinted (visitSystemConstants), so that a checkpoint knows the specimen it belongs to.
struct SystemConstants {
  // --- particles ---
  std::vector<double> mass;           // m = rho A d [kg]
  std::vector<double> inverseMass;    // [1/kg]
  std::vector<double> inverseInertia; // 1 / (rho d J_z) [1/(kg m^2)]
  std::vector<double> equivalentRadius;  // r = sqrt(A / pi) [m]
  std::vector<double> boundingRadius;    // [m]
  std::vector<ParticleShape> shape;      // reference shape about the centroid (cold)
  PolygonArray localPolygon;             // shape[i].local, flat: what the world-polygon stage reads
  std::vector<Vec2> initialPosition;     // [m] (cold, for displacements)
  std::vector<std::uint8_t> phase;       // Phase (specimen.hpp: 0 mortar, 1 aggregate), cold; empty
                                         // without aggregates ([mesostructure] area_fraction = 0)

  // --- models and constants ---
  ContactLaw contactLaw;
  BondLaw bondLaw;
  double thickness = 0.1;             // d [m]
  Vec2 gravity{};                     // [m/s^2]
};

// The step's own data, owned by sim/ (sized once, reused): only the step pipeline and the
// System's load write it; experiments and analysis read the last evaluation's candidates and
// contact slots. What a resume needs of it is saved after the state (visitStepWorkspace); the
// rest is rebuilt by the step.
struct StepWorkspace {
  NeighbourList neighbours;           // Verlet list with a skin: rebuilt when stale
  CandidatePairs candidates;          // the list's pairs, sorted by (first, second)
  std::vector<PairMemory> pairMemory; // per candidate: what the narrow phase remembers
  ParticleTravel travel;              // per particle: the path its points have travelled, for the clearances
  ContactList contacts;               // slot k <-> candidate k
  std::vector<BodyReach> bodyReach;   // per body: the particles that can reach it while the list holds
  BondIncidence bondIncidence;        // built at the first gather
  NarrowPhaseStatistics narrowPhaseStatistics;  // of the last force evaluation
  SweepRanges sweepRanges;            // the sweep's particle range per thread, balanced by its timing
};

struct System : SystemState, SystemConstants {
  // --- run settings (not model data: not fingerprinted, not in checkpoints, no result depends on them) ---
  int threadCount = 1;                // [threads] >= 1: the team of every parallel loop of the step and its
                                      // analysis (num_threads; core/parallel.hpp); buildSystem sets run.threads

  // The step's workspace, read-only: what experiments, analysis and reports see of it. Only sim/
  // writes it, through stepWorkspace (sim/step_workspace.hpp, which unit.Layers lets no other
  // folder include).
  const StepWorkspace& workspace() const { return workspace_; }

 private:
  friend StepWorkspace& stepWorkspace(System& system);
  StepWorkspace workspace_;
};

// Appends a particle with the given world polygon (convex, CCW) and density rho [kg/m^3];
// the System's thickness must be set before. Returns its index.
std::uint32_t addParticle(System& system, const ConvexPolygon& worldPolygon, double density);

// Velocity of the material point x of particle i [m/s]: v + omega x (x - x_i).
inline Vec2 pointVelocity(const System& s, std::uint32_t i, Vec2 x) {
  return s.velocity[i] + s.angularVelocity[i] * perp(x - s.position[i]);
}

// Kinetic energy of particle i, translational plus rotational [J]; a gripped particle (zero
// inverse inertia, model/body.hpp) does not rotate and has only the first.
inline double particleKineticEnergy(const System& s, std::uint32_t i) {
  const double translation = 0.5 * s.mass[i] * lengthSquared(s.velocity[i]);
  if (s.inverseInertia[i] == 0.0) return translation;
  return translation + 0.5 * s.angularVelocity[i] * s.angularVelocity[i] / s.inverseInertia[i];
}

// Total kinetic energy, translational plus rotational [J].
double kineticEnergy(const System& system);

}  // namespace polycrack

#include "polycrack/sim/step.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "polycrack/force/body_contact.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/integrate/verlet.hpp"
#include "polycrack/sim/body_control.hpp"
#include "polycrack/sim/particle_sweep.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/core/parallel.hpp"
#include "polycrack/sim/step_workspace.hpp"

namespace polycrack {

namespace {

// Stage "world polygons" for particle i: x_v = x_i + R(phi_i) l_v over its vertices.
inline void placeParticle(System& s, std::size_t i) {
  const std::uint32_t* start = s.localPolygon.start();
  const Vec2* local = s.localPolygon.vertices();
  Vec2* world = s.worldPolygon.vertices();
  const Vec2 x = s.position[i];
  const Rotation rotation = Rotation::fromAngle(s.angle[i]);
  for (std::uint32_t v = start[i]; v < start[i + 1]; ++v) world[v] = x + rotation.apply(local[v]);
}

}  // namespace

void updateWorldPolygons(System& s) {
  const std::int64_t n = s.particleCount();
#pragma omp parallel for schedule(static) if (n >= parallelMinimumItems()) num_threads(s.threadCount)
  for (std::int64_t ii = 0; ii < n; ++ii) placeParticle(s, static_cast<std::size_t>(ii));
}

namespace {

// What the pass over the particles before the forces found: whether the neighbour list must be
// rebuilt (some centroid has moved more than half the skin since its build).
struct Placement {
  bool listStale = true;
};

// The pass over the particles before the forces: (with kickAndDrift, step()'s first half kick
// and drift, integrate/verlet), the world polygons, the particles' travel (for the pairs'
// clearances) and the neighbour list's staleness test, in one loop: one fork-join instead of
// four. At the first evaluation (or a new particle count) the travel starts at 0 from the
// placed state and the list is stale without a test.
template <bool kickAndDrift>
Placement placeParticles(System& s) {
  const std::size_t n = s.particleCount();
  const bool travelling = travelStarted(stepWorkspace(s).travel, n);
  if (!travelling) startParticleTravel(&stepWorkspace(s).travel, n);  // allocates, once
  const bool listHolds = neighbourListHolds(stepWorkspace(s).neighbours, n);
  const double h = 0.5 * s.timeStep;
  const double dt = s.timeStep;
  const std::int64_t count = static_cast<std::int64_t>(n);
  double largestSquaredMove = 0.0;  // [m^2]
#pragma omp parallel for schedule(static) if (count >= parallelMinimumItems()) num_threads(s.threadCount) \
    reduction(max : largestSquaredMove)
  for (std::int64_t ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if constexpr (kickAndDrift) {
      kickParticle(s, i, h);
      driftParticle(s, i, dt);
    }
    placeParticle(s, i);
    if (travelling) {
      addParticleTravel(&stepWorkspace(s).travel, i, s.position[i], s.angle[i], s.boundingRadius[i]);
    } else {
      restartParticleTravel(&stepWorkspace(s).travel, i, s.position[i], s.angle[i]);
    }
    if (listHolds) largestSquaredMove = std::max(largestSquaredMove, squaredMoveSinceBuild(stepWorkspace(s).neighbours, i, s.position[i]));
  }
  if constexpr (kickAndDrift) moveBodies(s);
  return {!listHolds || exceedsHalfSkin(stepWorkspace(s).neighbours, largestSquaredMove)};
}

// Stage "neighbour list": a rebuild (linked cells, sorted pairs, memory carried over) only when
// the placement found it stale.
void updateNeighbourList(System& s, Placement placement) {
  if (!placement.listStale) return;
  buildNeighbourList(s.position, s.boundingRadius, neighbourSkin(s.boundingRadius), &stepWorkspace(s).neighbours, &stepWorkspace(s).candidates,
                     &stepWorkspace(s).pairMemory);
}

// Stage "bodies": candidates by bounding box, clipping, then the body contact kind's evaluation
// (force/body_contact.hpp: the contact law with the particle's mass and the body's friction, with
// the body's tangential springs if it has them). Writes the body slots and the springs' history.
void evaluateBodyContacts(System& s) {
  BodyCandidates& candidates = stepWorkspace(s).contacts.bodyCandidates;
  candidates.clear();
  if (stepWorkspace(s).bodyReach.size() != s.bodies.size()) stepWorkspace(s).bodyReach.resize(s.bodies.size());  // allocates when bodies are added
  for (std::uint32_t w = 0; w < s.bodies.size(); ++w) {
    const ConvexPolygon& poly = s.bodies[w].polygon;
    if (poly.count == 0) continue;  // a grip without a jaw: no contacts
    Vec2 lo = poly[0], hi = poly[0];
    for (int v = 1; v < poly.count; ++v) {
      lo.x = std::min(lo.x, poly[v].x); lo.y = std::min(lo.y, poly[v].y);
      hi.x = std::max(hi.x, poly[v].x); hi.y = std::max(hi.y, poly[v].y);
    }
    // The particles that can reach the box while the list holds, in increasing index
    // (contact/body_reach): the same candidates as a test of every particle.
    BodyReach& reach = stepWorkspace(s).bodyReach[w];
    updateBodyReach(stepWorkspace(s).neighbours, s.boundingRadius, lo, hi, &reach);
    for (const std::uint32_t i : reach.particles) {
      const Vec2 x = s.position[i];
      const double r = s.boundingRadius[i];
      if (x.x + r < lo.x || x.x - r > hi.x || x.y + r < lo.y || x.y - r > hi.y) continue;
      candidates.body.push_back(w);
      candidates.particle.push_back(i);
    }
  }
  std::vector<ContactSlot>& slots = stepWorkspace(s).contacts.bodyPairs;
  slots.resize(candidates.size());
  const std::uint32_t evaluation = stepWorkspace(s).sweepRanges.evaluation;
  const PolygonArray& world = s.worldPolygon;
  const std::int64_t n = static_cast<std::int64_t>(candidates.size());
  BodyContact::prepareHistory(s);  // allocates once, at the first evaluation
#pragma omp parallel for schedule(static) if (n >= parallelMinimumHeavyItems()) num_threads(s.threadCount)
  for (std::int64_t kk = 0; kk < n; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    Body& body = s.bodies[candidates.body[k]];  // each (body, particle) is one candidate: no race
    const std::uint32_t q = candidates.particle[k];
    ContactSlot& c = slots[k];
    ContactGeometry g;
    if constexpr (kDebugValidation) c.written = evaluation;
    c.active = intersectConvex(body.polygon, world[q], &g);
    if (!c.active) continue;
    c.area = g.area;
    c.normal = g.normal;
    c.point = g.point;
    BodyContact::evaluate(s, body, q, &c);
  }
  // The slots in the order of the gather by particle: by (particle, slot), so that a particle's
  // body slots are summed in increasing slot index as a sweep over the slots would.
  std::vector<std::uint32_t>& order = stepWorkspace(s).contacts.bodySlotsByParticle;
  order.resize(candidates.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    return candidates.particle[x] < candidates.particle[y] || (candidates.particle[x] == candidates.particle[y] && x < y);
  });
}

// The bodies' reactions, summed in slot order; returns the number of active body slots.
std::size_t sumBodyReactions(System& s) {
  for (Body& w : s.bodies) w.reaction = {};
  const std::vector<ContactSlot>& bodyPairs = stepWorkspace(s).contacts.bodyPairs;
  std::size_t active = 0;
  for (std::size_t k = 0; k < bodyPairs.size(); ++k) {
    const ContactSlot& c = bodyPairs[k];
    if (!c.active) continue;
    ++active;
    s.bodies[stepWorkspace(s).contacts.bodyCandidates.body[k]].reaction -= c.force;
  }
  return active;
}

// Bonds of each particle in increasing bond index (a counting sort, stable in the index),
// entry = 2 k + (0: the particle is the bond's first, 1: its second). Rebuilt when the bonds
// change in number (they only ever break, which the gather checks per bond).
void updateBondIncidence(System& s) {
  BondIncidence& inc = stepWorkspace(s).bondIncidence;
  const std::size_t n = s.particleCount();
  if (inc.bondCount == s.bonds.size() && inc.start.size() == n + 1) return;
  inc.start.assign(n + 1, 0);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    ++inc.start[s.bonds.first[k] + 1];
    ++inc.start[s.bonds.second[k] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) inc.start[i + 1] += inc.start[i];
  inc.entries.resize(2 * s.bonds.size());
  std::vector<std::uint32_t> cursor(inc.start.begin(), inc.start.end() - 1);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    inc.entries[cursor[s.bonds.first[k]]++] = static_cast<std::uint32_t>(2 * k);
    inc.entries[cursor[s.bonds.second[k]]++] = static_cast<std::uint32_t>(2 * k + 1);
  }
  // The first-role entries, in the same order: what the sweep evaluates per particle.
  inc.firstStart.assign(n + 1, 0);
  inc.asFirst.clear();
  inc.asFirst.reserve(s.bonds.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t e = inc.start[i]; e < inc.start[i + 1]; ++e) {
      if ((inc.entries[e] & 1u) == 0) inc.asFirst.push_back(inc.entries[e] >> 1);
    }
    inc.firstStart[i + 1] = static_cast<std::uint32_t>(inc.asFirst.size());
  }
  inc.lowestFirst.resize(n);
  for (std::size_t i = 0; i < n; ++i) inc.lowestFirst[i] = static_cast<std::uint32_t>(i);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    std::uint32_t& lowest = inc.lowestFirst[s.bonds.second[k]];
    lowest = std::min(lowest, s.bonds.first[k]);
  }
  inc.written.assign(s.bonds.size(), 0);
  inc.bondCount = s.bonds.size();
}

}  // namespace

namespace {

// The force pipeline after the placement; with a closing kick h [s], the sweep also kicks each
// particle after its gather (sim/particle_sweep).
void computeForcesAfter(System& s, Placement placement, std::optional<double> closingKick) {
  ++stepWorkspace(s).sweepRanges.evaluation;  // the stamp of every slot this evaluation writes
  updateNeighbourList(s, placement);
  updateBondIncidence(s);
  evaluateBodyContacts(s);    // before the sweep, whose gather adds the body slots
  const std::size_t activeBodyContacts = sumBodyReactions(s);
  sweepParticles(s, closingKick);  // pairs, bonds and the gather (sim/particle_sweep)
  addGripReactions(s);        // what the specimen pulls on the gripped particles (sim/body_control)
  stepWorkspace(s).contacts.activeCount += activeBodyContacts;
}

}  // namespace

void computeForces(System& s) { computeForcesAfter(s, placeParticles<false>(s), std::nullopt); }

void step(System& s) {
  const Placement placement = placeParticles<true>(s);  // half kick, drift, world polygons, travel
  s.time += s.timeStep;
  ++s.stepCount;
  computeForcesAfter(s, placement, 0.5 * s.timeStep);  // the forces at t + dt, then the second half kick
  updateBodyControls(s);      // the bodies' velocities for the next drift (sim/body_control)
}

}  // namespace polycrack

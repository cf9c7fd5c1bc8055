#include "polycrack/sim/step.hpp"

#include <algorithm>
#include <cstdint>

#include "polycrack/force/bond_forces.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/integrate/verlet.hpp"
#include "polycrack/sim/system.hpp"
#include "polycrack/core/parallel.hpp"

namespace polycrack {
namespace {

// Stage "world polygons": reads positions and angles, writes the cached world vertices.
void updateWorldPolygons(System& s) {
  const std::int64_t n = s.particleCount();
#pragma omp parallel for schedule(static) if (n >= kParallelMinimumItems)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    placeShape(s.shape[i], s.position[i], Rotation::fromAngle(s.angle[i]), &s.worldPolygon[i]);
  }
}

// Largest bounding diameter: the linked-cell edge.
double largestDiameter(const System& s) {
  double r = 0.0;
  for (double b : s.boundingRadius) r = std::max(r, b);
  return 2.0 * r;
}

// Velocity of the material point x of particle i [m/s]: v + omega x (x - x_i).
inline Vec2 pointVelocity(const System& s, std::uint32_t i, Vec2 x) {
  return s.velocity[i] + s.angularVelocity[i] * perp(x - s.position[i]);
}

// Stage "contact law": reads the active slots and the kinematics; writes force and torques.
void evaluateParticleContacts(System& s) {
  std::vector<ContactSlot>& slots = s.contacts.particlePairs;
  const std::int64_t n = static_cast<std::int64_t>(slots.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMinimumItems)
  for (std::int64_t kk = 0; kk < n; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    ContactSlot& c = slots[k];
    if (!c.active) continue;
    const std::uint32_t p = s.candidates.first[k], q = s.candidates.second[k];
    const double reducedMass = s.mass[p] * s.mass[q] / (s.mass[p] + s.mass[q]);
    const Vec2 relativeVelocity = pointVelocity(s, q, c.point) - pointVelocity(s, p, c.point);
    const double l = characteristicLength(s.equivalentRadius[p], s.equivalentRadius[q]);
    c.force = contactForce(s.contactLaw, c.area, c.normal, l, reducedMass, relativeVelocity, s.contactLaw.friction);
    c.torqueSecond = cross(c.point - s.position[q], c.force);
    c.torqueFirst = -cross(c.point - s.position[p], c.force);
  }
}

// Stage "walls": candidates by bounding box, clipping, the same contact law with the particle's
// mass and the wall's friction. Writes the wall slots.
void evaluateWallContacts(System& s) {
  WallCandidates& candidates = s.contacts.wallCandidates;
  candidates.clear();
  for (std::uint32_t w = 0; w < s.walls.size(); ++w) {
    const ConvexPolygon& poly = s.walls[w].polygon;
    Vec2 lo = poly[0], hi = poly[0];
    for (int v = 1; v < poly.count; ++v) {
      lo.x = std::min(lo.x, poly[v].x); lo.y = std::min(lo.y, poly[v].y);
      hi.x = std::max(hi.x, poly[v].x); hi.y = std::max(hi.y, poly[v].y);
    }
    for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
      const Vec2 x = s.position[i];
      const double r = s.boundingRadius[i];
      if (x.x + r < lo.x || x.x - r > hi.x || x.y + r < lo.y || x.y - r > hi.y) continue;
      candidates.wall.push_back(w);
      candidates.particle.push_back(i);
    }
  }
  std::vector<ContactSlot>& slots = s.contacts.wallPairs;
  slots.resize(candidates.size());
  const std::int64_t n = static_cast<std::int64_t>(candidates.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMinimumItems)
  for (std::int64_t kk = 0; kk < n; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    const Wall& wall = s.walls[candidates.wall[k]];
    const std::uint32_t q = candidates.particle[k];
    ContactSlot& c = slots[k];
    ContactGeometry g;
    c.active = intersectConvex(wall.polygon, s.worldPolygon[q], &g);
    if (!c.active) continue;
    c.area = g.area;
    c.normal = g.normal;
    c.point = g.point;
    const Vec2 relativeVelocity = pointVelocity(s, q, c.point) - wall.velocity;
    const double l = characteristicLengthWall(s.equivalentRadius[q]);
    c.force = contactForce(s.contactLaw, c.area, c.normal, l, s.mass[q], relativeVelocity, wall.friction);
    c.torqueSecond = cross(c.point - s.position[q], c.force);
    c.torqueFirst = 0.0;
  }
}

// Stage "gather": starts from the external point loads and sums every slot into the particles' force and torque, in slot order (the same
// order for any thread count), and the walls' reactions.
void gather(System& s) {
  std::copy(s.externalForce.begin(), s.externalForce.end(), s.force.begin());
  std::fill(s.torque.begin(), s.torque.end(), 0.0);
  std::size_t active = 0;
  const std::vector<ContactSlot>& pairs = s.contacts.particlePairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const ContactSlot& c = pairs[k];
    if (!c.active) continue;
    ++active;
    const std::uint32_t p = s.candidates.first[k], q = s.candidates.second[k];
    s.force[q] += c.force;
    s.force[p] -= c.force;
    s.torque[q] += c.torqueSecond;
    s.torque[p] += c.torqueFirst;
  }
  for (Wall& w : s.walls) w.reaction = {};
  const std::vector<ContactSlot>& wallPairs = s.contacts.wallPairs;
  for (std::size_t k = 0; k < wallPairs.size(); ++k) {
    const ContactSlot& c = wallPairs[k];
    if (!c.active) continue;
    ++active;
    const std::uint32_t q = s.contacts.wallCandidates.particle[k];
    s.force[q] += c.force;
    s.torque[q] += c.torqueSecond;
    s.walls[s.contacts.wallCandidates.wall[k]].reaction -= c.force;
  }
  const BondArrays& b = s.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    s.force[b.first[k]] += b.forceOnFirst[k];
    s.force[b.second[k]] -= b.forceOnFirst[k];
    s.torque[b.first[k]] += b.torqueFirst[k];
    s.torque[b.second[k]] += b.torqueSecond[k];
  }
  s.contacts.activeCount = active;
}

}  // namespace

void computeForces(System& s) {
  if (s.separationCache.size() != s.particleCount()) s.separationCache.resize(s.particleCount());
  updateWorldPolygons(s);
  findCandidatePairs(s.position, s.boundingRadius, largestDiameter(s), &s.cells, &s.candidates);
  narrowPhase(s.worldPolygon, s.position, s.candidates, &s.separationCache, &s.contacts.particlePairs,
              &s.pairMemoryScratch, &s.narrowPhaseStatistics);
  evaluateParticleContacts(s);
  evaluateWallContacts(s);
  evaluateBonds(s);
  gather(s);
}

void step(System& s) {
  halfKick(s);
  drift(s);
  s.time += s.timeStep;
  ++s.stepCount;
  computeForces(s);
  halfKick(s);
}

}  // namespace polycrack

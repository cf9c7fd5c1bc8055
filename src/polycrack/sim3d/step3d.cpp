#include "polycrack/sim3d/step3d.hpp"

#include <algorithm>
#include <cstddef>

#include "polycrack/core/parallel.hpp"
#include "polycrack/integrate/rigid_rotation.hpp"

namespace polycrack {
namespace {

RigidBodyArrays rigidArrays(System3D& s) {
  System3DState& x = s.state;
  return {x.position.data(),    x.velocity.data(),
          x.orientation.data(), x.rotationMomentum.data(),
          x.force.data(),       x.torque.data(),
          s.constants.inverseMass.data(), s.constants.inversePrincipalInertia.data()};
}

long itemCount(std::size_t n) { return static_cast<long>(n); }

// The particle's world polyhedron and angular velocity w = q (I^-1 L_b) q*.
void placeParticle(System3D& s, std::size_t i) {
  const System3DState& x = s.state;
  const Quaternion& q = x.orientation[i];
  placeShape(s.constants.shape[i], x.position[i], toMatrix(q), &s.workspace.world[i]);
  const Vec3 lb = bodyAngularMomentum(q, x.rotationMomentum[i]);
  const Vec3 inv = s.constants.inversePrincipalInertia[i];
  s.workspace.angularVelocity[i] = rotate(q, {inv.x * lb.x, inv.y * lb.y, inv.z * lb.z});
}

void contactOfPair(System3D& s, std::size_t k, PolyhedronOverlapScratch* scratch) {
  Step3DWorkspace& w = s.workspace;
  const System3DConstants& c = s.constants;
  const NeighbourPair3D pair = w.list.pairs[k];
  ContactSlot3D& slot = w.pairSlot[k];
  PolyhedronOverlap overlap;
  if (!narrowPhase3D(w.world[pair.first], w.world[pair.second], &w.list.memory[k], scratch, &overlap, nullptr)) {
    slot.active = 0;
    return;
  }
  const std::size_t i = pair.first, j = pair.second;
  const BodyMotion3D a{s.state.position[i], s.state.velocity[i], w.angularVelocity[i]};
  const BodyMotion3D b{s.state.position[j], s.state.velocity[j], w.angularVelocity[j]};
  const double reducedMass = c.mass[i] * c.mass[j] / (c.mass[i] + c.mass[j]);
  const System3DParameters& p = c.parameters;
  ContactLaw3D law = p.contact;
  law.shearStiffness = 0.0;  // particles: the paper's viscous, Coulomb-capped tangential law
  slot.force = contactPair3D(law, overlap.volume, overlap.centroid, overlap.normal,
                             characteristicLength3D(c.equivalentRadius[i], c.equivalentRadius[j]), reducedMass, a, b,
                             p.friction, s.state.timeStep, nullptr);
  slot.volume = overlap.volume;
  slot.active = 1;
}

// Whether the sphere (centre q, radius r) reaches the box [lo, hi].
bool sphereReachesBox(Vec3 q, double r, Vec3 lo, Vec3 hi) {
  const Vec3 nearest{std::clamp(q.x, lo.x, hi.x), std::clamp(q.y, lo.y, hi.y), std::clamp(q.z, lo.z, hi.z)};
  return lengthSquared(q - nearest) < r * r;
}

void contactOfBody(System3D& s, std::size_t body, std::size_t i, PolyhedronOverlapScratch* scratch) {
  Step3DWorkspace& w = s.workspace;
  const System3DConstants& c = s.constants;
  const std::size_t n = s.particleCount();
  const std::size_t at = body * n + i;
  BodySlot3D& slot = w.bodySlot[at];
  const RigBody3DSpec& spec = c.bodySpec[body];
  const Vec3 bodyPosition = s.state.bodies[body].position;
  PolyhedronOverlap overlap;
  if (!sphereReachesBox(s.state.position[i], w.boundingRadius[i], spec.lo + bodyPosition, spec.hi + bodyPosition)) {
    w.bodyMemory[at].state = PairMemory3D::kNone;
    slot.active = 0;
    return;
  }
  if (!narrowPhase3D(w.world[i], w.bodyWorld[body], &w.bodyMemory[at], scratch, &overlap, nullptr)) {
    slot.active = 0;
    return;
  }
  const BodyMotion3D particle{s.state.position[i], s.state.velocity[i], w.angularVelocity[i]};
  slot.force = bodyContact3D(spec.law, overlap.volume, overlap.centroid, overlap.normal,
                             characteristicLengthBody3D(c.equivalentRadius[i]), c.mass[i], particle,
                             s.state.bodies[body].velocity, spec.friction, s.state.timeStep,
                             &s.state.bodySpring[at], &slot.torque);
  slot.volume = overlap.volume;
  slot.active = 1;
}

void forceOfBond(System3D& s, std::size_t k) {
  Step3DWorkspace& w = s.workspace;
  const System3DConstants& c = s.constants;
  const System3DState& x = s.state;
  if (x.bondBroken[k]) {
    w.bondBreaking[k] = 0;
    w.bondSlot[k] = {};
    return;
  }
  const std::size_t i = c.bondFirst[k], j = c.bondSecond[k];
  const BondEnd3D a{x.position[i], x.orientation[i], x.velocity[i], w.angularVelocity[i]};
  const BondEnd3D b{x.position[j], x.orientation[j], x.velocity[j], w.angularVelocity[j]};
  BondDeformation3D deformation;
  const System3DParameters& p = c.parameters;
  evaluateBond3D(c.bondRest[k], p.bondDamping, a, b, &w.bondSlot[k], &deformation);
  bool breaks = false;
  if (p.bondFailure == BondFailure::Surface) {
    // the surface on the face's resultants; a softening bond carries (1 - d) of the intact one's
    // forces, and breaks once it counts as broken (force/bond_failure_surface bondCountsAsBroken)
    const BondSurface3D& surface = c.bondSurface[k];
    BondFailureState& failure = s.state.bondFailure[k];
    const double damage = updateBondFailure(c.surface, surface.softening, bondFaceStrains3D(surface, deformation), failure);
    breaks = bondCountsAsBroken(failure, c.surface);
    if (!breaks && damage > 0.0) scaleBondForces3D(1.0 - damage, &w.bondSlot[k]);
  } else {
    breaks = bondReachesBreakRule3D(deformation, p.bondStrainLimit, p.bondRotationLimit, p.bondTwistLimit);
  }
  w.bondBreaking[k] = breaks ? 1 : 0;
  if (breaks) w.bondSlot[k] = {};
}

// The sums of particle i's slots, in the order of a sequential sweep.
void gatherParticle(System3D& s, std::size_t i) {
  const Step3DWorkspace& w = s.workspace;
  const System3DConstants& c = s.constants;
  Vec3 force, torque;
  for (std::uint32_t k = w.list.firstStart[i]; k < w.list.firstStart[i + 1]; ++k) {
    const ContactSlot3D& slot = w.pairSlot[k];
    if (!slot.active) continue;
    force -= slot.force.forceOnB;
    torque += slot.force.torqueOnA;
  }
  for (std::uint32_t m = w.list.secondStart[i]; m < w.list.secondStart[i + 1]; ++m) {
    const ContactSlot3D& slot = w.pairSlot[w.list.asSecond[m]];
    if (!slot.active) continue;
    force += slot.force.forceOnB;
    torque += slot.force.torqueOnB;
  }
  const std::size_t n = s.particleCount();
  for (std::size_t body = 0; body < c.bodySpec.size(); ++body) {
    const BodySlot3D& slot = w.bodySlot[body * n + i];
    if (!slot.active) continue;
    force += slot.force;
    torque += slot.torque;
  }
  for (std::uint32_t m = c.bondStart[i]; m < c.bondStart[i + 1]; ++m) {
    const std::uint32_t k = c.bondOfParticle[m];
    const BondForces3D& f = w.bondSlot[k];
    if (c.bondFirst[k] == i) {
      force -= f.forceOnJ;
      torque += f.torqueOnI;
    } else {
      force += f.forceOnJ;
      torque += f.torqueOnJ;
    }
  }
  s.state.force[i] = force;
  s.state.torque[i] = torque;
}

// The grips' particles at their grip: x_i = position + offset, v_i = the grip's velocity, no spin.
void followGrips(System3D& s) {
  System3DState& x = s.state;
  const std::vector<RigBody3DSpec>& specs = s.constants.bodySpec;
  for (std::size_t b = 0; b < specs.size(); ++b) {
    const RigBody3DState& body = x.bodies[b];
    for (std::size_t k = 0; k < specs[b].gripped.size(); ++k) {
      const std::uint32_t i = specs[b].gripped[k];
      x.position[i] = body.position + specs[b].gripOffset[k];
      x.velocity[i] = body.velocity;
      x.rotationMomentum[i] = {0.0, 0.0, 0.0, 0.0};
    }
  }
}

}  // namespace

void computeForces3D(System3D& s) {
  System3DState& x = s.state;
  Step3DWorkspace& w = s.workspace;
  const System3DConstants& c = s.constants;
  const long n = itemCount(s.particleCount());
  [[maybe_unused]] const long heavy = parallelMinimumHeavyItems();
  const int threads = s.threadCount;
#pragma omp parallel for schedule(static) if (n >= heavy) num_threads(threads)
  for (long i = 0; i < n; ++i) placeParticle(s, static_cast<std::size_t>(i));
  for (std::size_t b = 0; b < c.bodySpec.size(); ++b) {
    const RigBody3DSpec& spec = c.bodySpec[b];
    ConvexPolyhedron& box = w.bodyWorld[b];
    box = makeBox(spec.lo + x.bodies[b].position, spec.hi + x.bodies[b].position);
    updateBoundingSphere(&box);
  }
  if (neighbourList3DIsStale(w.list, x.position.data(), s.particleCount())) {
    buildNeighbourList3D(x.position.data(), w.boundingRadius.data(), s.particleCount(), w.list.skin, &w.list);
  }
  w.pairSlot.resize(w.list.pairs.size());
  const long pairs = itemCount(w.list.pairs.size());
  const long bodies = itemCount(c.bodySpec.size());
  const long bonds = itemCount(c.bondRest.size());
  if (w.scratch.size() < static_cast<std::size_t>(threads)) w.scratch.resize(static_cast<std::size_t>(threads));
#pragma omp parallel if (pairs + n * bodies + bonds >= heavy) num_threads(threads)
  {
    PolyhedronOverlapScratch* scratch = &w.scratch[static_cast<std::size_t>(threadNumber())];
#pragma omp for schedule(static) nowait
    for (long k = 0; k < pairs; ++k) contactOfPair(s, static_cast<std::size_t>(k), scratch);
#pragma omp for schedule(static) nowait
    for (long m = 0; m < n * bodies; ++m) {
      contactOfBody(s, static_cast<std::size_t>(m / n), static_cast<std::size_t>(m % n), scratch);
    }
#pragma omp for schedule(static)
    for (long k = 0; k < bonds; ++k) forceOfBond(s, static_cast<std::size_t>(k));
  }
  // the breaks of this evaluation, in bond order
  for (std::size_t k = 0; k < c.bondRest.size(); ++k) {
    if (!w.bondBreaking[k]) continue;
    x.bondBroken[k] = 1;
    x.breaks.push_back({static_cast<std::uint32_t>(k), x.step, x.time});
  }
#pragma omp parallel for schedule(static) if (n >= heavy) num_threads(threads)
  for (long i = 0; i < n; ++i) gatherParticle(s, static_cast<std::size_t>(i));
  // the bodies' reactions: minus the forces on the particles, in particle order
  std::int64_t active = 0, activeBodies = 0;
  for (const ContactSlot3D& slot : w.pairSlot) active += slot.active;
  for (std::size_t b = 0; b < c.bodySpec.size(); ++b) {
    Vec3 reaction;
    for (long i = 0; i < n; ++i) {
      const BodySlot3D& slot = w.bodySlot[b * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)];
      if (!slot.active) continue;
      reaction -= slot.force;
      ++activeBodies;
    }
    // a grip carries what the specimen exerts on its particles (their contacts with it cancel)
    for (std::uint32_t i : c.bodySpec[b].gripped) reaction += x.force[i];
    x.bodies[b].reaction = reaction;
  }
  w.activeContacts = active;
  w.activeBodyContacts = activeBodies;
  w.forcesValid = true;
}

void updateRigBodyControls3D(System3D& s) {
  const std::vector<RigBody3DSpec>& specs = s.constants.bodySpec;
  std::vector<RigBody3DState>& bodies = s.state.bodies;
  for (std::size_t b = 0; b < specs.size(); ++b) {
    const RigBody3DSpec& spec = specs[b];
    if (spec.control != RigControl3D::Servo) continue;
    RigBody3DState& body = bodies[b];
    const std::int32_t follow = spec.servo.follow;
    const std::size_t leader = static_cast<std::size_t>(follow);
    const double leaderForce = follow >= 0 ? -dot(bodies[leader].reaction, specs[leader].axis) : 0.0;
    const double speed = servoSpeed(spec.servo, -dot(body.reaction, spec.axis), leaderForce, s.state.timeStep,
                                    &body.filteredForce, &body.filteredFollowForce);
    body.velocity = speed * spec.axis;
    for (std::uint32_t i : spec.gripped) s.state.velocity[i] = body.velocity;
  }
}

void step3D(System3D& s) {
  if (!s.workspace.forcesValid) computeForces3D(s);
  System3DState& x = s.state;
  const RigidBodyArrays arrays = rigidArrays(s);
  const double dt = x.timeStep;
  const Vec3 gravity = s.constants.parameters.gravity;
  const long n = itemCount(s.particleCount());
  [[maybe_unused]] const long light = parallelMinimumItems();
  [[maybe_unused]] const int threads = s.threadCount;
#pragma omp parallel for schedule(static) if (n >= light) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    rigidHalfKickAndDrift(arrays, static_cast<std::size_t>(i), static_cast<std::size_t>(i) + 1, dt, gravity);
  }
  for (RigBody3DState& b : x.bodies) b.position += dt * b.velocity;
  followGrips(s);
  ++x.step;
  x.time += dt;
  computeForces3D(s);
#pragma omp parallel for schedule(static) if (n >= light) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    rigidHalfKick(arrays, static_cast<std::size_t>(i), static_cast<std::size_t>(i) + 1, dt, gravity);
  }
  updateRigBodyControls3D(s);
}

}  // namespace polycrack

#include "polycrack/sim/system_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "polycrack/core/state_archive.hpp"
#include "polycrack/force/contact_kinds.hpp"
#include "polycrack/geometry/polygon_visit.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/step_workspace.hpp"

namespace polycrack {
namespace {

constexpr std::uint32_t kSystemTag = sectionTag("SYST");

// A contact slot: the flag, and the geometry and force when active (an inactive slot's other
// fields are never read: the narrow phase rewrites them before they are used; a load resets them).
template <class Archive, class Slot>
void visitSlot(Archive& a, Slot& c) {
  a.value("active", c.active);
  if (!c.active) {
    if constexpr (Archive::kLoading) c = ContactSlot{};
    return;
  }
  a.value("area", c.area);
  a.value("normal", c.normal);
  a.value("point", c.point);
  a.value("force", c.force);
  a.value("torque first", c.torqueFirst);
  a.value("torque second", c.torqueSecond);
}

void checkIndices(const LoadArchive& a, const std::vector<std::uint32_t>& v, std::size_t limit, const char* name) {
  for (std::uint32_t x : v) {
    if (x >= limit) a.fail(std::string(name) + " holds an index out of range");
  }
}

// S: SystemState or const SystemState.
template <class Archive, class S>
void visitSystemState(Archive& a, S& s) {
  const std::size_t n = s.particleCount(), bonds = s.bonds.size(), bodies = s.bodies.size();
  a.fixed("particle count", std::uint64_t{n}, "particle count differs from the regenerated specimen's " + std::to_string(n));
  a.fixed("bond count", std::uint64_t{bonds}, "bond count differs from the regenerated specimen's " + std::to_string(bonds));
  a.fixed("body count", std::uint64_t{bodies}, "body count differs from the test's " + std::to_string(bodies));
  // particles
  a.array("position", s.position, n);
  a.array("velocity", s.velocity, n);
  a.array("angle", s.angle, n);
  a.array("angular velocity", s.angularVelocity, n);
  a.array("external force", s.externalForce, n);
  a.array("force", s.force, n);
  a.array("torque", s.torque, n);
  // bodies
  a.each("bodies", s.bodies, [=](auto& a, auto& w) {
    a.nested("polygon", w.polygon, [](auto& a, auto& p) { visitPolygon(a, p, "a body polygon has too many vertices"); });
    a.value("velocity", w.velocity);
    a.value("friction", w.friction);
    a.value("shear stiffness", w.shearStiffness);
    a.value("displacement", w.displacement);
    a.value("reaction", w.reaction);
    // The rig's control: the kind and the grip are fixed by the test (checked on loading); the
    // prescribed velocity (an experiment may change it between rows, e.g. the biaxial test starts
    // its axial platen once the confinement is reached) and the servo's two filtered forces (its
    // own and its leader's) are state.
    a.fixed("control kind", static_cast<std::uint32_t>(w.control.kind),
            "body '" + w.name + "' has another control than the test's " + bodyControlName(w.control.kind));
    a.value("control velocity", w.control.velocity);
    a.value("servo filtered force", w.control.servo.filteredForce);
    a.value("servo filtered follow force", w.control.servo.filteredFollowForce);
    a.fixed("gripped count", std::uint64_t{w.gripped.size()},
            "body '" + w.name + "' grips another number of particles than the test's " + std::to_string(w.gripped.size()));
    a.records(BodyContact::kHistoryField, w.shearHistory, 16 + 16 + 8, Archive::kAnyCount, "", [](auto& a, auto& h) {
      a.value("before", h.before.elongation);
      a.value("after", h.after.elongation);
      a.value("step", h.step);
    });
    if constexpr (Archive::kLoading) {
      if (w.shearHistory.size() != 0 && w.shearHistory.size() != n) a.fail("a body's tangential springs are not one per particle");
    }
  });
  // bonds and breaks
  a.array("bond broken flags", s.bonds.broken, bonds);
  if constexpr (Archive::kLoading) {
    for (std::uint8_t b : s.bonds.broken) {
      if (b > 1) a.fail("a bond's broken flag is neither 0 nor 1");
    }
    s.bonds.justBroken.assign(bonds, 0);
    s.bonds.breakEnergy.assign(bonds, 0.0);
    s.bonds.breakForce.assign(bonds, Vec2{});
  }
  a.array("bond strain", s.bonds.strain, bonds);
  a.array("bond force", s.bonds.forceOnFirst, bonds);
  a.array("bond torque first", s.bonds.torqueFirst, bonds);
  a.array("bond torque second", s.bonds.torqueSecond, bonds);
  // the bond kind's own state (force/bond_kind.hpp kStateColumns per bond): its columns, where the
  // kind has any (none for bars and beams, whose checkpoints hold no such array)
  if (!s.bonds.lawState.empty()) a.array("bond law state", s.bonds.lawState, s.bonds.lawState.size());
  a.records("breaks", s.breaks, 4 + 8 * 12, Archive::kAnyCount, "", [=](auto& a, auto& b) {
    a.value("bond", b.bond);
    if constexpr (Archive::kLoading) {
      if (b.bond >= bonds) a.fail("a break record names a bond out of range");
    }
    a.value("step", b.step);
    a.value("time", b.time);
    a.value("midpoint", b.midpoint);
    a.value("angle", b.angle);
    a.value("strain", b.strain);
    a.value("load", b.load);
    a.value("energy", b.energy);
    a.value("force", b.force);
    a.value("chord", b.chord);
  });
  // clock
  a.value("time step", s.timeStep);
  a.value("time", s.time);
  a.value("step count", s.stepCount);
}

template <class Archive, class S>
void visitStepWorkspace(Archive& a, S& s) {
  const std::size_t n = s.particleCount(), bodies = s.bodies.size();
  // the last force evaluation: candidates and contact slots (read by analysis between steps)
  a.array("candidate first", stepWorkspace(s).candidates.first);
  a.array("candidate pairs", stepWorkspace(s).candidates.second, stepWorkspace(s).candidates.first.size());
  if constexpr (Archive::kLoading) {
    checkIndices(a, stepWorkspace(s).candidates.first, n, "candidate pairs");
    checkIndices(a, stepWorkspace(s).candidates.second, n, "candidate pairs");
  }
  a.records(ParticleContact::kSlotsField, stepWorkspace(s).contacts.particlePairs, 1, stepWorkspace(s).candidates.size(),
            "particle contacts: slot count differs from the candidate count", [](auto& a, auto& c) { visitSlot(a, c); });
  a.array("body candidate body", stepWorkspace(s).contacts.bodyCandidates.body);
  a.array("body candidates", stepWorkspace(s).contacts.bodyCandidates.particle, stepWorkspace(s).contacts.bodyCandidates.body.size());
  if constexpr (Archive::kLoading) {
    checkIndices(a, stepWorkspace(s).contacts.bodyCandidates.body, bodies, "body candidates");
    checkIndices(a, stepWorkspace(s).contacts.bodyCandidates.particle, n, "body candidates");
  }
  a.records(BodyContact::kSlotsField, stepWorkspace(s).contacts.bodyPairs, 1, stepWorkspace(s).contacts.bodyCandidates.size(),
            "body contacts: slot count differs from the candidate count", [](auto& a, auto& c) { visitSlot(a, c); });
  a.value("active contacts", stepWorkspace(s).contacts.activeCount);
  // pair memory, one record per candidate: the separating direction, or for a pair that
  // overlapped its packed crossing edges (-1: none known), and the clearance, which decide how
  // the next step computes its overlap and which pairs or checks it skips.
  bool memoryAligned = stepWorkspace(s).pairMemory.size() == stepWorkspace(s).candidates.size();
  if constexpr (Archive::kLoading) stepWorkspace(s).pairMemory.assign(stepWorkspace(s).candidates.size(), PairMemory{});
  a.value("pair memory aligned", memoryAligned);
  if (memoryAligned) {
    a.each(ParticleContact::kMemoryField, stepWorkspace(s).pairMemory, [](auto& a, auto& m) {
      bool overlapped = m.overlapped();
      a.value("overlapped", overlapped);
      if (overlapped) {
        if constexpr (Archive::kLoading) m.markOverlapped();
        a.value("crossing edges", m.direction.y);
        if constexpr (Archive::kLoading) {
          CrossingEdges e;  // normalised: a packing reads as its edges, anything else as none known
          if (m.crossings(&e)) {
            m.markOverlapped(e);
          } else {
            m.markOverlapped();
          }
        }
      } else {
        a.value("direction", m.direction);
      }
      a.value("clearance", m.clearance);
      if constexpr (Archive::kLoading) {
        if (!std::isfinite(m.clearance)) a.fail("a pair's clearance is not finite");
      }
    });
  }
  // The neighbour list's build positions: resume rebuilds the same list from them, so that it
  // holds the same pairs and goes stale at the same step as in the run without interruption
  // (the forces do not depend on it; the saved candidates and slots do). A load reads them
  // aside and rebuilds the list from them at once (checked against the candidates read).
  bool listValid = stepWorkspace(s).neighbours.valid;
  a.value("neighbour list valid", listValid);
  if (listValid) {
    std::vector<Vec2> loadedPosition;
    auto& referencePosition = [&]() -> auto& {
      if constexpr (Archive::kLoading) return loadedPosition;
      else return stepWorkspace(s).neighbours.referencePosition;
    }();
    std::int64_t builds = stepWorkspace(s).neighbours.builds;
    a.array("neighbour list positions", referencePosition, n);
    a.value("neighbour list builds", builds);
    if constexpr (Archive::kLoading) {
      for (const Vec2& x : referencePosition) {
        if (!std::isfinite(x.x) || !std::isfinite(x.y)) a.fail("a neighbour list position is not finite");
      }
      // The list was valid at the last evaluation: no particle is more than skin / 2 from its
      // build position (step.cpp's staleness rule).
      NeighbourList& list = stepWorkspace(s).neighbours;
      list.skin = neighbourSkin(s.boundingRadius);
      list.referencePosition = referencePosition;
      list.valid = true;
      if (neighbourListIsStale(list, s.position, s.threadCount)) a.fail("the neighbour list's build positions are stale");
      list.valid = false;
      const CandidatePairs saved = stepWorkspace(s).candidates;
      buildNeighbourList(referencePosition, s.boundingRadius, list.skin, &list, &stepWorkspace(s).candidates, &stepWorkspace(s).pairMemory);
      if (stepWorkspace(s).candidates.first != saved.first || stepWorkspace(s).candidates.second != saved.second) {
        a.fail("the candidate pairs are not those of the neighbour list's build positions");
      }
      // The build sorts into the other of its two buffers (contact/neighbour_list): both now hold
      // the same pairs and memory, and the loaded ones go back to the buffers they were read into.
      std::swap(list.previous.first, stepWorkspace(s).candidates.first);
      std::swap(list.previous.second, stepWorkspace(s).candidates.second);
      std::swap(list.previousMemory, stepWorkspace(s).pairMemory);
      list.builds = builds;
    }
  } else if constexpr (Archive::kLoading) {
    stepWorkspace(s).neighbours.valid = false;  // rebuilt at the first force evaluation
  }
  // the particles' travel, against which the clearances hold (the positions and angles of its
  // last update are those of the last evaluation: the state's own)
  bool travelKnown = stepWorkspace(s).travel.travel.size() == n;
  a.value("travel known", travelKnown);
  if constexpr (Archive::kLoading) {
    // emptied in place (the buffers stay); body reach is derived from the list's build
    // positions: selected afresh (contact/body_reach)
    stepWorkspace(s).travel.travel.clear();
    stepWorkspace(s).travel.lastPosition.clear();
    stepWorkspace(s).travel.lastAngle.clear();
    stepWorkspace(s).bodyReach.clear();
  }
  if (travelKnown) {
    a.array("particle travel", stepWorkspace(s).travel.travel, n);
    if constexpr (Archive::kLoading) {
      for (double t : stepWorkspace(s).travel.travel) {
        if (!(t >= 0.0 && t <= std::numeric_limits<double>::max())) a.fail("a particle's travel is not finite");
      }
      stepWorkspace(s).travel.lastPosition = s.position;
      stepWorkspace(s).travel.lastAngle = s.angle;
    }
  }
  a.value("separated by clearance", stepWorkspace(s).narrowPhaseStatistics.separatedByClearance);
  a.value("separated by circle", stepWorkspace(s).narrowPhaseStatistics.separatedByCircle);
  a.value("separated by vector", stepWorkspace(s).narrowPhaseStatistics.separatedByVector);
  a.value("separated by axis", stepWorkspace(s).narrowPhaseStatistics.separatedByAxis);
  a.value("clipped", stepWorkspace(s).narrowPhaseStatistics.clipped);
  a.value("remembered crossings", stepWorkspace(s).narrowPhaseStatistics.rememberedCrossings);
}

template <class Archive>
void visitSystemConstants(Archive& a, const System& s) {
  static_assert(!Archive::kLoading, "the constants are rebuilt from the specimen and the parameters, never loaded");
  a.value("particle count", std::uint64_t{s.particleCount()});
  a.value("bond count", std::uint64_t{s.bonds.size()});
  a.array("initial position", s.initialPosition);
  a.array("mass", s.mass);
  a.array("inverse inertia", s.inverseInertia);
  a.array("bounding radius", s.boundingRadius);
  a.each("shape", s.shape, [](auto& a, const ParticleShape& shape) {
    a.nested("local", shape.local, [](auto& a, const ConvexPolygon& p) { visitPolygon(a, p, ""); });
  });
  a.array("bond first", s.bonds.first);
  a.array("bond second", s.bonds.second);
  a.array("bond rest length", s.bonds.restLength);
  a.array("bond axial stiffness", s.bonds.axialStiffness);
  a.array("bond bending stiffness", s.bonds.bendingStiffness);
  a.array("bond shear parameter", s.bonds.shearParameter);
  a.value("thickness", s.thickness);
  a.value("gravity", s.gravity);
  a.value("contact stiffness", s.contactLaw.stiffness);
  a.value("contact normal damping", s.contactLaw.normalDamping);
  a.value("contact tangential damping", s.contactLaw.tangentialDamping);
  a.value("contact friction", s.contactLaw.friction);
  a.value("bond model", static_cast<std::uint32_t>(s.bondLaw.model));
  a.value("bond max strain", s.bondLaw.maxStrain);
  a.value("bond max rotation", s.bondLaw.maxRotation);
  a.value("bond damping", s.bondLaw.damping);
  // The failure surface's constants, only where it is selected, so that the paper's rule has the
  // fingerprint of a law without them.
  if (s.bondLaw.failure != BondFailure::Paper || !a.fingerprinting()) {
    const BondFailureConstants& c = s.bondLaw.surface;
    a.value("bond failure", static_cast<std::uint32_t>(s.bondLaw.failure));
    a.value("bond surface tensile strength", c.tensileStrength);
    a.value("bond surface fracture energy", c.fractureEnergy);
    a.value("bond surface friction slope", c.frictionSlope);
    a.value("bond surface stiffness ratio", c.stiffnessRatio);
    a.value("bond surface broken residual", c.brokenResidual);
    a.value("bond surface inverse tensile strength", c.inverseTensileStrength);
    a.value("bond surface inverse shear strength", c.inverseShearStrength);
    a.value("bond surface inverse compressive strength", c.inverseCompressiveStrength);
  }
  // The mesostructure's per-bond strengths and phases, only where they are not the uniform
  // lattice's, so that a homogeneous specimen has the fingerprint of one without them.
  const bool uniformStrength = std::all_of(s.bonds.strengthFactor.begin(), s.bonds.strengthFactor.end(),
                                           [](double f) { return f == 1.0; });
  if (!uniformStrength || !a.fingerprinting()) a.array("bond strength factor", s.bonds.strengthFactor);
  if (!s.phase.empty() || !a.fingerprinting()) {
    a.array("phase", s.phase);
    a.array("bond phase pair", s.bonds.phasePair);
  }
  if (a.fingerprinting()) return;
  // Rebuilt from the above (model/system.cpp addParticle, specimen/bond_topology) or from the
  // test's configuration (the rig's bodies): compared, not hashed.
  a.array("inverse mass", s.inverseMass);
  a.array("equivalent radius", s.equivalentRadius);
  a.each("shape", s.shape, [](auto& a, const ParticleShape& shape) {
    a.value("area", shape.area);
    a.value("polar moment", shape.polarMoment);
    a.value("bounding radius", shape.boundingRadius);
  });
  for (std::size_t i = 0; i < s.localPolygon.size(); ++i) {
    const PolygonView p = s.localPolygon[i];
    for (int v = 0; v < p.count; ++v) a.value("local polygon", p.vertices[v]);
  }
  a.array("bond shared edge length", s.bonds.sharedEdgeLength);
  a.array("bond rest chord direction", s.bonds.restChordDirection);
  a.array("bond reduced mass", s.bonds.reducedMass);
  a.array("bond law constants", s.bonds.lawConstants);  // the kind's own (empty for bars and beams)
  a.value("contact thickness", s.contactLaw.thickness);
  a.value("bond beam theory", static_cast<std::uint32_t>(s.bondLaw.beamTheory));  // in the shear parameters
  a.each("bodies", s.bodies, [](auto& a, const Body& w) {
    a.value("name", w.name);
    a.value("axis", w.axis);
    a.value("control kind", static_cast<std::uint32_t>(w.control.kind));
    a.value("servo target force", w.control.servo.targetForce);
    a.value("servo follow", static_cast<std::uint32_t>(w.control.servo.follow));
    a.value("servo follow ratio", w.control.servo.followRatio);
    a.value("servo gain", w.control.servo.gain);
    a.value("servo max speed", w.control.servo.maxSpeed);
    a.value("servo filter time", w.control.servo.filterTime);
    a.array("gripped", w.gripped);
  });
}

}  // namespace

void saveSystemState(BinaryWriter& out, const System& s) {
  const std::size_t section = out.beginSection(kSystemTag);
  SaveArchive archive(&out);
  visitSystemState(archive, static_cast<const SystemState&>(s));
  visitStepWorkspace(archive, s);
  out.endSection(section);
}

void loadSystemState(BinaryReader& outer, System& s) {
  BinaryReader in = outer.section(kSystemTag, "SYST");
  LoadArchive archive(&in);
  visitSystemState(archive, static_cast<SystemState&>(s));
  visitStepWorkspace(archive, s);
  in.expectEnd();
  // Derived: the world polygons, exactly as the step's "world polygons" stage computes them.
  const std::size_t n = s.particleCount();
  if (s.worldPolygon.size() != n || s.localPolygon.size() != n) {
    s.worldPolygon.clear();
    s.localPolygon.clear();
    for (const ParticleShape& shape : s.shape) {
      s.worldPolygon.push_back(shape.local);
      s.localPolygon.push_back(shape.local);
    }
  }
  updateWorldPolygons(s);
}

std::uint64_t systemFingerprint(const System& s) {
  return fingerprintOf(s, [](auto& a, const System& system) { visitSystemConstants(a, system); });
}

std::optional<FieldDifference> firstStateDifference(const SystemState& a, const SystemState& b) {
  return firstDifference(a, b, [](auto& archive, const SystemState& s) { visitSystemState(archive, s); });
}

std::optional<FieldDifference> firstWorkspaceDifference(const System& a, const System& b) {
  return firstDifference(a, b, [](auto& archive, const System& s) { visitStepWorkspace(archive, s); });
}

std::optional<FieldDifference> firstConstantDifference(const System& a, const System& b) {
  return firstDifference(a, b, [](auto& archive, const System& s) { visitSystemConstants(archive, s); });
}

}  // namespace polycrack

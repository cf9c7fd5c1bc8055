#include "polycrack/sim3d/system3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "polycrack/core/parallel.hpp"
#include "polycrack/core/principal_axes.hpp"
#include "polycrack/force/strength_scatter.hpp"
#include "polycrack/force3d/stiffness_rows3d.hpp"
#include "polycrack/specimen3d/cells.hpp"

namespace polycrack {
namespace {

ConvexPolyhedron boxAbout(const RigBody3DSpec& spec, Vec3 position) {
  ConvexPolyhedron box = makeBox(spec.lo + position, spec.hi + position);
  updateBoundingSphere(&box);
  return box;
}

// S: System3DState or its const.
template <class Archive, class S>
void visitState(Archive& a, S& s, std::size_t bondCount, const std::vector<RigBody3DSpec>& bodySpec, bool surface) {
  const std::size_t bodyCount = bodySpec.size();
  const std::size_t n = s.position.size();
  a.fixed("particle count", std::uint64_t{n}, "particle count differs from the System's " + std::to_string(n));
  a.fixed("bond count", std::uint64_t{bondCount}, "bond count differs from the System's " + std::to_string(bondCount));
  a.fixed("body count", std::uint64_t{bodyCount}, "body count differs from the System's " + std::to_string(bodyCount));
  a.array("position", s.position, n);
  a.array("velocity", s.velocity, n);
  a.array("orientation", s.orientation, n);
  a.array("rotation momentum", s.rotationMomentum, n);
  a.array("force", s.force, n);
  a.array("torque", s.torque, n);
  a.array("bond broken", s.bondBroken, bondCount);
  a.records("breaks", s.breaks, 20, Archive::kAnyCount, "", [](auto& a, auto& b) {
    a.value("bond", b.bond);
    a.value("step", b.step);
    a.value("time", b.time);
  });
  if constexpr (Archive::kLoading) {
    for (const BondBreak3D& b : s.breaks) {
      if (b.bond >= bondCount) a.fail("a break names a bond out of range");
    }
  }
  // the failure surface's history of each bond, under the surface only
  if (surface) {
    a.records("bond failure", s.bondFailure, 16, bondCount, "the bonds' failure states have the wrong count",
              [](auto& a, auto& f) {
                a.value("damage", f.damage);
                a.value("max loading ratio", f.maxLoadingRatio);
                if constexpr (Archive::kLoading) {
                  if (!(f.damage >= 0.0 && f.damage <= 1.0 && f.maxLoadingRatio >= 1.0)) {
                    a.fail("a bond's failure state is out of range");
                  }
                }
              });
  }
  std::size_t body = 0;
  a.each("bodies", s.bodies, [&](auto& a, auto& b) {
    a.value("position", b.position);
    a.value("velocity", b.velocity);
    a.value("reaction", b.reaction);
    // a servo's filters, of servo bodies only (a body at a prescribed velocity has none)
    if (bodySpec[body++].control == RigControl3D::Servo) {
      a.value("servo filtered force", b.filteredForce);
      a.value("servo filtered follow force", b.filteredFollowForce);
    }
  });
  a.each("body spring", s.bodySpring, [](auto& a, auto& x) { a.value("elongation", x.elongation); });
  a.value("time step", s.timeStep);
  a.value("time", s.time);
  a.value("step", s.step);
}

// The pair memory of the narrow phase: its state and, with a plane, the plane.
template <class Archive, class M>
void visitPairMemory(Archive& a, M& m) {
  std::uint32_t state = m.state;
  a.value("state", state);
  if constexpr (Archive::kLoading) {
    if (state > PairMemory3D::kOverlap) a.fail("a pair memory's state is out of range");
    m.state = static_cast<std::uint8_t>(state);
  }
  a.value("plane normal", m.plane.normal);
  a.value("plane offset", m.plane.offset);
}

// What a resume needs of the workspace: the list (its build positions, pairs, incidence and the
// pairs' memory) and the bodies' pair memory; whether the forces of the state are the current
// ones. The slots and the placed polyhedra are rewritten by the next evaluation.
template <class Archive, class W>
void visitWorkspace(Archive& a, W& w, std::size_t n, std::size_t bodyCount) {
  a.value("list valid", w.list.valid);
  a.value("list builds", w.list.builds);
  a.array("list reference position", w.list.referencePosition);
  a.records("list pairs", w.list.pairs, 8, Archive::kAnyCount, "", [](auto& a, auto& p) {
    a.value("first", p.first);
    a.value("second", p.second);
  });
  a.records("list memory", w.list.memory, 36, w.list.pairs.size(), "the pair memory's count differs from the pairs'",
            [](auto& a, auto& m) { visitPairMemory(a, m); });
  a.array("list first start", w.list.firstStart);
  a.array("list second start", w.list.secondStart);
  a.array("list as second", w.list.asSecond);
  a.records("body memory", w.bodyMemory, 36, n * bodyCount, "the bodies' pair memory has the wrong count",
            [](auto& a, auto& m) { visitPairMemory(a, m); });
  a.value("forces valid", w.forcesValid);
  if constexpr (Archive::kLoading) {
    const std::size_t pairs = w.list.pairs.size();
    for (const NeighbourPair3D& p : w.list.pairs) {
      if (p.first >= p.second || p.second >= n) a.fail("a pair of the list is out of range");
    }
    if (w.list.valid && (w.list.referencePosition.size() != n || w.list.firstStart.size() != n + 1 ||
                         w.list.secondStart.size() != n + 1 || w.list.asSecond.size() != pairs)) {
      a.fail("the neighbour list's incidence does not match its pairs");
    }
    for (std::uint32_t k : w.list.asSecond) {
      if (k >= pairs) a.fail("the list's incidence names a pair out of range");
    }
    w.pairSlot.resize(pairs);
  }
}

// What determines the model: the constants less those rebuilt from others (1 / m, the equivalent
// radius, the bond incidence) when fingerprinting. Saved only (the constants are rebuilt).
void visitConstants(SaveArchive& a, const System3DConstants& c) {
  a.array("mass", c.mass);
  a.array("inverse principal inertia", c.inversePrincipalInertia);
  a.each("shape", c.shape, [](SaveArchive& a, const PolyhedronShape& s) {
    a.value("volume", s.volume);
    a.value("vertex count", static_cast<std::uint32_t>(s.local.vertexCount));
    for (int v = 0; v < s.local.vertexCount; ++v) a.value("vertex", s.local.vertices[static_cast<std::size_t>(v)]);
    a.value("face count", static_cast<std::uint32_t>(s.local.faceCount));
  });
  a.array("bond first", c.bondFirst);
  a.array("bond second", c.bondSecond);
  a.each("bond rest", c.bondRest, [](SaveArchive& a, const BondRest3D& b) {
    a.value("kind", static_cast<std::uint32_t>(b.kind));
    a.value("frame in i", b.frameInI);
    a.value("frame in j", b.frameInJ);
    a.value("lever in i", b.leverInI);
    a.value("lever in j", b.leverInJ);
    a.value("chord in bond", b.chordInBond);
    a.value("rest length", b.restLength);
    a.value("reduced mass", b.reducedMass);
    a.value("translation stiffness", b.translationStiffness);
    a.value("rotation stiffness", b.rotationStiffness);
    a.value("shear parameter y", b.shearParameterY);
    a.value("shear parameter z", b.shearParameterZ);
  });
  auto law = [](SaveArchive& a, const ContactLaw3D& l) {
    a.value("stiffness", l.stiffness);
    a.value("normal damping", l.normalDamping);
    a.value("tangential damping", l.tangentialDamping);
    a.value("shear stiffness", l.shearStiffness);
  };
  a.each("bodies", c.bodySpec, [&](SaveArchive& a, const RigBody3DSpec& b) {
    a.value("name", b.name);
    a.value("lo", b.lo);
    a.value("hi", b.hi);
    a.nested("law", b.law, law);
    a.value("friction", b.friction);
    // a grip's particles, of grips only
    if (!b.gripped.empty()) {
      a.array("gripped", b.gripped);
      a.array("grip offset", b.gripOffset);
    }
    // a servo's settings, of servo bodies only (a body at a prescribed velocity has none)
    if (b.control != RigControl3D::Servo) return;
    a.value("control", static_cast<std::uint32_t>(b.control));
    a.value("axis", b.axis);
    a.value("servo target force", b.servo.targetForce);
    a.value("servo follow", std::int64_t{b.servo.follow});
    a.value("servo follow ratio", b.servo.followRatio);
    a.value("servo gain", b.servo.gain);
    a.value("servo max speed", b.servo.maxSpeed);
    a.value("servo filter time", b.servo.filterTime);
  });
  const System3DParameters& p = c.parameters;
  a.value("density", p.density);
  a.value("bond kind", static_cast<std::uint32_t>(p.bondKind));
  a.value("bond modulus", p.bondMaterial.modulus);
  a.value("bond shear ratio", p.bondMaterial.shearRatio);
  a.value("bond rotation ratio", p.bondMaterial.rotationRatio);
  a.value("bond poisson ratio", p.bondMaterial.poissonRatio);
  a.value("bond shear factor", p.bondMaterial.shearFactor);
  a.value("bond damping", p.bondDamping);
  a.value("bond strain limit", p.bondStrainLimit);
  a.value("bond rotation limit", p.bondRotationLimit);
  a.value("bond twist limit", p.bondTwistLimit);
  // the failure surface's parameters, under the surface only (each bond's constants follow from
  // them and the rest data)
  if (p.bondFailure == BondFailure::Surface) {
    const BondFailureParameters& f = p.bondSurface;
    a.value("bond failure", static_cast<std::uint32_t>(p.bondFailure));
    a.value("surface tensile strength", f.tensileStrength);
    a.value("surface shear strength", f.shearStrength);
    a.value("surface friction slope", f.frictionSlope);
    a.value("surface compressive strength", f.compressiveStrength);
    a.value("surface fracture energy", f.fractureEnergy);
    a.value("surface stiffness ratio", f.stiffnessRatio);
    a.value("surface broken residual", f.brokenResidual);
    // the strength scatter, where there is one (the factors follow from its stream)
    if (p.bondStrengthSpread > 0.0) {
      a.value("surface strength spread", p.bondStrengthSpread);
      a.value("surface strength distribution", static_cast<std::uint32_t>(p.bondStrengthDistribution));
      a.value("surface strength seed", p.bondStrengthSeed);
    }
  }
  a.nested("contact", p.contact, law);
  a.value("friction", p.friction);
  a.value("skin fraction", p.skinFraction);
  a.value("time step safety", p.timeStepSafety);
  a.value("gravity", p.gravity);
  if (a.fingerprinting()) return;
  a.array("inverse mass", c.inverseMass);
  a.array("equivalent radius", c.equivalentRadius);
  a.array("bond start", c.bondStart);
  a.array("bond of particle", c.bondOfParticle);
}

std::size_t bodyCount(const System3D& s) { return s.constants.bodySpec.size(); }
std::size_t bondCount(const System3D& s) { return s.constants.bondRest.size(); }
bool usesSurface(const System3D& s) { return s.constants.parameters.bondFailure == BondFailure::Surface; }

void saveAll(SaveArchive& a, const System3D& s) {
  visitState(a, s.state, bondCount(s), s.constants.bodySpec, usesSurface(s));
  visitWorkspace(a, s.workspace, s.particleCount(), bodyCount(s));
}

}  // namespace

BondFace3D bondFace3D(const FaceBonds& b, std::size_t k) {
  return {b.area[k],      b.centroid[k], b.normal[k], b.secondMomentMinor[k], b.secondMomentMajor[k],
          b.minorAxis[k], b.majorAxis[k]};
}

System3D buildSystem3D(const Specimen3D& specimen, const System3DParameters& parameters,
                       const std::vector<RigBody3DSpec>& bodies) {
  System3D s;
  System3DConstants& c = s.constants;
  System3DState& x = s.state;
  Step3DWorkspace& w = s.workspace;
  c.parameters = parameters;
  s.threadCount = runThreadCount(parameters.threads);
  const std::size_t n = static_cast<std::size_t>(specimen.cellCount());
  x.position = specimen.centroid;
  x.velocity.assign(n, {});
  x.force.assign(n, {});
  x.torque.assign(n, {});
  x.rotationMomentum.assign(n, {0.0, 0.0, 0.0, 0.0});
  c.shape.resize(n);
  ConvexPolyhedron cell;
  for (std::size_t k = 0; k < n; ++k) {
    const double m = parameters.density * specimen.volume[k];
    const PrincipalAxes axes = principalAxes(parameters.density * specimen.inertia[k]);
    c.mass.push_back(m);
    c.inverseMass.push_back(1.0 / m);
    c.inversePrincipalInertia.push_back({1.0 / axes.moments.x, 1.0 / axes.moments.y, 1.0 / axes.moments.z});
    c.equivalentRadius.push_back(equivalentRadius3D(specimen.volume[k]));
    const Quaternion q = quaternionFromMatrix(transpose(axes.axes));
    x.orientation.push_back(q);
    // the cell about its centroid, turned into its principal frame (v_body = R(q)^T v_world)
    cellPolyhedron(specimen.cells, static_cast<int>(k), &cell);
    Vec3 centroid;
    PolyhedronShape worldOriented = makePolyhedronShape(cell, &centroid);
    PolyhedronShape& shape = c.shape[k];
    shape = worldOriented;
    placeShape(worldOriented, {}, transpose(toMatrix(q)), &shape.local);
    shape.boundingRadius = shape.local.boundingRadius;
  }
  const FaceBonds& faces = specimen.bonds;
  std::vector<std::uint32_t> perParticle(n + 1, 0);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(faces.cellA[k]), j = static_cast<std::size_t>(faces.cellB[k]);
    c.bondFirst.push_back(static_cast<std::uint32_t>(i));
    c.bondSecond.push_back(static_cast<std::uint32_t>(j));
    c.bondRest.push_back(makeBondRest3D(parameters.bondKind, parameters.bondMaterial, bondFace3D(faces, k), x.position[i],
                                        x.orientation[i], c.mass[i], x.position[j], x.orientation[j], c.mass[j]));
    ++perParticle[i + 1];
    ++perParticle[j + 1];
  }
  for (std::size_t k = 0; k < n; ++k) perParticle[k + 1] += perParticle[k];
  c.bondStart = perParticle;
  c.bondOfParticle.assign(2 * faces.size(), 0);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    c.bondOfParticle[perParticle[c.bondFirst[k]]++] = static_cast<std::uint32_t>(k);
    c.bondOfParticle[perParticle[c.bondSecond[k]]++] = static_cast<std::uint32_t>(k);
  }
  x.bondBroken.assign(faces.size(), 0);
  x.breaks.reserve(faces.size());
  if (parameters.bondFailure == BondFailure::Surface) {
    // the surface on each face: the bond's section in its rest frame, the face's corners about
    // its centroid; the modulus the facet's E0 or the beam's E
    c.surface = bondFailureConstants(parameters.bondSurface);
    StrengthScatter scatter(parameters.bondStrengthSpread, parameters.bondStrengthDistribution,
                            parameters.bondStrengthSeed);
    if (parameters.bondStrengthSpread > 0.0) c.bondStrengthFactor.resize(faces.size());
    std::vector<Vec3> corners;
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const BondFace3D face = bondFace3D(faces, k);
      const Vec3 chord = x.position[c.bondSecond[k]] - x.position[c.bondFirst[k]];
      const BondSection3D section = bondSection3D(parameters.bondKind, face, (1.0 / length(chord)) * chord);
      const int f = faces.faceA[k];
      corners.clear();
      for (int v = 0; v < specimen.cells.faceCornerCount(f); ++v) corners.push_back(specimen.cells.corner(f, v));
      const double strengthFactor = scatter.draw();
      if (!c.bondStrengthFactor.empty()) c.bondStrengthFactor[k] = strengthFactor;
      c.bondSurface.push_back(makeBondSurface3D(c.surface, parameters.bondMaterial.modulus, c.bondRest[k].restLength,
                                                section,
                                                bondFaceExtent3D(section, face.centroid, corners.data(), corners.size()),
                                                strengthFactor));
    }
    x.bondFailure.assign(faces.size(), BondFailureState{});
  }
  c.bodySpec = bodies;
  for (const RigBody3DSpec& b : bodies) x.bodies.push_back({b.position, b.velocity, {}, 0.0, 0.0});
  // the grips' particles: infinite mass, at the grip's velocity, their offsets from it
  std::vector<std::uint8_t> gripped(n, 0);
  for (RigBody3DSpec& b : c.bodySpec) {
    b.gripOffset.clear();
    std::uint32_t previous = 0;
    for (std::size_t k = 0; k < b.gripped.size(); ++k) {
      const std::uint32_t i = b.gripped[k];
      if (i >= n || (k > 0 && i <= previous) || gripped[i]) {
        throw std::invalid_argument("grip '" + b.name + "': particle " + std::to_string(i) +
                                    " is out of range, out of order or gripped twice");
      }
      previous = i;
      gripped[i] = 1;
      c.inverseMass[i] = 0.0;
      c.inversePrincipalInertia[i] = {};
      x.velocity[i] = b.velocity;
      b.gripOffset.push_back(x.position[i] - b.position);
    }
  }
  x.bodySpring.assign(n * bodies.size(), {});

  w.pairSlot.reserve(16 * n);
  w.bodySlot.assign(n * bodies.size(), {});
  w.bodyMemory.assign(n * bodies.size(), {});
  w.bondSlot.assign(faces.size(), {});
  w.bondBreaking.assign(faces.size(), 0);
  w.world.resize(n);
  for (std::size_t b = 0; b < bodies.size(); ++b) w.bodyWorld.push_back(boxAbout(bodies[b], bodies[b].position));
  w.angularVelocity.assign(n, {});
  w.boundingRadius.resize(n);
  double largest = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    w.boundingRadius[k] = c.shape[k].boundingRadius;
    largest = std::max(largest, w.boundingRadius[k]);
  }
  w.list.skin = parameters.skinFraction * largest;
  // the list's arrays at their working size, so that its rebuilds in a run allocate nothing
  w.list.pairs.reserve(16 * n);
  w.list.memory.reserve(16 * n);
  w.list.previousPairs.reserve(16 * n);
  w.list.previousMemory.reserve(16 * n);
  w.list.asSecond.reserve(16 * n);
  w.list.cellStart.reserve(8 * n + 2);  // at most 8 cells a particle (contact3d/neighbour_list3d.hpp)
  w.list.cellParticle.reserve(n);
  w.list.cellOf.reserve(n);
  w.scratch.resize(static_cast<std::size_t>(std::max(1, s.threadCount)));
  x.timeStep = timeStep3D(s);
  return s;
}

double timeStep3D(const System3D& s) {
  const System3DConstants& c = s.constants;
  const System3DState& x = s.state;
  const std::size_t n = s.particleCount();
  const RigidInertia3D inertia{x.position.data(), x.orientation.data(), c.inverseMass.data(),
                               c.inversePrincipalInertia.data()};
  FrequencyRows3D rows(n);
  const System3DParameters& p = c.parameters;
  for (std::size_t k = 0; k < c.bondRest.size(); ++k) {
    if (x.bondBroken[k]) continue;
    const BondRest3D& b = c.bondRest[k];
    addBondRows3D(b, p.bondDamping, c.bondFirst[k], c.bondSecond[k], inertia, &rows);
    // the face as a contact: V = A delta, F = k A delta / l
    const std::uint32_t i = c.bondFirst[k], j = c.bondSecond[k];
    ContactSite3D site;
    site.i = i;
    site.j = j;
    const Vec3 chord = x.position[j] - x.position[i];
    site.point = x.position[i] + 0.5 * chord;
    site.normal = (1.0 / length(chord)) * chord;
    const double l = characteristicLength3D(c.equivalentRadius[i], c.equivalentRadius[j]);
    // the face's area from the normal stiffness of the facet or the beam: E A / L0 (both kinds'
    // translation.x) over the modulus E0
    const double area = b.translationStiffness.x * b.restLength / p.bondMaterial.modulus;
    site.normalStiffness = p.contact.stiffness * area / l;
    site.normalDamping = b.reducedMass * p.contact.normalDamping;
    site.tangentialDamping = b.reducedMass * p.contact.tangentialDamping;
    addContactRows3D(site, inertia, &rows);
  }
  for (std::size_t body = 0; body < c.bodySpec.size(); ++body) {
    const RigBody3DSpec& spec = c.bodySpec[body];
    const Vec3 lo = spec.lo + x.bodies[body].position, hi = spec.hi + x.bodies[body].position;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = c.shape[i].boundingRadius;
      const Vec3 q = x.position[i];
      const Vec3 nearest{std::clamp(q.x, lo.x, hi.x), std::clamp(q.y, lo.y, hi.y), std::clamp(q.z, lo.z, hi.z)};
      const Vec3 gap = q - nearest;
      if (lengthSquared(gap) > 1.5 * r * 1.5 * r) continue;
      ContactSite3D site;
      site.i = static_cast<std::uint32_t>(i);
      site.j = kRigBody;
      site.point = nearest;
      const double d = length(gap);
      site.normal = d > 0.0 ? (1.0 / d) * gap : Vec3{0.0, 1.0, 0.0};
      site.normalStiffness = spec.law.stiffness * M_PI * r * r / characteristicLengthBody3D(c.equivalentRadius[i]);
      site.tangentialStiffness = spec.law.shearStiffness;
      site.normalDamping = c.mass[i] * spec.law.normalDamping;
      site.tangentialDamping = c.mass[i] * spec.law.tangentialDamping;
      addContactRows3D(site, inertia, &rows);
    }
  }
  return p.timeStepSafety * stabilityLimit3D(frequencyBounds3D(rows));
}

DeepestOverlap3D deepestOverlap3D(const System3D& s) {
  const Step3DWorkspace& w = s.workspace;
  const System3DConstants& c = s.constants;
  const double density = c.parameters.density;
  DeepestOverlap3D deepest;
  const auto consider = [&](double volume, std::uint32_t particle) {
    const double fraction = volume / (c.mass[particle] / density);
    if (fraction > deepest.fraction) deepest = {fraction, particle};
  };
  for (std::size_t k = 0; k < w.pairSlot.size(); ++k) {
    if (!w.pairSlot[k].active) continue;
    const std::uint32_t i = w.list.pairs[k].first, j = w.list.pairs[k].second;
    consider(w.pairSlot[k].volume, c.mass[j] < c.mass[i] ? j : i);
  }
  const std::size_t n = s.particleCount();
  for (std::size_t at = 0; at < w.bodySlot.size(); ++at) {
    if (w.bodySlot[at].active) consider(w.bodySlot[at].volume, static_cast<std::uint32_t>(at % n));
  }
  return deepest;
}

std::string saveSystem3DState(const System3D& system) {
  return archivedBytes(system, [](SaveArchive& a, const System3D& s) { saveAll(a, s); });
}

void loadSystem3DState(const std::string& bytes, System3D* system) {
  BinaryReader in(bytes, "3D System state");
  LoadArchive a(&in);
  visitState(a, system->state, bondCount(*system), system->constants.bodySpec, usesSurface(*system));
  visitWorkspace(a, system->workspace, system->particleCount(), bodyCount(*system));
  in.expectEnd();
}

std::uint64_t system3DFingerprint(const System3D& system) {
  return fingerprintOf(system.constants, [](SaveArchive& a, const System3DConstants& c) { visitConstants(a, c); });
}

std::uint64_t system3DStateDigest(const System3D& system) { return fnv1a64(saveSystem3DState(system)); }

std::optional<FieldDifference> firstState3DDifference(const System3D& a, const System3D& b) {
  return firstDifference(a, b, [](SaveArchive& ar, const System3D& s) {
    visitState(ar, s.state, bondCount(s), s.constants.bodySpec, usesSurface(s));
  });
}

std::optional<FieldDifference> firstConstant3DDifference(const System3D& a, const System3D& b) {
  return firstDifference(a.constants, b.constants,
                         [](SaveArchive& ar, const System3DConstants& c) { visitConstants(ar, c); });
}

std::optional<FieldDifference> firstWorkspace3DDifference(const System3D& a, const System3D& b) {
  return firstDifference(a, b, [](SaveArchive& ar, const System3D& s) {
    visitWorkspace(ar, s.workspace, s.particleCount(), bodyCount(s));
  });
}

}  // namespace polycrack

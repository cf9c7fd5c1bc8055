// The visits of the System's three parts (sim/system_state, core/state_archive): every field of
// the state, the workspace and the constants is visited (a System changed in one field at a
// time is told apart by the compare mode, which names exactly that field and entry), every
// fingerprinted constant changes the fingerprint and no rebuilt one does, and a save loads back
// bit for bit into the existing storage (every buffer keeps its address).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/force/bond_failure_surface.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/sim/system_state.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/sim/step_workspace.hpp"

namespace polycrack {
namespace {

// A field added to one of these structs must be added to its visit (sim/system_state.cpp) and
// to the perturbations below; these sizes say that one was (g++ 12, x86-64).
static_assert(sizeof(SystemState) == 816, "SystemState changed: visit the new field and perturb it below");
static_assert(sizeof(SystemConstants) == 432, "SystemConstants changed: visit the new field and perturb it below");
static_assert(sizeof(StepWorkspace) == 1040, "StepWorkspace changed: visit the new field and perturb it below");
static_assert(sizeof(Body) == 512, "Body changed: visit the new field and perturb it below");
static_assert(sizeof(BondArrays) == 504, "BondArrays changed: visit the new field and perturb it below");
static_assert(sizeof(BondBreak) == 104, "BondBreak changed: visit the new field and perturb it below");
static_assert(sizeof(ContactList) == 128, "ContactList changed: visit the new field and perturb it below");
static_assert(sizeof(ContactSlot) == 80, "ContactSlot changed: visit the new field and perturb it below");
static_assert(sizeof(PairMemory) == 24, "PairMemory changed: visit the new field and perturb it below");
static_assert(sizeof(ServoControl) == 64, "ServoControl changed: visit the new field and perturb it below");
static_assert(sizeof(NarrowPhaseStatistics) == 48, "NarrowPhaseStatistics changed: visit it and perturb it below");
static_assert(sizeof(ParticleShape) == 288, "ParticleShape changed: visit the new field and perturb it below");

// The smallest change of a value: its lowest bit flipped (a double's last mantissa bit).
void nudge(double& x) { x = std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) ^ 1u); }
void nudge(Vec2& v) { nudge(v.y); }
void nudge(std::uint8_t& x) { x ^= 1u; }
void nudge(std::uint32_t& x) { x ^= 1u; }
void nudge(std::uint64_t& x) { x ^= 1u; }
void nudge(std::int64_t& x) { x ^= 1; }
template <class T>
void nudgeMiddle(std::vector<T>& v) {
  ASSERT_FALSE(v.empty());
  nudge(v[v.size() / 2]);
}

struct Perturbation {
  std::string field;     // the name the compare mode must give
  std::int64_t entry;    // the array entry it must give (-1: a scalar)
  std::function<void(System&)> change;
};

// A 64-particle compression test after 10 rows of 100 steps or more, until a bar broke: bars broken, contacts active, the
// neighbour list valid, the particles' travel known.
class SystemVisit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    SimulationParameters p;
    p.specimen.width = p.specimen.height = 0.04;
    p.specimen.particleSize = 0.005;
    p.specimen.seed = 3;
    p.loading.velocity = 1.0;
    p.run.maxDisplacement = 0.002;
    p.output.every = 100;
    parameters_ = new SimulationParameters(p);
    specimen_ = new Specimen(generateSpecimen(p.specimen));
    test_ = new LabTest(*parameters_, *specimen_);
    for (int row = 0; row < 10 || test_->system().breaks.empty(); ++row) ASSERT_TRUE(test_->advance());
  }
  static void TearDownTestSuite() {
    delete test_;
    delete specimen_;
    delete parameters_;
  }
  static const System& base() { return test_->system(); }

  static std::size_t activeSlot(const std::vector<ContactSlot>& slots) {
    for (std::size_t k = 0; k < slots.size(); ++k) {
      if (slots[k].active) return k;
    }
    ADD_FAILURE() << "no active slot";
    return 0;
  }

  static SimulationParameters* parameters_;
  static Specimen* specimen_;
  static LabTest* test_;
};
SimulationParameters* SystemVisit::parameters_ = nullptr;
Specimen* SystemVisit::specimen_ = nullptr;
LabTest* SystemVisit::test_ = nullptr;

using Compare = std::function<std::optional<FieldDifference>(const System&, const System&)>;

void expectEachNamed(const System& base, const std::vector<Perturbation>& perturbations, Compare compare) {
  EXPECT_FALSE(compare(base, base).has_value());
  for (const Perturbation& p : perturbations) {
    System changed = base;
    p.change(changed);
    const std::optional<FieldDifference> d = compare(base, changed);
    ASSERT_TRUE(d.has_value()) << p.field << ": change not seen";
    EXPECT_EQ(d->field, p.field);
    EXPECT_EQ(d->entry, p.entry) << p.field;
  }
}

TEST_F(SystemVisit, BaseHasEveryKindOfData) {
  const System& s = base();
  EXPECT_FALSE(s.breaks.empty());
  EXPECT_TRUE(stepWorkspace(s).neighbours.valid);
  EXPECT_EQ(stepWorkspace(s).travel.travel.size(), s.particleCount());
  EXPECT_EQ(stepWorkspace(s).pairMemory.size(), stepWorkspace(s).candidates.size());
  EXPECT_GT(stepWorkspace(s).contacts.bodyCandidates.size(), 0u);
  EXPECT_GE(s.bodies.size(), 2u);
}

TEST_F(SystemVisit, CompareNamesEachStateField) {
  const System& s = base();
  const auto middle = [](std::size_t n) { return static_cast<std::int64_t>(n / 2); };
  const std::int64_t n = middle(s.particleCount()), b = middle(s.bonds.size());
  const std::vector<Perturbation> perturbations = {
      {"position", n, [](System& s) { nudgeMiddle(s.position); }},
      {"velocity", n, [](System& s) { nudgeMiddle(s.velocity); }},
      {"angle", n, [](System& s) { nudgeMiddle(s.angle); }},
      {"angular velocity", n, [](System& s) { nudgeMiddle(s.angularVelocity); }},
      {"external force", n, [](System& s) { nudgeMiddle(s.externalForce); }},
      {"force", n, [](System& s) { nudgeMiddle(s.force); }},
      {"torque", n, [](System& s) { nudgeMiddle(s.torque); }},
      {"bodies[1].polygon.vertex", -1, [](System& s) { nudge(s.bodies[1].polygon.vertices[0]); }},
      {"bodies[1].polygon.vertex count", -1, [](System& s) { s.bodies[1].polygon.count -= 1; }},
      {"bodies[1].velocity", -1, [](System& s) { nudge(s.bodies[1].velocity); }},
      {"bodies[1].friction", -1, [](System& s) { nudge(s.bodies[1].friction); }},
      {"bodies[1].shear stiffness", -1, [](System& s) { nudge(s.bodies[1].shearStiffness); }},
      {"bodies[1].displacement", -1, [](System& s) { nudge(s.bodies[1].displacement); }},
      {"bodies[1].reaction", -1, [](System& s) { nudge(s.bodies[1].reaction); }},
      {"bodies[1].control kind", -1, [](System& s) { s.bodies[1].control.kind = BodyControlKind::Servo; }},
      {"bodies[1].control velocity", -1, [](System& s) { nudge(s.bodies[1].control.velocity); }},
      {"bodies[1].servo filtered force", -1, [](System& s) { nudge(s.bodies[1].control.servo.filteredForce); }},
      {"bodies[1].servo filtered follow force", -1,
       [](System& s) { nudge(s.bodies[1].control.servo.filteredFollowForce); }},
      {"bodies[1].gripped count", -1, [](System& s) { s.bodies[1].gripped.push_back(0); }},
      {"bodies[1].shear history", -1, [](System& s) { s.bodies[1].shearHistory.resize(s.position.size()); }},
      {"bond broken flags", b, [](System& s) { nudgeMiddle(s.bonds.broken); }},
      {"bond strain", b, [](System& s) { nudgeMiddle(s.bonds.strain); }},
      {"bond force", b, [](System& s) { nudgeMiddle(s.bonds.forceOnFirst); }},
      {"bond torque first", b, [](System& s) { nudgeMiddle(s.bonds.torqueFirst); }},
      {"bond torque second", b, [](System& s) { nudgeMiddle(s.bonds.torqueSecond); }},
      {"breaks", -1, [](System& s) { s.breaks.push_back({}); }},
      {"breaks[0].bond", -1, [](System& s) { nudge(s.breaks[0].bond); }},
      {"breaks[0].step", -1, [](System& s) { nudge(s.breaks[0].step); }},
      {"breaks[0].time", -1, [](System& s) { nudge(s.breaks[0].time); }},
      {"breaks[0].midpoint", -1, [](System& s) { nudge(s.breaks[0].midpoint); }},
      {"breaks[0].angle", -1, [](System& s) { nudge(s.breaks[0].angle); }},
      {"breaks[0].strain", -1, [](System& s) { nudge(s.breaks[0].strain); }},
      {"breaks[0].load", -1, [](System& s) { nudge(s.breaks[0].load); }},
      {"breaks[0].energy", -1, [](System& s) { nudge(s.breaks[0].energy); }},
      {"breaks[0].force", -1, [](System& s) { nudge(s.breaks[0].force); }},
      {"breaks[0].chord", -1, [](System& s) { nudge(s.breaks[0].chord); }},
      {"time step", -1, [](System& s) { nudge(s.timeStep); }},
      {"time", -1, [](System& s) { nudge(s.time); }},
      {"step count", -1, [](System& s) { nudge(s.stepCount); }},
  };
  expectEachNamed(s, perturbations, [](const System& a, const System& b) { return firstStateDifference(a, b); });
  // the state's visit does not see the workspace or the constants, nor they the state
  System changed = s;
  nudgeMiddle(changed.position);
  EXPECT_FALSE(firstWorkspaceDifference(s, changed).has_value());
  EXPECT_FALSE(firstConstantDifference(s, changed).has_value());
}

TEST_F(SystemVisit, CompareNamesEachWorkspaceField) {
  const System& s = base();
  const std::int64_t c = static_cast<std::int64_t>(stepWorkspace(s).candidates.size() / 2);
  const std::int64_t n = static_cast<std::int64_t>(s.particleCount() / 2);
  const std::size_t slot = activeSlot(stepWorkspace(s).contacts.particlePairs);
  const std::size_t bodySlot = activeSlot(stepWorkspace(s).contacts.bodyPairs);
  std::size_t separated = 0;
  while (separated < stepWorkspace(s).pairMemory.size() && stepWorkspace(s).pairMemory[separated].overlapped()) ++separated;
  ASSERT_LT(separated, stepWorkspace(s).pairMemory.size());
  const std::string slotName = "particle contacts[" + std::to_string(slot) + "].";
  const std::string bodySlotName = "body contacts[" + std::to_string(bodySlot) + "].";
  const std::string memoryName = "pair memory[" + std::to_string(separated) + "].";
  const std::vector<Perturbation> perturbations = {
      {"candidate first", c, [](System& s) { nudgeMiddle(stepWorkspace(s).candidates.first); }},
      {"candidate pairs", c, [](System& s) { nudgeMiddle(stepWorkspace(s).candidates.second); }},
      {slotName + "active", -1, [slot](System& s) { stepWorkspace(s).contacts.particlePairs[slot].active = false; }},
      {slotName + "area", -1, [slot](System& s) { nudge(stepWorkspace(s).contacts.particlePairs[slot].area); }},
      {slotName + "normal", -1, [slot](System& s) { nudge(stepWorkspace(s).contacts.particlePairs[slot].normal); }},
      {slotName + "point", -1, [slot](System& s) { nudge(stepWorkspace(s).contacts.particlePairs[slot].point); }},
      {slotName + "force", -1, [slot](System& s) { nudge(stepWorkspace(s).contacts.particlePairs[slot].force); }},
      {slotName + "torque first", -1, [slot](System& s) { nudge(stepWorkspace(s).contacts.particlePairs[slot].torqueFirst); }},
      {slotName + "torque second", -1, [slot](System& s) { nudge(stepWorkspace(s).contacts.particlePairs[slot].torqueSecond); }},
      {"body candidate body", 0, [](System& s) { nudge(stepWorkspace(s).contacts.bodyCandidates.body[0]); }},
      {"body candidates", 0, [](System& s) { nudge(stepWorkspace(s).contacts.bodyCandidates.particle[0]); }},
      {bodySlotName + "force", -1, [bodySlot](System& s) { nudge(stepWorkspace(s).contacts.bodyPairs[bodySlot].force); }},
      {"active contacts", -1, [](System& s) { nudge(stepWorkspace(s).contacts.activeCount); }},
      {"pair memory aligned", -1, [](System& s) { stepWorkspace(s).pairMemory.pop_back(); }},
      {memoryName + "overlapped", -1, [separated](System& s) { stepWorkspace(s).pairMemory[separated].markOverlapped(); }},
      {memoryName + "direction", -1, [separated](System& s) { nudge(stepWorkspace(s).pairMemory[separated].direction); }},
      {memoryName + "clearance", -1, [separated](System& s) { nudge(stepWorkspace(s).pairMemory[separated].clearance); }},
      {"neighbour list valid", -1, [](System& s) { stepWorkspace(s).neighbours.valid = false; }},
      {"neighbour list positions", n, [](System& s) { nudgeMiddle(stepWorkspace(s).neighbours.referencePosition); }},
      {"neighbour list builds", -1, [](System& s) { nudge(stepWorkspace(s).neighbours.builds); }},
      {"travel known", -1, [](System& s) { stepWorkspace(s).travel.travel.clear(); }},
      {"particle travel", n, [](System& s) { nudgeMiddle(stepWorkspace(s).travel.travel); }},
      {"separated by clearance", -1, [](System& s) { nudge(stepWorkspace(s).narrowPhaseStatistics.separatedByClearance); }},
      {"separated by circle", -1, [](System& s) { nudge(stepWorkspace(s).narrowPhaseStatistics.separatedByCircle); }},
      {"separated by vector", -1, [](System& s) { nudge(stepWorkspace(s).narrowPhaseStatistics.separatedByVector); }},
      {"separated by axis", -1, [](System& s) { nudge(stepWorkspace(s).narrowPhaseStatistics.separatedByAxis); }},
      {"clipped", -1, [](System& s) { nudge(stepWorkspace(s).narrowPhaseStatistics.clipped); }},
      {"remembered crossings", -1, [](System& s) { nudge(stepWorkspace(s).narrowPhaseStatistics.rememberedCrossings); }},
  };
  expectEachNamed(s, perturbations, firstWorkspaceDifference);
}

// Each fingerprinted constant changes the fingerprint and is named by the compare mode; each
// rebuilt one (a function of the others, or the test's configuration) is named and leaves the
// fingerprint as it was.
TEST_F(SystemVisit, FingerprintCoversEachConstantThatDeterminesTheSpecimen) {
  const System& s = base();
  const std::int64_t n = static_cast<std::int64_t>(s.particleCount() / 2);
  const std::int64_t b = static_cast<std::int64_t>(s.bonds.size() / 2);
  const std::vector<Perturbation> fingerprinted = {
      {"initial position", n, [](System& s) { nudgeMiddle(s.initialPosition); }},
      {"mass", n, [](System& s) { nudgeMiddle(s.mass); }},
      {"inverse inertia", n, [](System& s) { nudgeMiddle(s.inverseInertia); }},
      {"bounding radius", n, [](System& s) { nudgeMiddle(s.boundingRadius); }},
      {"shape[3].local.vertex", -1, [](System& s) { nudge(s.shape[3].local.vertices[1]); }},
      {"bond first", b, [](System& s) { nudgeMiddle(s.bonds.first); }},
      {"bond second", b, [](System& s) { nudgeMiddle(s.bonds.second); }},
      {"bond rest length", b, [](System& s) { nudgeMiddle(s.bonds.restLength); }},
      {"bond axial stiffness", b, [](System& s) { nudgeMiddle(s.bonds.axialStiffness); }},
      {"bond bending stiffness", b, [](System& s) { nudgeMiddle(s.bonds.bendingStiffness); }},
      {"bond shear parameter", b, [](System& s) { nudgeMiddle(s.bonds.shearParameter); }},
      {"thickness", -1, [](System& s) { nudge(s.thickness); }},
      {"gravity", -1, [](System& s) { nudge(s.gravity); }},
      {"contact stiffness", -1, [](System& s) { nudge(s.contactLaw.stiffness); }},
      {"contact normal damping", -1, [](System& s) { nudge(s.contactLaw.normalDamping); }},
      {"contact tangential damping", -1, [](System& s) { nudge(s.contactLaw.tangentialDamping); }},
      {"contact friction", -1, [](System& s) { nudge(s.contactLaw.friction); }},
      {"bond model", -1,
       [](System& s) {
         s.bondLaw.model = s.bondLaw.model == BondModel::Bar ? BondModel::Beam : BondModel::Bar;
       }},
      {"bond max strain", -1, [](System& s) { nudge(s.bondLaw.maxStrain); }},
      {"bond max rotation", -1, [](System& s) { nudge(s.bondLaw.maxRotation); }},
      {"bond damping", -1, [](System& s) { nudge(s.bondLaw.damping); }},
      {"bond failure", -1, [](System& s) { s.bondLaw.failure = BondFailure::Surface; }},
      {"bond strength factor", b, [](System& s) { nudgeMiddle(s.bonds.strengthFactor); }},
      {"phase", -1, [](System& s) { s.phase.assign(s.position.size(), 0); }},
  };
  const std::vector<Perturbation> rebuilt = {
      {"inverse mass", n, [](System& s) { nudgeMiddle(s.inverseMass); }},
      {"equivalent radius", n, [](System& s) { nudgeMiddle(s.equivalentRadius); }},
      {"shape[3].area", -1, [](System& s) { nudge(s.shape[3].area); }},
      {"shape[3].polar moment", -1, [](System& s) { nudge(s.shape[3].polarMoment); }},
      {"shape[3].bounding radius", -1, [](System& s) { nudge(s.shape[3].boundingRadius); }},
      {"local polygon", -1, [](System& s) { nudge(s.localPolygon[3][1]); }},
      {"bond shared edge length", b, [](System& s) { nudgeMiddle(s.bonds.sharedEdgeLength); }},
      {"bond rest chord direction", b, [](System& s) { nudgeMiddle(s.bonds.restChordDirection); }},
      {"bond reduced mass", b, [](System& s) { nudgeMiddle(s.bonds.reducedMass); }},
      {"bond law constants", -1, [](System& s) { s.bonds.lawConstants.push_back(1.0); }},
      {"bond phase pair", -1, [](System& s) { s.bonds.phasePair.assign(s.bonds.size(), 0); }},
      {"contact thickness", -1, [](System& s) { nudge(s.contactLaw.thickness); }},
      {"bond beam theory", -1, [](System& s) { s.bondLaw.beamTheory = BeamTheory::EulerBernoulli; }},
      {"bodies[1].name", -1, [](System& s) { s.bodies[1].name += "x"; }},
      {"bodies[1].axis", -1, [](System& s) { nudge(s.bodies[1].axis); }},
      {"bodies[1].servo target force", -1, [](System& s) { nudge(s.bodies[1].control.servo.targetForce); }},
      {"bodies[1].servo follow", -1, [](System& s) { s.bodies[1].control.servo.follow = 0; }},
      {"bodies[1].servo follow ratio", -1, [](System& s) { nudge(s.bodies[1].control.servo.followRatio); }},
      {"bodies[1].servo gain", -1, [](System& s) { nudge(s.bodies[1].control.servo.gain); }},
      {"bodies[1].servo max speed", -1, [](System& s) { nudge(s.bodies[1].control.servo.maxSpeed); }},
      {"bodies[1].servo filter time", -1, [](System& s) { nudge(s.bodies[1].control.servo.filterTime); }},
      {"bodies[1].gripped", -1, [](System& s) { s.bodies[1].gripped.push_back(0); }},
  };
  ASSERT_TRUE(s.phase.empty());  // a homogeneous specimen: "phase" appears when set
  expectEachNamed(s, fingerprinted, firstConstantDifference);
  expectEachNamed(s, rebuilt, firstConstantDifference);
  const std::uint64_t fingerprint = systemFingerprint(s);
  for (const Perturbation& p : fingerprinted) {
    System changed = s;
    p.change(changed);
    EXPECT_NE(systemFingerprint(changed), fingerprint) << p.field;
  }
  for (const Perturbation& p : rebuilt) {
    System changed = s;
    p.change(changed);
    EXPECT_EQ(systemFingerprint(changed), fingerprint) << p.field;
  }
}

// The failure surface's constants (BondLaw::surface) are fingerprinted where the surface is
// selected and named by the compare mode; with the paper's rule they leave the fingerprint as it
// was (the paper's rule has the fingerprint of a law without them).
TEST_F(SystemVisit, FingerprintCoversTheFailureSurfacesConstantsWhereSelected) {
  System paper = base();
  paper.bondLaw.surface = bondFailureConstants(BondFailureParameters{});
  System surface = paper;
  surface.bondLaw.failure = BondFailure::Surface;
  const std::vector<Perturbation> constants = {
      {"bond surface tensile strength", -1, [](System& s) { nudge(s.bondLaw.surface.tensileStrength); }},
      {"bond surface fracture energy", -1, [](System& s) { nudge(s.bondLaw.surface.fractureEnergy); }},
      {"bond surface friction slope", -1, [](System& s) { nudge(s.bondLaw.surface.frictionSlope); }},
      {"bond surface stiffness ratio", -1, [](System& s) { nudge(s.bondLaw.surface.stiffnessRatio); }},
      {"bond surface broken residual", -1, [](System& s) { nudge(s.bondLaw.surface.brokenResidual); }},
      {"bond surface inverse tensile strength", -1, [](System& s) { nudge(s.bondLaw.surface.inverseTensileStrength); }},
      {"bond surface inverse shear strength", -1, [](System& s) { nudge(s.bondLaw.surface.inverseShearStrength); }},
      {"bond surface inverse compressive strength", -1,
       [](System& s) { nudge(s.bondLaw.surface.inverseCompressiveStrength); }},
  };
  expectEachNamed(surface, constants, firstConstantDifference);
  expectEachNamed(paper, constants, firstConstantDifference);
  for (const Perturbation& p : constants) {
    System changed = surface;
    p.change(changed);
    EXPECT_NE(systemFingerprint(changed), systemFingerprint(surface)) << p.field;
    changed = paper;
    p.change(changed);
    EXPECT_EQ(systemFingerprint(changed), systemFingerprint(paper)) << p.field;
  }
  EXPECT_EQ(systemFingerprint(paper), systemFingerprint(base())) << "the paper's rule ignores the surface's constants";
}

// The data() of every array a load writes.
std::vector<const void*> bufferAddresses(const System& s) {
  std::vector<const void*> a = {
      s.position.data(), s.velocity.data(), s.angle.data(), s.angularVelocity.data(), s.externalForce.data(),
      s.force.data(), s.torque.data(), s.bonds.broken.data(), s.bonds.justBroken.data(), s.bonds.breakEnergy.data(),
      s.bonds.breakForce.data(), s.bonds.strain.data(),
      s.bonds.forceOnFirst.data(), s.bonds.torqueFirst.data(), s.bonds.torqueSecond.data(), s.breaks.data(),
      stepWorkspace(s).candidates.first.data(), stepWorkspace(s).candidates.second.data(), stepWorkspace(s).contacts.particlePairs.data(),
      stepWorkspace(s).contacts.bodyCandidates.body.data(), stepWorkspace(s).contacts.bodyCandidates.particle.data(), stepWorkspace(s).contacts.bodyPairs.data(),
      stepWorkspace(s).pairMemory.data(), stepWorkspace(s).neighbours.referencePosition.data(), stepWorkspace(s).travel.travel.data(),
      stepWorkspace(s).travel.lastPosition.data(), stepWorkspace(s).travel.lastAngle.data(), s.worldPolygon.vertices()};
  for (const Body& w : s.bodies) a.push_back(w.shearHistory.data());
  return a;
}

// A save loaded into a System of the same sizes whose values are all changed: the state and the
// workspace compare equal to the saved ones, the bytes re-save identically, and no buffer moved.
TEST_F(SystemVisit, LoadRestoresBitForBitIntoTheExistingStorage) {
  const System& s = base();
  std::string bytes;
  BinaryWriter out(&bytes);
  saveSystemState(out, s);

  System target = s;
  for (Vec2& x : target.position) x = x + Vec2{1e-3, 0.0};
  for (double& x : target.angle) nudge(x);
  for (double& x : target.bonds.strain) x = 0.0;
  for (std::uint8_t& x : target.bonds.broken) x = 0;
  for (double& x : stepWorkspace(target).travel.travel) x = 0.0;
  for (PairMemory& m : stepWorkspace(target).pairMemory) m = PairMemory{};
  target.time = 0.0;
  target.stepCount = 0;
  target.breaks.assign(s.breaks.size(), BondBreak{});
  ASSERT_TRUE(firstStateDifference(s, target).has_value());
  const std::vector<const void*> before = bufferAddresses(target);

  BinaryReader in(bytes);
  loadSystemState(in, target);
  EXPECT_FALSE(firstStateDifference(s, target).has_value());
  EXPECT_FALSE(firstWorkspaceDifference(s, target).has_value());
  EXPECT_FALSE(firstConstantDifference(s, target).has_value());
  EXPECT_EQ(bufferAddresses(target), before);
  std::string again;
  BinaryWriter out2(&again);
  saveSystemState(out2, target);
  EXPECT_EQ(again, bytes);
  // the derived world polygons are those of the loaded positions, bit for bit
  ASSERT_EQ(target.worldPolygon.size(), s.worldPolygon.size());
  const std::size_t vertices = s.worldPolygon.start()[s.worldPolygon.size()];
  EXPECT_EQ(std::memcmp(target.worldPolygon.vertices(), s.worldPolygon.vertices(), vertices * sizeof(Vec2)), 0);
}

// A bond kind with per-bond state (force/bond_kind.hpp kStateColumns; here two columns, as a
// damage and a history maximum would be): its column BondArrays::lawState is saved after the
// bonds' force slots, loaded into its storage, and named by the compare mode; the bars' and
// beams' checkpoints, without it, are the format-9 bytes (tests/unit/io_checkpoint_test.cpp).
TEST_F(SystemVisit, ABondKindsStateIsSavedLoadedAndCompared) {
  System s = base();
  ASSERT_TRUE(s.bonds.lawState.empty()) << "bars keep no state of their own";
  std::string without;
  BinaryWriter plain(&without);
  saveSystemState(plain, s);
  s.bonds.lawState.resize(2 * s.bonds.size());
  for (std::size_t e = 0; e < s.bonds.lawState.size(); ++e) s.bonds.lawState[e] = 1e-3 * static_cast<double>(e);
  std::string bytes;
  BinaryWriter out(&bytes);
  saveSystemState(out, s);
  EXPECT_EQ(bytes.size(), without.size() + 8 + 8 * s.bonds.lawState.size()) << "its count and its doubles";

  System changed = s;
  nudgeMiddle(changed.bonds.lawState);
  const std::optional<FieldDifference> d = firstStateDifference(s, changed);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "bond law state");
  EXPECT_EQ(d->entry, static_cast<std::int64_t>(s.bonds.lawState.size() / 2));

  const void* storage = changed.bonds.lawState.data();
  BinaryReader in(bytes);
  loadSystemState(in, changed);
  EXPECT_FALSE(firstStateDifference(s, changed).has_value());
  EXPECT_EQ(changed.bonds.lawState.data(), storage);
}

}  // namespace
}  // namespace polycrack

// The 3D System's visits (sim3d/system3d): save and load round-trip bit for bit, the compare mode
// names a perturbed field and entry, the fingerprint sees the constants, a load refuses a state
// of another System; the step allocates nothing after its first call (a counting operator new).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "polycrack/core/binary_stream.hpp"
#include "support/system3d_specimen.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// Counts every allocation of this test executable. The replaced new and delete are malloc and free
// throughout, which GCC's -Wmismatched-new-delete cannot see where it inlines the library's
// operator new into a caller.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t bytes) {
  ++allocations;
  if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return p;
  throw std::bad_alloc();
}
// The nothrow and array forms too, so that every form this executable's deletes free came from
// malloc (std::stable_sort's temporary buffer takes the nothrow new; AddressSanitizer checks the
// pairs).
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(bytes == 0 ? 1 : bytes);
}
void* operator new[](std::size_t bytes) { return operator new(bytes); }
void* operator new[](std::size_t bytes, const std::nothrow_t& tag) noexcept { return operator new(bytes, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace polycrack {
namespace {

// With `surface`, the bonds fail by the failure surface with strengths at the paper's limits here
// (f_t = E0 2e-5) and a ductility m of about 1 at 5 mm (l_ch = 2 E0 G_F / f_t^2 = 15 mm), so that
// bonds soften and break in a few hundred steps of the random motion.
System3D movingSystem(std::uint64_t seed, bool surface = false) {
  const Specimen3D specimen = generateSpecimen3D(testing::boxSpecimen3D(0.02, 0.02, 0.02, 0.005, seed));
  System3DParameters p = testing::concrete3D(BondLaw3DKind::RigidBodySpring);
  p.bondStrainLimit = 2e-5;
  p.bondRotationLimit = 1e-3;
  p.bondTwistLimit = 1e-3;
  if (surface) {
    p.bondFailure = BondFailure::Surface;
    p.bondSurface.tensileStrength = 6e5;
    p.bondSurface.shearStrength = 1.6e6;
    p.bondSurface.fractureEnergy = 0.09;
  }
  System3D s = buildSystem3D(specimen, p, testing::platens3D(specimen, 0.5, {30e9, 0.0, 0.0, 1e6}, 0.2));
  testing::randomMotion(&s, 0.2, 20.0, seed);
  return s;
}

TEST(System3DState, SaveLoadRoundTripsBitForBit) {
  System3D a = movingSystem(3);
  for (int k = 0; k < 300; ++k) step3D(a);
  ASSERT_GT(a.state.breaks.size(), 0u);
  ASSERT_GT(a.workspace.activeContacts + a.workspace.activeBodyContacts, 0);
  const std::string bytes = saveSystem3DState(a);
  System3D b = movingSystem(3);
  const Vec3* buffer = b.state.position.data();
  loadSystem3DState(bytes, &b);
  EXPECT_EQ(b.state.position.data(), buffer);  // loaded in place
  EXPECT_EQ(saveSystem3DState(b), bytes);
  EXPECT_FALSE(firstState3DDifference(a, b).has_value());
  EXPECT_FALSE(firstWorkspace3DDifference(a, b).has_value());
  // both go on with the same bits
  for (int k = 0; k < 100; ++k) {
    step3D(a);
    step3D(b);
  }
  EXPECT_EQ(system3DStateDigest(a), system3DStateDigest(b));
  EXPECT_GT(a.state.step, 0);
}

// Under the failure surface the state carries each bond's damage and history: they round-trip,
// the runs go on with the same bits, a perturbed damage is named, the surface's parameters are in
// the fingerprint, and a load refuses a damage out of [0, 1].
TEST(System3DState, TheFailureSurfacesHistoryRoundTripsAndIsCompared) {
  System3D a = movingSystem(3, true);
  ASSERT_EQ(a.constants.bondSurface.size(), a.constants.bondRest.size());
  ASSERT_EQ(a.state.bondFailure.size(), a.constants.bondRest.size());
  for (int k = 0; k < 300; ++k) step3D(a);
  std::size_t softening = 0;
  for (std::size_t k = 0; k < a.state.bondFailure.size(); ++k) {
    if (!a.state.bondBroken[k] && a.state.bondFailure[k].damage > 0.0) ++softening;
  }
  ASSERT_GT(softening, 0u) << "bonds soften";
  ASSERT_GT(a.state.breaks.size(), 0u) << "and break";
  const std::string bytes = saveSystem3DState(a);
  EXPECT_GT(bytes.size(), saveSystem3DState(movingSystem(3)).size() + 16 * a.state.bondFailure.size() - 1)
      << "the paper's state carries no failure records";
  System3D b = movingSystem(3, true);
  loadSystem3DState(bytes, &b);
  EXPECT_EQ(saveSystem3DState(b), bytes);
  for (int k = 0; k < 100; ++k) {
    step3D(a);
    step3D(b);
  }
  EXPECT_EQ(system3DStateDigest(a), system3DStateDigest(b));

  System3D c = b;
  std::size_t damaged = 0;
  while (c.state.bondFailure[damaged].damage == 0.0) ++damaged;
  c.state.bondFailure[damaged].damage = std::nextafter(c.state.bondFailure[damaged].damage, 2.0);
  const auto d = firstState3DDifference(b, c);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "bond failure[" + std::to_string(damaged) + "].damage");

  System3D weaker = movingSystem(3, true);
  weaker.constants.parameters.bondSurface.fractureEnergy *= 1.0 + 1e-15;
  EXPECT_NE(system3DFingerprint(weaker), system3DFingerprint(movingSystem(3, true)));
  EXPECT_NE(system3DFingerprint(movingSystem(3)), system3DFingerprint(movingSystem(3, true)));

  c.state.bondFailure[damaged].damage = 1.5;
  System3D e = movingSystem(3, true);
  EXPECT_THROW(loadSystem3DState(saveSystem3DState(c), &e), BinaryFormatError);
}

TEST(System3DState, CompareNamesThePerturbedField) {
  System3D a = movingSystem(3);
  for (int k = 0; k < 20; ++k) step3D(a);
  System3D b = a;
  b.state.velocity[7].y = std::nextafter(b.state.velocity[7].y, 1.0);
  auto d = firstState3DDifference(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "velocity");
  EXPECT_EQ(d->entry, 7);
  b = a;
  b.state.rotationMomentum[5].z = std::nextafter(b.state.rotationMomentum[5].z, 1.0);
  d = firstState3DDifference(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "rotation momentum");
  EXPECT_EQ(d->entry, 5);
  b = a;
  b.state.bodySpring[a.particleCount() + 2].elongation.x += 1e-9;
  d = firstState3DDifference(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "body spring[" + std::to_string(a.particleCount() + 2) + "].elongation");
  b = a;
  b.workspace.list.memory[3].plane.offset += 1e-12;
  b.workspace.list.memory[3].state = PairMemory3D::kPlane;
  a.workspace.list.memory[3].state = PairMemory3D::kPlane;
  d = firstWorkspace3DDifference(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "list memory[3].plane offset");
  EXPECT_FALSE(firstState3DDifference(a, b).has_value());
}

TEST(System3DState, FingerprintSeesTheConstants) {
  const System3D a = movingSystem(3);
  System3D b = movingSystem(3);
  EXPECT_EQ(system3DFingerprint(a), system3DFingerprint(b));
  EXPECT_FALSE(firstConstant3DDifference(a, b).has_value());
  b.constants.bondRest[4].restLength *= 1.0 + 1e-15;
  EXPECT_NE(system3DFingerprint(a), system3DFingerprint(b));
  const auto d = firstConstant3DDifference(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "bond rest[4].rest length");
  // another specimen: another fingerprint
  EXPECT_NE(system3DFingerprint(a), system3DFingerprint(movingSystem(4)));
}

TEST(System3DState, LoadRefusesAnotherSystemsState) {
  const System3D a = movingSystem(3);
  System3D other = movingSystem(5);
  if (other.particleCount() == a.particleCount() && other.constants.bondRest.size() == a.constants.bondRest.size()) {
    GTEST_SKIP() << "the two specimens have the same counts";
  }
  EXPECT_THROW(loadSystem3DState(saveSystem3DState(a), &other), BinaryFormatError);
  System3D same = movingSystem(3);
  std::string cut = saveSystem3DState(a);
  cut.resize(cut.size() - 3);
  EXPECT_THROW(loadSystem3DState(cut, &same), BinaryFormatError);
}

// After the first step (the first evaluation and the list's first build), a run of steps with
// contacts, body contacts, breaks and list rebuilds (forced) allocates nothing.
TEST(Step3D, AllocatesNothingAfterTheFirstStep) {
  System3D s = movingSystem(3);
  step3D(s);
  const std::int64_t builds = s.workspace.list.builds;
  const std::size_t breaks = s.state.breaks.size();
  const long before = allocations.load();
  for (int k = 0; k < 400; ++k) {
    if (k % 100 == 50) s.workspace.list.valid = false;  // a rebuild (the motion of 400 steps is within the skin)
    step3D(s);
  }
  const long during = allocations.load() - before;
  EXPECT_EQ(during, 0);
  EXPECT_GT(s.workspace.list.builds, builds);  // rebuilds happened
  EXPECT_GT(s.state.breaks.size(), breaks);    // and breaks
}

// The same under the failure surface: softening bonds and their breaks allocate nothing.
TEST(Step3D, AllocatesNothingUnderTheFailureSurface) {
  System3D s = movingSystem(3, true);
  step3D(s);
  const std::size_t breaks = s.state.breaks.size();
  const long before = allocations.load();
  for (int k = 0; k < 400; ++k) step3D(s);
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_GT(s.state.breaks.size(), breaks);
}

}  // namespace
}  // namespace polycrack

// The 3D step (sim3d/step3d) gives the same bits on 1 and 2 threads: a specimen between platens
// with random motion (contacts, body contacts with their springs, bonds breaking, list rebuilds),
// the state's and workspace's bytes hashed after N steps.
#include <gtest/gtest.h>

#include "polycrack/core/parallel.hpp"
#include "support/system3d_specimen.hpp"

namespace polycrack {
namespace {

// With `surface`, the bonds fail by the failure surface (strengths at the break rule's limit,
// a ductility of about 1 at 5 mm), so that they soften and break.
std::uint64_t digestAfter(int threads, int steps, std::size_t* breaks, std::int64_t* builds, bool surface = false) {
  const Specimen3D specimen = generateSpecimen3D(testing::boxSpecimen3D(0.03, 0.03, 0.03, 0.005, 11));
  System3DParameters p = testing::concrete3D(BondLaw3DKind::Timoshenko);
  p.bondStrainLimit = 3e-5;
  p.bondRotationLimit = 1e-3;
  p.bondTwistLimit = 1e-3;
  if (surface) {
    p.bondFailure = BondFailure::Surface;
    p.bondSurface.tensileStrength = 9e5;
    p.bondSurface.shearStrength = 2.4e6;
    p.bondSurface.fractureEnergy = 0.2;
  }
  p.threads = threads;
  System3D s = buildSystem3D(specimen, p, testing::platens3D(specimen, 1.0, {30e9, 0.0, 0.0, 1e6}, 0.3));
  testing::randomMotion(&s, 0.3, 30.0, 2);
  EXPECT_EQ(s.threadCount, threads);
  for (int k = 0; k < steps; ++k) step3D(s);
  *breaks = s.state.breaks.size();
  *builds = s.workspace.list.builds;
  return system3DStateDigest(s);
}

TEST(Step3DThreads, OneAndTwoThreadsGiveTheSameBits) {
  if (!parallelThreadsAvailable()) GTEST_SKIP() << "built without OpenMP";
  std::size_t breaks1 = 0, breaks2 = 0;
  std::int64_t builds1 = 0, builds2 = 0;
  const std::uint64_t one = digestAfter(1, 600, &breaks1, &builds1);
  const std::uint64_t two = digestAfter(2, 600, &breaks2, &builds2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(breaks1, breaks2);
  EXPECT_GT(breaks1, 0u);
  EXPECT_GT(builds1, 1);
}

TEST(Step3DThreads, OneAndTwoThreadsGiveTheSameBitsUnderTheFailureSurface) {
  if (!parallelThreadsAvailable()) GTEST_SKIP() << "built without OpenMP";
  std::size_t breaks1 = 0, breaks2 = 0;
  std::int64_t builds1 = 0, builds2 = 0;
  const std::uint64_t one = digestAfter(1, 600, &breaks1, &builds1, true);
  const std::uint64_t two = digestAfter(2, 600, &breaks2, &builds2, true);
  EXPECT_EQ(one, two);
  EXPECT_EQ(breaks1, breaks2);
  EXPECT_GT(breaks1, 0u);
}

}  // namespace
}  // namespace polycrack

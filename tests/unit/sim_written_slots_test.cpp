// The gather's check that every slot it reads was written by this force evaluation
// (sim/particle_sweep, a validation of Debug builds: core/assert.hpp's kDebugValidation; the
// sanitizer build of .ci/run is one): a sweep whose rows do not evaluate a
// slot before the gather that reads it (here: an incidence that names a slot under another
// particle's row than the one it is read after) stops the program instead of summing the last
// evaluation's force.
#include <gtest/gtest.h>

#include "polycrack/force/bond_forces.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/step_workspace.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {

constexpr double kSide = 0.01;  // a [m]

// Three squares of side a in a row, touching, with the beams 0-1 and 1-2; one thread, so that
// the sweep runs the rows and gathers in particle order.
System threeBondedSquares() {
  System s;
  s.thickness = 0.1;
  s.bondLaw.model = BondModel::Beam;
  for (int i = 0; i < 3; ++i) addParticle(s, testing::rectangle({kSide * i, 0.0}, kSide, kSide), 2400.0);
  addBond(s, 0, 1, kSide, 30e9, 2.4);
  addBond(s, 1, 2, kSide, 30e9, 2.4);
  s.threadCount = 1;
  return s;
}

// The scene after one force evaluation, for a death test (forked: "threadsafe", the process
// runs OpenMP).
System evaluatedForADeathTest() {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  System s = threeBondedSquares();
  computeForces(s);
  return s;
}

TEST(simWrittenSlotsDeathTest, EveryEvaluationWritesWhatItsGatherReads) {
  System s = threeBondedSquares();
  computeForces(s);
  computeForces(s);  // the same System again: every slot is rewritten, no check fires
  s.position[1].x += 1e-6 * kSide;
  computeForces(s);
  EXPECT_EQ(s.bonds.broken[0] + s.bonds.broken[1], 0);
  // the stretched bond alone acts on particle 0: E_b h d / L0 x the stretch = 3e9 N/m x 1e-8 m
  EXPECT_NEAR(s.force[0].x, 30.0, 1e-9 * 30.0);
}

TEST(simWrittenSlotsDeathTest, ABondReadBeforeItsRowIsCaught) {
  if (!kDebugValidation) GTEST_SKIP() << "the check is a validation of Debug builds";
  System s = evaluatedForADeathTest();
  // Bond 0 moved from particle 0's row to particle 1's: the gather of particle 0, right after its
  // row, would read bond 0's force of the last evaluation.
  stepWorkspace(s).bondIncidence.firstStart[1] = stepWorkspace(s).bondIncidence.firstStart[0];
  EXPECT_DEATH(computeForces(s), "not written in this force evaluation");
}

TEST(simWrittenSlotsDeathTest, APairReadBeforeItsRowIsCaught) {
  if (!kDebugValidation) GTEST_SKIP() << "the check is a validation of Debug builds";
  System s = evaluatedForADeathTest();
  NeighbourList& list = stepWorkspace(s).neighbours;
  ASSERT_EQ(list.secondStart[1], 0u) << "particle 0 is no pair's second";
  ASSERT_GT(list.firstStart[2], list.firstStart[1]) << "particle 1 must be the first of a pair (1, 2)";
  // Particle 0's gather told that it is the second of the pair (1, 2), which particle 1's row
  // evaluates after it.
  list.secondStart[1] = 1;
  list.asSecond[0] = list.firstStart[1];
  EXPECT_DEATH(computeForces(s), "not written in this force evaluation");
}

}  // namespace
}  // namespace polycrack

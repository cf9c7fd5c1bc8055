// The 3D rig's overlap guard (experiments3d/compression3d checkStability, sim3d/system3d
// deepestOverlap3D): a contact deeper than a quarter of the smaller particle's volume ends the run
// as unstable with one line that names the particle, the depth and the step.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "polycrack/config/config.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/sim3d/system3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

// The depth of the slots by hand: two pairs and a body contact over three particles of known
// volumes (m / rho).
TEST(OverlapGuard3D, DeepestOverlapIsTheVolumeOverTheSmallerParticles) {
  System3D s;
  s.constants.parameters.density = 2000.0;
  s.constants.mass = {2000.0 * 8e-6, 2000.0 * 1e-6, 2000.0 * 27e-6};  // volumes 8, 1, 27 cm^3
  s.state.position.resize(3);
  s.workspace.list.pairs = {{0, 1}, {0, 2}};
  s.workspace.pairSlot.resize(2);
  s.workspace.bodySlot.resize(3);  // one body
  EXPECT_EQ(deepestOverlap3D(s).fraction, 0.0) << "no active contact";

  s.workspace.pairSlot[1] = {{}, 4e-6, 1};  // 4 cm^3 between 0 (8) and 2 (27): half of particle 0
  DeepestOverlap3D d = deepestOverlap3D(s);
  EXPECT_DOUBLE_EQ(d.fraction, 0.5);
  EXPECT_EQ(d.particle, 0u);

  s.workspace.pairSlot[0] = {{}, 0.6e-6, 1};  // 0.6 cm^3 between 0 and 1 (1): 0.6 of particle 1
  d = deepestOverlap3D(s);
  EXPECT_DOUBLE_EQ(d.fraction, 0.6);
  EXPECT_EQ(d.particle, 1u);

  s.workspace.bodySlot[2] = {{}, {}, 27e-6 * 0.7, 1};  // the body on particle 2: 0.7 of it
  d = deepestOverlap3D(s);
  EXPECT_DOUBLE_EQ(d.fraction, 0.7);
  EXPECT_EQ(d.particle, 2u);

  s.workspace.bodySlot[2].active = 0;  // an inactive slot's volume is not read
  EXPECT_DOUBLE_EQ(deepestOverlap3D(s).fraction, 0.6);
}

// The runaway cube of tests/regression/data/unstable3d.toml (its comment says why it stops at
// step 10): the guard ends the run there.
TEST(OverlapGuard3D, ARunawayOverlapEndsTheRunAsUnstable) {
  std::ifstream in(fs::path(POLYCRACK_SOURCE_DIR) / "tests" / "regression" / "data" / "unstable3d.toml");
  ASSERT_TRUE(in) << "tests/regression/data/unstable3d.toml is missing";
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const SimulationParameters p = parseConfig(text, "unstable3d.toml", {});
  const Specimen3D specimen = generateSpecimen3D(p.specimen);
  Compression3DTest test(p, specimen);
  while (test.advance()) {
  }
  ASSERT_EQ(test.endReason(), EndReason::Unstable);
  const InstabilityReport& report = test.instability();
  EXPECT_EQ(report.step, 10);
  const DeepestOverlap3D deepest = deepestOverlap3D(test.system());
  EXPECT_GT(deepest.fraction, Compression3DTest::kMaxOverlapFraction);
  EXPECT_EQ(report.particle, deepest.particle);
  const std::string named = "particle " + std::to_string(deepest.particle) + " overlaps by";
  for (const std::string& fragment :
       std::vector<std::string>{named, "of its volume", "at step 10", "limit 25 %", "reduce run.time_step_safety"}) {
    EXPECT_NE(report.message.find(fragment), std::string::npos) << fragment << " in: " << report.message;
  }
  EXPECT_EQ(test.series().rowCount(), 0u) << "no row of the unstable interval";
}

}  // namespace
}  // namespace polycrack

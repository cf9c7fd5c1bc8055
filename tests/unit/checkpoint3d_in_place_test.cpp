// A restore of the 3D compression (Compression3DTest::loadState through restoreCheckpointPayload:
// the run policy's return to the last good state, a resume) writes into the arrays the test
// already has, so that a view of them (the Python module's numpy arrays of a 3D test,
// docs/python.md) stays valid and shows the restored state: every per-particle and per-bond array
// of the System's state keeps its address and holds the saved values bit for bit.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "support/in_place_arrays.hpp"

namespace polycrack {
namespace {

// examples/cube3d.toml's cube on 64 cells of 25 mm, loaded at 2 m/s: its first breaks at row 24.
SimulationParameters cubeParameters() {
  return loadConfig(POLYCRACK_SOURCE_DIR "/examples/cube3d.toml",
                    {"specimen.particle_size=0.025", "loading.velocity=2.0", "output.vtk_every=0", "run.threads=1"});
}

std::vector<testing::StateArray> stateArrays(const System3DState& x) {
  return {
      {"position", x.position.data(), x.position.size() * sizeof(Vec3)},
      {"velocity", x.velocity.data(), x.velocity.size() * sizeof(Vec3)},
      {"force", x.force.data(), x.force.size() * sizeof(Vec3)},
      {"torque", x.torque.data(), x.torque.size() * sizeof(Vec3)},
      {"orientation", x.orientation.data(), x.orientation.size() * sizeof(Quaternion)},
      {"rotation momentum", x.rotationMomentum.data(), x.rotationMomentum.size() * sizeof(Quaternion)},
      {"bond broken flags", x.bondBroken.data(), x.bondBroken.size()},
  };
}

TEST(Checkpoints3D, RestoreWritesIntoTheArraysInPlace) {
  const SimulationParameters parameters = cubeParameters();
  const Specimen3D specimen = generateSpecimen3D(parameters.specimen);
  Compression3DTest test(parameters, specimen);
  const System3DState& x = test.system().state;
  while (x.breaks.empty()) ASSERT_TRUE(test.advance()) << "the cube breaks bonds before its end";
  std::string payload;
  encodeCheckpointPayload(test, parameters, {}, &payload);
  const System3DState saved = x;
  const std::size_t savedRows = test.series().rowCount();
  while (x.breaks.size() < saved.breaks.size() + 10) ASSERT_TRUE(test.advance()) << "the rows after it break more";
  ASSERT_NE(x.position, saved.position);
  const std::vector<testing::StateArray> before = stateArrays(x);
  restoreCheckpointPayload(payload, "test", test);
  testing::expectRestoredInPlace(before, stateArrays(x), stateArrays(saved));
  EXPECT_EQ(x.step, saved.step);
  EXPECT_EQ(x.breaks.size(), saved.breaks.size());
  EXPECT_EQ(test.series().rowCount(), savedRows);
}

}  // namespace
}  // namespace polycrack

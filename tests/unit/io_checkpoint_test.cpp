// Checkpoints in process (checkpoint/checkpoint, sim/system_state, experiments/lab_test_state): a test
// restored from a checkpoint re-encodes to the same bytes and continues bit for bit as the run
// it was taken from; every kind of damage is refused with a message; malformed payloads with a
// valid checksum throw and never crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <random>

#include "polycrack/checkpoint/checkpoint.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/sim/system_state.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/in_place_arrays.hpp"
#include "support/surface_bonds.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

// 64 particles, collapse after 16 rows of 100 steps; bars break from about row 8.
SimulationParameters smallParameters(std::uint64_t seed = 3) {
  SimulationParameters p;
  p.specimen.width = p.specimen.height = 0.04;
  p.specimen.particleSize = 0.005;
  p.specimen.seed = seed;
  p.loading.velocity = 1.0;
  p.run.maxDisplacement = 0.002;
  p.output.every = 100;
  return p;
}

std::string payloadOf(const LabTest& test, const SimulationParameters& p) {
  std::string payload;
  encodeCheckpointPayload(test, p, {1.5, {{0.25, "particles_000000100.vtp", 0}, {0.25, "bars_000000100.vtp", 1}}},
                          &payload);
  return payload;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "(no CheckpointError)";
}

class Checkpoints : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    parameters_ = new SimulationParameters(smallParameters());
    specimen_ = new Specimen(generateSpecimen(parameters_->specimen));
  }
  static void TearDownTestSuite() {
    delete parameters_;
    delete specimen_;
  }
  static const SimulationParameters& parameters() { return *parameters_; }
  static const Specimen& specimen() { return *specimen_; }

  // The sealed checkpoint after `rows` rows.
  static std::string checkpointAfter(std::size_t rows) {
    LabTest test(parameters(), specimen());
    for (std::size_t r = 0; r < rows; ++r) EXPECT_TRUE(test.advance());
    return sealCheckpoint(payloadOf(test, parameters()));
  }

  static SimulationParameters* parameters_;
  static Specimen* specimen_;
};
SimulationParameters* Checkpoints::parameters_ = nullptr;
Specimen* Checkpoints::specimen_ = nullptr;

// Runs `p` uninterrupted and from checkpoints taken before any break, around the first breaks
// and after the peak: each restored test re-encodes to the checkpoint's bytes and ends in the
// same state, bit for bit.
void expectRestoredTestsContinueBitForBit(const SimulationParameters& p, const Specimen& specimen) {
  LabTest reference(p, specimen);
  while (reference.advance()) {
  }
  ASSERT_TRUE(reference.endReason() == EndReason::Collapse || reference.endReason() == EndReason::Separated)
      << endReasonName(reference.endReason());
  ASSERT_GT(reference.system().breaks.size(), 0u);

  // Before any break, around the first breaks and after the peak (of the compression test's 16
  // rows: 0, 3, 9, 13).
  const std::size_t n = reference.series().rowCount();
  for (std::size_t rows : {std::size_t{0}, 3 * n / 16, 9 * n / 16, 13 * n / 16}) {
    SCOPED_TRACE("checkpoint after row " + std::to_string(rows));
    LabTest interrupted(p, specimen);
    for (std::size_t r = 0; r < rows; ++r) ASSERT_TRUE(interrupted.advance());
    const std::string sealed = sealCheckpoint(payloadOf(interrupted, p));
    const Checkpoint checkpoint = decodeCheckpoint(sealed, "test.bin");
    EXPECT_EQ(checkpoint.version, kCheckpointFormatVersion);
    EXPECT_EQ(checkpoint.configToml, parametersToToml(p));
    const SimulationParameters reread = parseConfig(checkpoint.configToml, "test.bin", {});
    EXPECT_EQ(parametersToJson(reread), parametersToJson(p)) << "the config round-trips";

    LabTest resumed(reread, generateSpecimen(reread.specimen));
    const CheckpointRunInfo info = restoreCheckpoint(checkpoint, resumed);
    EXPECT_EQ(info.wallSeconds, 1.5);
    ASSERT_EQ(info.frames.size(), 2u);
    EXPECT_EQ(info.frames[1].file, "bars_000000100.vtp");
    EXPECT_EQ(info.frames[1].part, 1);
    // Everything that was saved was restored: the restored test encodes to the same bytes.
    EXPECT_TRUE(payloadOf(resumed, reread) == checkpoint.payload) << "restore is incomplete";

    while (resumed.advance()) {
    }
    EXPECT_EQ(resumed.endReason(), reference.endReason());
    EXPECT_EQ(resumed.series().rowCount(), reference.series().rowCount());
    EXPECT_EQ(resumed.system().breaks.size(), reference.system().breaks.size());
    // The whole state at the end, series rows, breaks, snapshots and RVE fields included.
    EXPECT_TRUE(payloadOf(resumed, reread) == payloadOf(reference, p)) << "the continued run differs";
  }
}

TEST_F(Checkpoints, RestoredTestContinuesBitForBit) { expectRestoredTestsContinueBitForBit(parameters(), specimen()); }

// The other tests of the rig (experiments/): the strips of a Brazilian disc, and the grips of a
// tension prism, whose glued particles and end criterion (separation) are state of the test.
TEST(CheckpointsOfTheRig, RestoredBrazilianTestContinuesBitForBit) {
  SimulationParameters p;
  p.test.kind = TestKind::Brazilian;
  p.specimen.diameter = p.specimen.width = p.specimen.height = 0.04;
  p.specimen.disc = true;
  p.specimen.particleSize = 0.004;
  p.loading.velocity = 1.0;
  p.run.maxDisplacement = 0.001;
  p.output.every = 100;
  expectRestoredTestsContinueBitForBit(p, generateSpecimen(p.specimen));
}

TEST(CheckpointsOfTheRig, RestoredTensionTestContinuesBitForBit) {
  SimulationParameters p;
  p.test.kind = TestKind::Tension;
  p.specimen.width = 0.02;
  p.specimen.height = 0.04;
  p.specimen.particleSize = 0.0025;
  p.loading.velocity = 1.0;
  p.run.maxDisplacement = 0.001;
  p.output.every = 50;
  expectRestoredTestsContinueBitForBit(p, generateSpecimen(p.specimen));
}

// Three-point bending: the nose, the supports and the crack mouth's material points.
TEST(CheckpointsOfTheRig, RestoredBendingTestContinuesBitForBit) {
  SimulationParameters p;
  p.test.kind = TestKind::Bending;
  p.specimen.width = 0.06;
  p.specimen.height = 0.02;
  p.specimen.particleSize = 0.0025;
  p.specimen.notchDepth = 0.005;
  p.loading.velocity = 1.0;
  p.run.maxDisplacement = 0.002;
  p.output.every = 50;
  expectRestoredTestsContinueBitForBit(p, generateSpecimen(p.specimen));
}

// A 4 cm square of 5 mm particles on the biaxial rig, loaded at 1 m/s to collapse.
SimulationParameters biaxialCheckpointParameters() {
  SimulationParameters p;
  p.test.kind = TestKind::Biaxial;
  p.specimen.width = p.specimen.height = 0.04;
  p.specimen.particleSize = 0.005;
  p.loading.velocity = 1.0;
  p.run.maxDisplacement = 0.004;
  p.output.every = 50;
  return p;
}

// The biaxial test with a constant confinement: its lateral servos' filtered forces and the axial
// platen's prescribed velocity (zero until the confinement is reached) are state.
TEST(CheckpointsOfTheRig, RestoredBiaxialTestContinuesBitForBit) {
  SimulationParameters p = biaxialCheckpointParameters();
  p.loading.lateralPressure = 1e6;
  expectRestoredTestsContinueBitForBit(p, generateSpecimen(p.specimen));
}

// The biaxial test under proportional loading: its lateral servos' filtered forces, their own
// and the upper platen's that they follow, are state.
TEST(CheckpointsOfTheRig, RestoredProportionalBiaxialTestContinuesBitForBit) {
  SimulationParameters p = biaxialCheckpointParameters();
  p.loading.stressRatio = 0.1;
  expectRestoredTestsContinueBitForBit(p, generateSpecimen(p.specimen));
}

// The beams with the failure surface: their state (d, lambda_max per bond, "bond law state") is
// in the checkpoint, and a run resumed before, while and after its bonds soften and break
// continues bit for bit. Strengths that soften bonds before the peak and break them after it:
// f_t 5 MPa (2.9e-4 at E_b 17.5 GPa), G_F 5 N/m (l_ch 7 mm, m about 0.2 for the 5 mm bonds).
TEST_F(Checkpoints, RestoredSurfaceTestContinuesBitForBit) {
  SimulationParameters p = parameters();
  testing::useFailureSurface(&p, 5.0e6, 13.5e6, 50.0e6, 5.0);  // f_t, f_s, f_c [Pa], G_F [N/m]
  expectRestoredTestsContinueBitForBit(p, specimen());
}

TEST_F(Checkpoints, RestoredTestWithPlatenSpringsContinuesBitForBit) {
  // The platens' tangential springs are history: xi of every platen contact is in the checkpoint.
  SimulationParameters p = parameters();
  p.loading.platenShearStiffness = 7.5e9;
  p.loading.platenFriction = 0.6;
  expectRestoredTestsContinueBitForBit(p, specimen());
}

TEST_F(Checkpoints, FileRoundTripAndAtomicWrite) {
  const fs::path dir = fs::temp_directory_path() / ("polycrack_checkpoint_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string sealed = checkpointAfter(2);
  writeCheckpointFile(dir / kCheckpointFileName, sealed);
  const Checkpoint c = readCheckpointFile(dir / kCheckpointFileName);
  EXPECT_EQ(c.payload, sealed.substr(kCheckpointHeaderBytes));
  EXPECT_EQ(c.writer.rfind("polycrack ", 0), 0u) << c.writer;
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u) << "no temporary file left behind";
  EXPECT_NE(messageOf([&] { (void)readCheckpointFile(dir / "missing.bin"); }).find("cannot open the checkpoint"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST_F(Checkpoints, DamageIsRefusedWithAMessage) {
  const std::string good = checkpointAfter(2);
  const auto refuse = [](std::string bytes) { return messageOf([&] { (void)decodeCheckpoint(bytes, "cp.bin"); }); };
  EXPECT_NE(refuse("").find("cp.bin: empty file"), std::string::npos);
  EXPECT_NE(refuse("[specimen]\nwidth = 0.1\n").find("not a polycrack checkpoint"), std::string::npos);
  // Every cut is detected: inside the magic, the header, the payload; one byte short.
  for (std::size_t cut : {std::size_t{3}, std::size_t{8}, std::size_t{31}, std::size_t{32}, good.size() / 2,
                          good.size() - 1}) {
    EXPECT_NE(refuse(good.substr(0, cut)).find("truncated checkpoint"), std::string::npos) << "cut at " << cut;
  }
  EXPECT_NE(refuse(good + "x").find("trailing bytes"), std::string::npos);
  // Any flipped byte of the payload breaks the checksum.
  for (std::size_t at : {kCheckpointHeaderBytes, good.size() / 3, good.size() - 1}) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x01);
    EXPECT_NE(refuse(bad).find("checksum mismatch"), std::string::npos) << "flip at " << at;
  }
  std::string checksum = good;
  checksum[24] = static_cast<char>(checksum[24] ^ 0x80);
  EXPECT_NE(refuse(checksum).find("checksum mismatch"), std::string::npos);
  std::string newer = good;
  newer[8] = static_cast<char>(kCheckpointFormatVersion + 1);
  EXPECT_NE(refuse(newer).find("newer polycrack (checkpoint format version " +
                               std::to_string(kCheckpointFormatVersion + 1)),
            std::string::npos)
      << refuse(newer);
  std::string older = good;
  older[8] = static_cast<char>(kCheckpointFormatVersion - 1);
  EXPECT_NE(refuse(older).find("older polycrack"), std::string::npos) << refuse(older);
  std::string zero = good;
  zero[8] = 0;
  EXPECT_NE(refuse(zero).find("version 0"), std::string::npos);
}

TEST_F(Checkpoints, AnotherSpecimenIsRefused) {
  const Checkpoint checkpoint = decodeCheckpoint(checkpointAfter(2), "cp.bin");
  // Same counts, other lattice: only the fingerprint can tell.
  const SimulationParameters other = smallParameters(4);
  LabTest test(other, generateSpecimen(other.specimen));
  ASSERT_EQ(test.system().particleCount(), LabTest(parameters(), specimen()).system().particleCount());
  EXPECT_NE(messageOf([&] { (void)restoreCheckpoint(checkpoint, test); }).find("differs from the one it was written from"),
            std::string::npos);
  SimulationParameters finer = smallParameters();
  finer.specimen.particleSize = 0.004;
  LabTest finerTest(finer, generateSpecimen(finer.specimen));
  EXPECT_NE(messageOf([&] { (void)restoreCheckpoint(checkpoint, finerTest); }).find("cannot resume"), std::string::npos);
}

// The encoding with the specimen's fingerprint given (as a run gives it, computed once) is the
// encoding that computes it, byte for byte, after any number of rows: the fingerprint covers only
// data that a run does not change. A wrong one is written as given and refused on restore.
TEST_F(Checkpoints, GivenFingerprintEncodesTheSameBytes) {
  LabTest test(parameters(), specimen());
  const std::uint64_t fingerprint = systemFingerprint(test.system());
  const CheckpointRunInfo info{1.5, {}};
  std::size_t rows = 0;
  do {
    std::string computed, given;
    encodeCheckpointPayload(test, parameters(), info, &computed);
    encodeCheckpointPayload(test, parameters(), info, fingerprint, &given);
    EXPECT_TRUE(computed == given) << "row " << rows;
    ++rows;
  } while (test.advance());
  ASSERT_EQ(test.endReason(), EndReason::Collapse) << "the rows should run to collapse, through the breaks";
  ASSERT_GT(test.system().breaks.size(), 0u);
  std::string wrong;
  encodeCheckpointPayload(test, parameters(), info, fingerprint ^ 1u, &wrong);
  LabTest other(parameters(), specimen());
  EXPECT_NE(messageOf([&] { (void)restoreCheckpoint(decodeCheckpoint(sealCheckpoint(wrong), "cp.bin"), other); })
                .find("differs from the one it was written from"),
            std::string::npos);
}

// A restore writes into the arrays the test already has, so that a view of them (the Python
// module's numpy arrays, docs/python.md) stays valid and shows the restored state: every
// per-particle and per-bond array keeps its address, and holds the saved values bit for bit.
TEST_F(Checkpoints, RestoreWritesIntoTheArraysInPlace) {
  LabTest test(parameters(), specimen());
  for (int r = 0; r < 9; ++r) ASSERT_TRUE(test.advance());
  const std::string payload = payloadOf(test, parameters());
  const System saved = test.system();
  const System& s = test.system();
  while (s.breaks.size() == saved.breaks.size()) ASSERT_TRUE(test.advance()) << "the rows after it must break bars";
  ASSERT_NE(s.position, saved.position);
  const auto arrays = [](const System& x) {
    return std::vector<testing::StateArray>{
        {"position", x.position.data(), x.position.size() * sizeof(Vec2)},
        {"velocity", x.velocity.data(), x.velocity.size() * sizeof(Vec2)},
        {"angle", x.angle.data(), x.angle.size() * sizeof(double)},
        {"angular velocity", x.angularVelocity.data(), x.angularVelocity.size() * sizeof(double)},
        {"external force", x.externalForce.data(), x.externalForce.size() * sizeof(Vec2)},
        {"force", x.force.data(), x.force.size() * sizeof(Vec2)},
        {"torque", x.torque.data(), x.torque.size() * sizeof(double)},
        {"bond broken flags", x.bonds.broken.data(), x.bonds.broken.size()},
        {"bond strain", x.bonds.strain.data(), x.bonds.strain.size() * sizeof(double)},
        {"bond force", x.bonds.forceOnFirst.data(), x.bonds.forceOnFirst.size() * sizeof(Vec2)},
    };
  };
  const std::vector<testing::StateArray> before = arrays(s);
  restoreCheckpointPayload(payload, "test", test);
  testing::expectRestoredInPlace(before, arrays(s), arrays(saved));
  EXPECT_EQ(s.stepCount, saved.stepCount);
  EXPECT_EQ(s.breaks.size(), saved.breaks.size());
}

// Damage behind a valid checksum (a bug, or a crafted file): every cut of the payload and
// random byte changes are refused with CheckpointError or load harmlessly; never a crash, and
// nothing is allocated beyond the size of the payload (checked by the sanitizers in CI).
TEST_F(Checkpoints, MalformedPayloadBehindAValidChecksumNeverCrashes) {
  const std::string payload = decodeCheckpoint(checkpointAfter(9), "cp.bin").payload;
  LabTest scratch(parameters(), specimen());
  std::size_t refused = 0, tried = 0;
  for (std::size_t cut = 0; cut < payload.size(); cut += 1 + payload.size() / 300) {
    ++tried;
    const std::string bytes = sealCheckpoint(payload.substr(0, cut));
    try {
      (void)restoreCheckpoint(decodeCheckpoint(bytes, "cut.bin"), scratch);
    } catch (const CheckpointError&) {
      ++refused;
    }
  }
  EXPECT_EQ(refused, tried) << "every cut payload is refused";
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 300; ++trial) {
    std::string bytes = payload;
    for (int k = 0; k < 4; ++k) {
      bytes[random() % bytes.size()] = static_cast<char>(random() & 0xff);
    }
    try {
      (void)restoreCheckpoint(decodeCheckpoint(sealCheckpoint(bytes), "mutated.bin"), scratch);
    } catch (const CheckpointError&) {
    }
  }
}

}  // namespace
}  // namespace polycrack

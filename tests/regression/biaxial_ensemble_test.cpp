// A tiny biaxial ensemble end to end: `polycrack ensemble examples/biaxial.toml --seeds 1
// --sweep loading.stress_ratio=0,0.5` on a 4 cm square of 5 mm particles (64) to 0.2 mm of
// platen travel draws pictures/biaxial_envelope.png from the realisations' own summary.json
// (the picture's points themselves: tests/regression/biaxial_envelope_test.cpp). Skipped when
// /usr/bin/python3 lacks matplotlib.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

TEST(BiaxialEnsemble, StressRatioSweepDrawsTheEnvelope) {
  if (!testing::pythonHas("matplotlib, numpy")) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  testing::TempDir work("biaxial_ensemble", "sweep");
  const testing::ProcessResult r = testing::runPolycrack(
      {"ensemble", POLYCRACK_SOURCE_DIR "/examples/biaxial.toml", "--seeds", "1", "--sweep",
       "loading.stress_ratio=0,0.5", "--out", "ens", "--quiet", "--threads", "1", "--set", "specimen.width=0.04",
       "--set", "specimen.height=0.04", "--set", "loading.velocity=0.2", "--set", "run.max_displacement=0.0002",
       "--set", "output.every=200", "--set", "output.vtk_every=0", "--set", "output.checkpoint_every=0"},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const fs::path pictures = work.path() / "ens" / "pictures";
  EXPECT_GT(fs::file_size(pictures / "biaxial_envelope.png"), 10000u);
  EXPECT_FALSE(fs::exists(pictures / "peak_stress_vs_particles.png")) << "not a particle-size sweep";
}

}  // namespace
}  // namespace polycrack

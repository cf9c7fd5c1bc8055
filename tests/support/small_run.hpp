#pragma once
// The `--set` options that cut examples/quick.toml to a 4 cm specimen of 5 mm particles (64):
// peak, post-peak branch and collapse within a few seconds, every picture and plot drawn, no VTK
// frames but the final one, no checkpoints.
#include <string>
#include <vector>

#include "polycrack/model/parameters.hpp"

namespace polycrack::testing {

// The same small specimen as parameters, for tests that run the library directly: a 4 cm square
// of 5 mm particles (seed 3, 64 particles), the other parameters at their defaults.
inline SimulationParameters smallCompressionParameters() {
  SimulationParameters p;
  p.specimen.width = p.specimen.height = 0.04;
  p.specimen.particleSize = 0.005;
  p.specimen.seed = 3;
  return p;
}

// The biaxial test on a 4 cm square of 4 mm particles (100, seed 2) at 0.2 m/s (the peak after
// some thirty wave transits), a row every 100 steps, 0.3 mm of travel; no confinement set.
inline SimulationParameters smallBiaxialParameters() {
  SimulationParameters p;
  p.test.kind = TestKind::Biaxial;
  p.specimen.width = p.specimen.height = 0.04;
  p.specimen.particleSize = 0.004;
  p.specimen.seed = 2;
  p.loading.velocity = 0.2;
  p.run.maxDisplacement = 0.0003;
  p.output.every = 100;
  return p;
}

inline std::vector<std::string> smallQuickRunOverrides() {
  return {"--set", "specimen.width=0.04", "--set", "specimen.height=0.04", "--set", "specimen.seed=3",
          "--set", "output.every=100",   "--set", "output.vtk_every=0",   "--set", "output.checkpoint_every=0"};
}

}  // namespace polycrack::testing

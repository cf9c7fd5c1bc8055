// The 3D time step against the cell size (docs/model.md section 12, "The time step in 3D"): the
// undamped bound's dt = 2 / omega_max scales with the cell size a (omega^2 ~ E a / (rho a^3)),
// while a mass-proportional damper's row gamma_r does not depend on a, so a damper that limits the
// step fixes dt at about 2 / gamma_r whatever the cell. With the 3D defaults of the contact's
// dampers (a tenth of the plane's rates) the step keeps most of its undamped value at 5 mm cells
// and grows with the cell (less than linearly: the bonds' own damper, 1e5 / s, takes part at 1 cm);
// the plane's rates would hold it within 20 % of one value at a quarter of the undamped step.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "polycrack/config/config.hpp"
#include "polycrack/experiments3d/compression3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {
namespace {

// dt of the 3D compression test of a 5 cm cube of cells of side a, the default material, and the
// extra keys.
double timeStepOf(double a, const std::string& extra) {
  const std::string text = "[specimen]\ndimensions = 3\nwidth = 0.05\nheight = 0.05\ndepth = 0.05\nparticle_size = " +
                           std::to_string(a) + "\nseed = 2\n" + extra;
  const SimulationParameters p = parseConfig(text, "cube3d.toml", {});
  const Specimen3D specimen = generateSpecimen3D(p.specimen);
  const Compression3DTest test(p, specimen);
  return test.system().state.timeStep;
}

TEST(TimeStep3DCellSize, GrowsWithTheCellUnderTheDefaultDampers) {
  const std::string undampedKeys =
      "[material]\nnormal_damping = 0.0\ntangential_damping = 0.0\n[bonds]\ndamping = 0.0\n";
  const std::string planeRates = "[material]\nnormal_damping = 1e5\ntangential_damping = 1e5\n";
  double undamped[2], defaults[2], plane[2];
  const double sizes[2] = {0.005, 0.01};
  for (int s = 0; s < 2; ++s) {
    undamped[s] = timeStepOf(sizes[s], undampedKeys);
    defaults[s] = timeStepOf(sizes[s], "");
    plane[s] = timeStepOf(sizes[s], planeRates);
    std::printf("a = %g m: dt undamped %.4g s, default dampers %.4g s (%.2f of it), the plane's rates %.4g s (%.2f)\n",
                sizes[s], undamped[s], defaults[s], defaults[s] / undamped[s], plane[s], plane[s] / undamped[s]);
  }
  // undamped, the step follows the cell (a linear scaling gives 2, measured 2.37: the two
  // lattices differ in their slivers, which set the bound)
  EXPECT_GT(undamped[1] / undamped[0], 1.6);
  // the default dampers leave most of the undamped step at the finer cell, and the step grows
  // with the cell (measured 0.72 of the undamped step and a ratio of 1.38)
  EXPECT_GT(defaults[0] / undamped[0], 0.6);
  EXPECT_GT(defaults[1] / defaults[0], 1.25);
  // the plane's rates hold the step near 2 / gamma_r at both sizes (measured ratio 1.11)
  EXPECT_LT(plane[1] / plane[0], 1.2);
  EXPECT_LT(plane[0] / undamped[0], 0.35);
}

}  // namespace
}  // namespace polycrack

// The elastic Brazilian disc (experiments/brazilian): across the central half of the loaded
// diameter the RVE stress sigma_xx (analysis/rve_fields, Hill's average) equals the closed form
// 2 P / (pi D d) of a disc under two opposite line loads (Hertz 1883; Timoshenko & Goodier,
// Theory of Elasticity, section 41), within 15 % (the tolerance), while the disc is
// loaded to a third of its splitting load. The strips (b = D / 15) lower the centre's stress by
// (1 - (b / D)^2)^(3/2) = 0.993 (Hondros 1959), and an RVE of radius r averages the field, which
// falls off the diameter as ((D^2 - 4 x^2) / (D^2 + 4 x^2))^2: a 10 cm disc of 2.5 mm particles
// (about 1,250) and r = 3 a = 7.5 mm keep both within a few per cent. Measured: 0.95-0.97.
// Slow (about 10 s): labelled `slow`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

TEST(BrazilianElastic, CentralStressIsTheClosedFormOfTheLoadedDisc) {
  SimulationParameters p;
  p.test.kind = TestKind::Brazilian;
  p.specimen.diameter = p.specimen.width = p.specimen.height = 0.1;
  p.specimen.disc = true;
  p.specimen.particleSize = 0.0025;
  p.analysis.rveRadius = 0.0075;
  p.output.every = 250;
  LabTest test(p, generateSpecimen(p.specimen));
  // Up to 8 kN, about a third of the load at which the first bonds break under the strips
  // (about 13 kN for this disc): the elastic branch.
  const double target = 8e3;
  while (test.advance() && test.series().last(channel::kLoad) < target) {
  }
  ASSERT_EQ(test.endReason(), EndReason::Running);
  EXPECT_EQ(test.system().breaks.size(), 0u) << "the disc is still elastic";
  // The last rows above half the target load: every one within 15 %.
  const Series& s = test.series();
  const std::size_t load = s.channel(channel::kLoad), stress = s.channel(channel::kStress);
  const std::size_t centre = s.channel(channel::kSigmaXxCentre);
  int rows = 0;
  for (std::size_t r = 0; r < s.rowCount(); ++r) {
    if (s.at(r, load) < 0.5 * target) continue;
    const double closedForm = 2.0 * s.at(r, load) / (std::numbers::pi * p.specimen.diameter * p.specimen.thickness);
    EXPECT_NEAR(s.at(r, stress), closedForm, 1e-12 * closedForm);
    const double ratio = s.at(r, centre) / closedForm;
    std::printf("load %.0f N: sigma_xx at the centre %.4g MPa, 2 P / (pi D d) %.4g MPa, ratio %.3f\n",
                s.at(r, load), 1e-6 * s.at(r, centre), 1e-6 * closedForm, ratio);
    EXPECT_NEAR(ratio, 1.0, 0.15) << "row " << r;
    ++rows;
  }
  EXPECT_GE(rows, 3);
}

}  // namespace
}  // namespace polycrack

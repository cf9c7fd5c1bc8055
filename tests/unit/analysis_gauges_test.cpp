// The laboratory gauges (analysis/gauges) on imposed affine displacement fields u = H x + c.
// Closed form: a band's mean displacement is H (mean initial centroid) + c, so
//   longitudinal = H_yy + H_yx (xbar_top - xbar_bottom) / (ybar_top - ybar_bottom)
//   lateral      = H_xx + H_xy (ybar_right - ybar_left) / (xbar_right - xbar_left)
// with the band means computed here independently from the initial centroids. A uniform stretch
// gives exactly H_yy and H_xx; a translation gives zero; the ratio is -lateral / longitudinal.
// Tolerance 1e-12 relative (round-off of means over some tens of particles).
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/analysis/gauges.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

struct Tensor {
  double xx, xy, yx, yy;  // u_x = xx x + xy y, u_y = yx x + yy y
};

class GaugesOnAffineFields : public ::testing::Test {
 protected:
  void SetUp() override {
    parameters_.specimen.width = 0.03;
    parameters_.specimen.height = 0.04;
    parameters_.specimen.particleSize = 0.002;
    parameters_.specimen.seed = 5;
    system_ = buildSystem(generateSpecimen(parameters_.specimen), parameters_);
    bands_ = makeGaugeBands(system_, {0.0, 0.0}, {0.03, 0.04}, 0.004);
  }

  void impose(const Tensor& h, Vec2 c) {
    for (std::uint32_t i = 0; i < system_.particleCount(); ++i) {
      const Vec2 x = system_.initialPosition[i];
      system_.position[i] = x + Vec2{h.xx * x.x + h.xy * x.y, h.yx * x.x + h.yy * x.y} + c;
    }
  }

  // Mean initial centroid of the particles whose centroid lies in the given band.
  Vec2 bandMean(bool (*inBand)(Vec2)) const {
    Vec2 sum{};
    int n = 0;
    for (const Vec2& x : system_.initialPosition) {
      if (!inBand(x)) continue;
      sum += x;
      ++n;
    }
    EXPECT_GT(n, 5);
    return (1.0 / n) * sum;
  }

  SimulationParameters parameters_;
  System system_;
  GaugeBands bands_;
};

bool top(Vec2 x) { return x.y > 0.036; }
bool bottom(Vec2 x) { return x.y < 0.004; }
bool right(Vec2 x) { return x.x > 0.026; }
bool left(Vec2 x) { return x.x < 0.004; }

TEST_F(GaugesOnAffineFields, UniformStretchIsMeasuredExactly) {
  const Tensor h{2.0e-4, 0.0, 0.0, -1.0e-3};
  impose(h, {3.0e-4, -2.0e-4});  // a rigid translation on top changes nothing
  const GaugeStrains g = measureGauges(system_, bands_);
  EXPECT_NEAR(g.longitudinal, h.yy, 1e-12 * std::abs(h.yy));
  EXPECT_NEAR(g.lateral, h.xx, 1e-12 * std::abs(h.xx));
  EXPECT_NEAR(g.ratio, 0.2, 1e-11);
}

TEST_F(GaugesOnAffineFields, TranslationGivesNoStrain) {
  impose({0.0, 0.0, 0.0, 0.0}, {1.0e-3, -4.0e-3});
  const GaugeStrains g = measureGauges(system_, bands_);
  EXPECT_NEAR(g.longitudinal, 0.0, 1e-15);
  EXPECT_NEAR(g.lateral, 0.0, 1e-15);
}

TEST_F(GaugesOnAffineFields, GeneralAffineFieldMatchesTheClosedForm) {
  const Tensor h{3.0e-4, -7.0e-4, 5.0e-4, -1.2e-3};  // stretch, shear and a small rotation
  impose(h, {-1.0e-4, 2.0e-4});
  const Vec2 t = bandMean(top), b = bandMean(bottom), r = bandMean(right), l = bandMean(left);
  const double longitudinal = h.yy + h.yx * (t.x - b.x) / (t.y - b.y);
  const double lateral = h.xx + h.xy * (r.y - l.y) / (r.x - l.x);
  const GaugeStrains g = measureGauges(system_, bands_);
  EXPECT_NEAR(g.longitudinal, longitudinal, 1e-12 * std::abs(longitudinal));
  EXPECT_NEAR(g.lateral, lateral, 1e-12 * std::abs(lateral));
  EXPECT_NEAR(g.ratio, -lateral / longitudinal, 1e-11 * std::abs(lateral / longitudinal));
  EXPECT_NEAR(bands_.initialHeight, t.y - b.y, 1e-15);
  EXPECT_NEAR(bands_.initialWidth, r.x - l.x, 1e-15);
}

}  // namespace
}  // namespace polycrack

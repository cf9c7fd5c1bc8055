// The particles' travel (contact/particle_travel): between any two evaluations every vertex of a
// particle's world polygon, computed as the step computes it (x + R(phi) v), has moved by at most
// T(t) - T(t_c), under random drifts and turns, jumps set from outside the integrator, and far
// from the origin (where the rounding of the coordinates is largest); T never decreases, and
// grows even when the particle stands still (rounded upwards).
#include "polycrack/contact/particle_travel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "polycrack/core/rng.hpp"
#include "polycrack/core/vec2.hpp"

namespace polycrack {
namespace {

// One evaluation of the travel as the step's placement makes it (sim/step): started from the
// state at the first evaluation, then each particle's motion added.
void evaluateTravel(const std::vector<Vec2>& position, const std::vector<double>& angle,
                    const std::vector<double>& radius, ParticleTravel* travel) {
  const bool started = travelStarted(*travel, position.size());
  if (!started) startParticleTravel(travel, position.size());
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (started) {
      addParticleTravel(travel, i, position[i], angle[i], radius[i]);
    } else {
      restartParticleTravel(travel, i, position[i], angle[i]);
    }
  }
}

struct Body {
  std::vector<Vec2> local;  // vertices about the centroid [m]
  double radius = 0.0;      // largest |v| [m]
};

Body randomBody(Rng& rng) {
  Body b;
  const int n = 3 + static_cast<int>(rng.uniform(0.0, 8.0));
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * (k + rng.uniform(0.0, 0.9)) / n;
    const double r = 1.0e-3 * rng.uniform(0.5, 1.0);
    b.local.push_back({r * std::cos(a), r * std::sin(a)});
    b.radius = std::max(b.radius, r);
  }
  return b;
}

std::vector<Vec2> world(const Body& b, Vec2 x, double phi) {
  const Rotation r = Rotation::fromAngle(phi);
  std::vector<Vec2> out;
  for (Vec2 v : b.local) out.push_back(x + r.apply(v));
  return out;
}

TEST(ParticleTravel, BoundsEveryVertexDisplacementBetweenAnyTwoEvaluations) {
  Rng rng(21);
  for (double origin : {0.0, 1.0e3}) {
    constexpr int kParticles = 40, kEvaluations = 120;
    std::vector<Body> bodies;
    std::vector<Vec2> position;
    std::vector<double> angle, radius;
    for (int i = 0; i < kParticles; ++i) {
      bodies.push_back(randomBody(rng));
      position.push_back({origin + rng.uniform(-1.0, 1.0), origin + rng.uniform(-1.0, 1.0)});
      angle.push_back(rng.uniform(-M_PI, M_PI));
      radius.push_back(bodies.back().radius);
    }
    ParticleTravel travel;
    // history[t][i]: the vertices and T_i at evaluation t
    std::vector<std::vector<std::vector<Vec2>>> vertices;
    std::vector<std::vector<double>> travelled;
    double worstRatio = 0.0;
    for (int t = 0; t < kEvaluations; ++t) {
      if (t > 0) {
        for (int i = 0; i < kParticles; ++i) {
          const double kind = rng.uniform01();
          if (kind < 0.2) continue;  // stands still
          const double scale = kind < 0.9 ? 1.0e-7 : 1.0e-4;  // a small drift, or a jump
          position[i] += Vec2{scale * rng.uniform(-1.0, 1.0), scale * rng.uniform(-1.0, 1.0)};
          angle[i] += (scale / 1.0e-3) * rng.uniform(-1.0, 1.0);
        }
      }
      evaluateTravel(position, angle, radius, &travel);
      ASSERT_EQ(travel.travel.size(), static_cast<std::size_t>(kParticles));
      std::vector<std::vector<Vec2>> now;
      for (int i = 0; i < kParticles; ++i) now.push_back(world(bodies[i], position[i], angle[i]));
      for (int c = 0; c < t; ++c) {
        for (int i = 0; i < kParticles; ++i) {
          const double allowance = travel.travel[i] - travelled[c][i];
          ASSERT_GT(allowance, 0.0) << "T must grow at every evaluation";
          double moved = 0.0;
          for (std::size_t v = 0; v < now[i].size(); ++v) moved = std::max(moved, length(now[i][v] - vertices[c][i][v]));
          // The vertices are rounded at the coordinates' scale: that much is the margin's part.
          const double rounding = 8.0 * 1.1e-16 * (std::abs(origin) + 2.0);
          ASSERT_LE(moved, allowance + rounding) << "particle " << i << " from " << c << " to " << t;
          worstRatio = std::max(worstRatio, moved / allowance);
        }
      }
      vertices.push_back(now);
      travelled.push_back(travel.travel);
    }
    // The bound is not loose by orders of magnitude: some vertex comes near it.
    EXPECT_GT(worstRatio, 0.5) << "origin " << origin;
  }
}

TEST(ParticleTravel, NeverDecreasesAndStartsAtZero) {
  const std::vector<double> radius{1.0e-3, 2.0e-3};
  std::vector<Vec2> position{{0.0, 0.0}, {1.0, 1.0}};
  std::vector<double> angle{0.0, 0.5};
  ParticleTravel travel;
  evaluateTravel(position, angle, radius, &travel);
  EXPECT_EQ(travel.travel, (std::vector<double>{0.0, 0.0}));
  double last = 0.0;
  for (int t = 0; t < 1000; ++t) {
    position[1].x += 1.0e-9;
    angle[1] -= 1.0e-7;
    evaluateTravel(position, angle, radius, &travel);
    EXPECT_GT(travel.travel[0], last);  // the still particle's T creeps up by the rounding
    last = travel.travel[0];
  }
  EXPECT_LT(travel.travel[0], 1.0e-300);
  // The moving one: 1000 (1e-9 + 2e-3 x 1e-7) = 1.2e-6 m, to the rounding of x = 1 + k 1e-9 (each
  // step's shift is exact but off 1e-9 by up to half a unit of 1, 1.1e-16).
  EXPECT_NEAR(travel.travel[1], 1.2e-6, 1000 * 1.2e-16);
}

}  // namespace
}  // namespace polycrack

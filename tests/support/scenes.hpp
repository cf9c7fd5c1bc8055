#pragma once
// Small scenes for the physics tests: polygons and Systems built by hand.
#include <cmath>

#include "polycrack/core/rng.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack::testing {

// Axis-aligned rectangle centred at c.
inline ConvexPolygon rectangle(Vec2 c, double width, double height) {
  ConvexPolygon p;
  p.push(c + Vec2{-width / 2, -height / 2});
  p.push(c + Vec2{width / 2, -height / 2});
  p.push(c + Vec2{width / 2, height / 2});
  p.push(c + Vec2{-width / 2, height / 2});
  return p;
}

// Regular n-gon of circumradius r centred at c, first vertex at angle `phase`.
inline ConvexPolygon regularPolygon(int n, double r, Vec2 c, double phase = 0.0) {
  ConvexPolygon p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * M_PI * i / n;
    p.push(c + Vec2{r * std::cos(a), r * std::sin(a)});
  }
  return p;
}

// Random convex polygon with `n` vertices on an ellipse-like curve around c, radius about r:
// sorted random angles (at least a minimum gap) and radii in [0.8 r, 1.2 r], then kept convex by
// construction (vertices on an ellipse with random axes).
inline ConvexPolygon randomConvexPolygon(Rng& rng, int n, double r, Vec2 c) {
  const double ax = r * rng.uniform(0.8, 1.2), ay = r * rng.uniform(0.8, 1.2);
  const double rot = rng.uniform(0.0, 2.0 * M_PI);
  const Rotation rotation = Rotation::fromAngle(rot);
  ConvexPolygon p;
  const double offset = rng.uniform(0.0, 2.0 * M_PI);
  for (int i = 0; i < n; ++i) {
    const double a = offset + 2.0 * M_PI * (i + rng.uniform(-0.3, 0.3)) / n;
    p.push(c + rotation.apply(Vec2{ax * std::cos(a), ay * std::sin(a)}));
  }
  return p;
}

// A wall (a rigid body of infinite mass) from a polygon, moving at a prescribed velocity.
inline Body wall(const ConvexPolygon& polygon, double friction, Vec2 velocity = {}) {
  Body w;
  w.polygon = polygon;
  w.friction = friction;
  w.control.kind = BodyControlKind::Velocity;
  w.control.velocity = velocity;
  w.velocity = velocity;
  return w;
}

// Total linear momentum [kg m/s] and angular momentum about the origin [kg m^2/s].
inline Vec2 linearMomentum(const System& s) {
  Vec2 p{};
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) p += s.mass[i] * s.velocity[i];
  return p;
}
inline double angularMomentum(const System& s) {
  double l = 0.0;
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    l += s.mass[i] * cross(s.position[i], s.velocity[i]) + s.angularVelocity[i] / s.inverseInertia[i];
  }
  return l;
}

}  // namespace polycrack::testing

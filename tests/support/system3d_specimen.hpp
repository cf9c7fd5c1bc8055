#pragma once
// 3D Systems (sim3d/) of a generated box specimen for the tests of the 3D step: a free specimen
// with random velocities and spins, and a specimen between two platens pressing along y.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "polycrack/core/rng.hpp"
#include "polycrack/sim3d/step3d.hpp"
#include "support/bonded_specimen3d.hpp"

namespace polycrack::testing {

inline System3DParameters concrete3D(BondLaw3DKind kind) {
  System3DParameters p;
  p.density = 2400.0;
  p.bondKind = kind;
  p.bondMaterial.modulus = 30e9;
  p.bondMaterial.shearRatio = 0.25;
  p.bondMaterial.poissonRatio = 0.2;
  p.contact.stiffness = 30e9;
  p.friction = 0.3;
  p.timeStepSafety = 0.5;
  return p;
}

// Random velocities (`speed` m/s) and spins (`spin` rad/s) of every particle, seeded.
inline void randomMotion(System3D* s, double speed, double spin, std::uint64_t seed) {
  Rng rng(seed);
  for (std::size_t k = 0; k < s->particleCount(); ++k) {
    s->state.velocity[k] = speed * Vec3{rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5};
    const Vec3 omega = spin * Vec3{rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5};
    const Quaternion q = s->state.orientation[k];
    const Vec3 body = rotateInverse(q, omega);
    const Vec3 inv = s->constants.inversePrincipalInertia[k];
    s->state.rotationMomentum[k] = rotationMomentumOf(q, {body.x / inv.x, body.y / inv.y, body.z / inv.z});
  }
}

// The extents of a specimen's vertices [m].
inline void specimenExtents(const Specimen3D& s, Vec3* lo, Vec3* hi) {
  const double inf = std::numeric_limits<double>::infinity();
  *lo = {inf, inf, inf};
  *hi = {-inf, -inf, -inf};
  for (const Vec3& v : s.cells.vertices) {
    lo->x = std::min(lo->x, v.x), lo->y = std::min(lo->y, v.y), lo->z = std::min(lo->z, v.z);
    hi->x = std::max(hi->x, v.x), hi->y = std::max(hi->y, v.y), hi->z = std::max(hi->z, v.z);
  }
}

// Two platens on the specimen's faces y = lo.y and y = hi.y, wider than it by its cell size a:
// the lower one fixed, the upper one moving at -speed along y.
inline std::vector<RigBody3DSpec> platens3D(const Specimen3D& s, double speed, const ContactLaw3D& law,
                                            double friction) {
  Vec3 lo, hi;
  specimenExtents(s, &lo, &hi);
  const double a = s.particleSize;
  RigBody3DSpec lower;
  lower.name = "lower_platen";
  lower.lo = {lo.x - a, lo.y - a, lo.z - a};
  lower.hi = {hi.x + a, lo.y, hi.z + a};
  lower.law = law;
  lower.friction = friction;
  RigBody3DSpec upper = lower;
  upper.name = "upper_platen";
  upper.lo = {lo.x - a, hi.y, lo.z - a};
  upper.hi = {hi.x + a, hi.y + a, hi.z + a};
  upper.velocity = {0.0, -speed, 0.0};
  return {lower, upper};
}

}  // namespace polycrack::testing

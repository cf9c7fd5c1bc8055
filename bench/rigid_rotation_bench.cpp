// The rigid-body step in 3D (integrate/rigid_rotation, docs/model.md "Time integration in 3D"):
//   BM_RigidStep/<n>          one whole step of n particles: the first half kick and the drift
//                             (velocity Verlet for the centroid, the NO_SQUISH free rotor's five
//                             rotations and the renormalisation), then the second half kick,
//                             with constant forces and torques (no force evaluation),
//   BM_RigidTranslationOnly/<n>  the same step with the rotation's part left out (x, v only):
//                             what the rotation adds to the translation's cost.
// Counter "ns_per_particle": CPU time per particle and step. Random asymmetric bodies (I_k in
// 1..3 kg m^2 scaled, omega about 1 rad/s, dt = 1e-4 s), arrays of structure-of-arrays layout as
// the engine will hold them; n = 1000 fits L1/L2, 64000 streams from memory.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "polycrack/core/rng.hpp"
#include "polycrack/integrate/rigid_rotation.hpp"

namespace polycrack {
namespace {

struct Particles {
  std::vector<Vec3> position, velocity, force, torque, inverseInertia;
  std::vector<Quaternion> orientation, momentum;
  std::vector<double> inverseMass;

  explicit Particles(std::size_t n)
      : position(n),
        velocity(n),
        force(n),
        torque(n),
        inverseInertia(n),
        orientation(n),
        momentum(n),
        inverseMass(n) {
    Rng rng(7);
    for (std::size_t i = 0; i < n; ++i) {
      position[i] = {rng.uniform(0, 0.1), rng.uniform(0, 0.1), rng.uniform(0, 0.1)};
      velocity[i] = {rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3)};
      force[i] = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
      torque[i] = {rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3)};
      const Vec3 inertia{rng.uniform(1, 3), rng.uniform(1, 3), rng.uniform(1, 3)};
      inverseInertia[i] = {1.0 / inertia.x, 1.0 / inertia.y, 1.0 / inertia.z};
      inverseMass[i] = 1.0 / rng.uniform(1, 2);
      orientation[i] = normalized(
          Quaternion{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
      momentum[i] = rotationMomentumOf(
          orientation[i],
          {inertia.x * rng.uniform(-1, 1), inertia.y * rng.uniform(-1, 1), inertia.z * rng.uniform(-1, 1)});
    }
  }
  RigidBodyArrays arrays() {
    return {position.data(), velocity.data(), orientation.data(), momentum.data(),
            force.data(),    torque.data(),   inverseMass.data(), inverseInertia.data()};
  }
};

constexpr double kTimeStep = 1e-4;  // [s]
const Vec3 kGravity{0.0, -9.81, 0.0};

void BM_RigidStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Particles p(n);
  const RigidBodyArrays a = p.arrays();
  for (auto _ : state) {
    rigidHalfKickAndDrift(a, 0, n, kTimeStep, kGravity);
    rigidHalfKick(a, 0, n, kTimeStep, kGravity);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle"] =
      benchmark::Counter(static_cast<double>(n) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RigidStep)->Arg(1000)->Arg(64000);

void BM_RigidTranslationOnly(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Particles p(n);
  const double h = 0.5 * kTimeStep;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      p.velocity[i] += h * (p.inverseMass[i] * p.force[i] + kGravity);
      p.position[i] += kTimeStep * p.velocity[i];
    }
    for (std::size_t i = 0; i < n; ++i) p.velocity[i] += h * (p.inverseMass[i] * p.force[i] + kGravity);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle"] =
      benchmark::Counter(static_cast<double>(n) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RigidTranslationOnly)->Arg(1000)->Arg(64000);

}  // namespace
}  // namespace polycrack

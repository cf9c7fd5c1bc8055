// The 3D engine's step (sim3d/step3d, docs/architecture.md "The 3D System and its step"):
//   BM_Step3D/<cells a side>/<threads>[/1]  one whole step of a generated cube of side (cells a side)
//                                        times 5 mm (10: about 1k cells, 20: about 8k, 40: about 64k), every bond a
//                                        rigid-body spring, between two platens closing at 0.05 m/s,
//                                        after 20 steps from rest (the list built, the planes
//                                        remembered); a third argument 1: the bonds under the
//                                        failure surface (bonds.failure = "surface", its defaults).
// Counters: "particle_steps_per_s" (cells times steps per wall second), "bytes_per_particle" (the
// System's arrays, state, constants and workspace, by their capacities, per cell).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "polycrack/sim3d/step3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {
namespace {

template <class T>
std::size_t bytesOf(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

std::size_t systemBytes(const System3D& s) {
  const System3DState& x = s.state;
  const System3DConstants& c = s.constants;
  const Step3DWorkspace& w = s.workspace;
  return bytesOf(x.position) + bytesOf(x.velocity) + bytesOf(x.force) + bytesOf(x.torque) + bytesOf(x.orientation) +
         bytesOf(x.rotationMomentum) + bytesOf(x.bondBroken) + bytesOf(x.breaks) + bytesOf(x.bondFailure) + bytesOf(x.bodySpring) +
         bytesOf(c.mass) + bytesOf(c.inverseMass) + bytesOf(c.inversePrincipalInertia) + bytesOf(c.equivalentRadius) +
         bytesOf(c.shape) + bytesOf(c.bondFirst) + bytesOf(c.bondSecond) + bytesOf(c.bondRest) + bytesOf(c.bondSurface) +
         bytesOf(c.bondStart) +
         bytesOf(c.bondOfParticle) + bytesOf(w.list.referencePosition) + bytesOf(w.list.pairs) +
         bytesOf(w.list.memory) + bytesOf(w.list.firstStart) + bytesOf(w.list.secondStart) +
         bytesOf(w.list.asSecond) + bytesOf(w.list.cellStart) + bytesOf(w.list.cellParticle) +
         bytesOf(w.list.cellOf) + bytesOf(w.list.previousPairs) + bytesOf(w.list.previousMemory) +
         bytesOf(w.pairSlot) + bytesOf(w.bodySlot) + bytesOf(w.bodyMemory) + bytesOf(w.bondSlot) +
         bytesOf(w.bondBreaking) + bytesOf(w.world) + bytesOf(w.bodyWorld) + bytesOf(w.angularVelocity) +
         bytesOf(w.boundingRadius) + bytesOf(w.scratch);
}

System3D pressedCube(int cellsPerSide, int threads, bool surface) {
  const double a = 0.005, side = a * cellsPerSide;
  SpecimenParameters sp;
  sp.dimensions = 3;
  sp.width = sp.height = sp.depth = side;
  sp.particleSize = a;
  sp.disorder = 1.0;
  sp.seed = 1;
  const Specimen3D specimen = generateSpecimen3D(sp);
  System3DParameters p;
  p.bondMaterial.modulus = 30e9;
  p.contact.stiffness = 30e9;
  p.friction = 0.3;
  p.threads = threads;
  if (surface) p.bondFailure = BondFailure::Surface;
  Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const Vec3& v : specimen.cells.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  RigBody3DSpec lower;
  lower.name = "lower_platen";
  lower.lo = {lo.x - a, lo.y - a, lo.z - a};
  lower.hi = {hi.x + a, lo.y, hi.z + a};
  lower.law = {30e9, 0.0, 0.0, 1e6};
  lower.friction = 0.2;
  RigBody3DSpec upper = lower;
  upper.name = "upper_platen";
  upper.lo = {lo.x - a, hi.y, lo.z - a};
  upper.hi = {hi.x + a, hi.y + a, hi.z + a};
  upper.velocity = {0.0, -0.05, 0.0};
  System3D s = buildSystem3D(specimen, p, {lower, upper});
  for (int k = 0; k < 20; ++k) step3D(s);
  return s;
}

void BM_Step3D(benchmark::State& state) {
  System3D s = pressedCube(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                           state.range(2) == 1);
  for (auto _ : state) step3D(s);
  const double n = static_cast<double>(s.particleCount());
  state.counters["cells"] = n;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_particle"] = static_cast<double>(systemBytes(s)) / n;
}
BENCHMARK(BM_Step3D)
    ->Args({10, 1, 0})
    ->Args({10, 2, 0})
    ->Args({20, 1, 0})
    ->Args({20, 2, 0})
    ->Args({40, 1, 0})
    ->Args({40, 2, 0})
    ->Args({20, 1, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace polycrack

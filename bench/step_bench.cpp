// One full time step of the paper's specimen (VRL, bar lattice, both platens) under compression,
// and its stages; the same with the calibrated beams, by the paper's rule and by the failure
// surface. Reports particle-steps per second. The specimen is preloaded by running the
// compression test to about 40 % of its elastic range first, so every neighbour pair is in
// contact as in a real run.
#include <benchmark/benchmark.h>

#include "polycrack/sim/step.hpp"
#include "preloaded_cube.hpp"

namespace polycrack {
namespace {

void timeSteps(benchmark::State& state, LabTest& test) {
  System& s = test.system();
  for (auto _ : state) step(s);
  const double particles = s.particleCount();
  state.counters["particles"] = particles;
  state.counters["contacts"] = static_cast<double>(s.workspace().contacts.activeCount);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(particles * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_CompressionStep(benchmark::State& state) {
  LabTest test = bench::preloadedCube(static_cast<double>(state.range(0)) * 1e-6);
  timeSteps(state, test);
}
// The calibrated beams (the default material) with the paper's rule, and with the failure
// surface (force/surface_bond.hpp, the strengths of examples/surface.toml): the surface's cost
// per step against the paper's rule on the same lattice.
void BM_CompressionStepBeam(benchmark::State& state) {
  LabTest test = bench::preloadedCube(static_cast<double>(state.range(0)) * 1e-6, BondModel::Beam);
  timeSteps(state, test);
}
void BM_CompressionStepSurface(benchmark::State& state) {
  LabTest test = bench::preloadedCube(static_cast<double>(state.range(0)) * 1e-6, BondModel::Beam, BondFailure::Surface);
  timeSteps(state, test);
}
// 5 mm (400 particles), 2 mm (2,500), 1.4 mm (the paper's cube, about 5,100).
BENCHMARK(BM_CompressionStep)->Arg(5000)->Arg(2000)->Arg(1400)->Unit(benchmark::kMicrosecond);
// The paper's cube timed by the wall clock (the counter above divides by the CPU time of the
// main thread, which undercounts a multi-threaded step): for OMP_NUM_THREADS=2 against 1.
BENCHMARK(BM_CompressionStep)->Name("BM_CompressionStepWall")->Arg(1400)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompressionStepBeam)->Arg(5000)->Arg(1400)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompressionStepSurface)->Arg(5000)->Arg(1400)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace polycrack

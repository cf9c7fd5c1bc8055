// The Hill-averaged fields of every particle (analysis/rve_fields), as each series row of a run
// computes them, on the paper's preloaded cube (1.4 mm, about 5,100 particles, r = 4 particle
// sizes). Reports particles per second.
#include <benchmark/benchmark.h>

#include "polycrack/analysis/rve_fields.hpp"
#include "preloaded_cube.hpp"

namespace polycrack {
namespace {

void BM_RveFields(benchmark::State& state) {
  LabTest test = bench::preloadedCube(1.4e-3);
  RveAnalysis rve = test.rveAnalysis();
  RveFields fields;
  for (auto _ : state) {
    rve.evaluate(test.system(), &fields);
    benchmark::DoNotOptimize(fields.stressYy.data());
  }
  const double particles = test.system().particleCount();
  state.counters["particles"] = particles;
  state.counters["valid"] = static_cast<double>(fields.valueCount());
  state.counters["particles_per_s"] =
      benchmark::Counter(particles * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RveFields)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace polycrack

// Cost of one time step per particle against the specimen size (issue 6: flat within 20 % from
// 1k to 100k particles). The cube of step_bench (bars, the same damping) at a = 3.16 mm (1,001
// particles), 1.4 mm (5,098), 0.7 mm (20,399) and 0.313 mm (102,059), after 200 steps of the
// compression test (as the scaling series of bench/e2e.sh, whose shortest runs are 200 steps; no
// preload to a strain, which would take minutes at 100k). Counters: ns_per_particle_step (CPU
// time per step / particles), particles, contacts.
#include <benchmark/benchmark.h>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

constexpr int kWarmUpSteps = 200;

void BM_StepScaling(benchmark::State& state) {
  SimulationParameters p;
  p.specimen.particleSize = static_cast<double>(state.range(0)) * 1e-6;
  p.material.normalDamping = 1.0e5;
  p.material.tangentialDamping = 1.0e5;
  p.bonds.damping = 1.0e5;
  LabTest test(p, generateSpecimen(p.specimen));
  System& s = test.system();
  for (int k = 0; k < kWarmUpSteps; ++k) step(s);
  for (auto _ : state) step(s);
  const double particles = s.particleCount();
  state.counters["particles"] = particles;
  state.counters["contacts"] = static_cast<double>(s.workspace().contacts.activeCount);
  // CPU seconds per iteration / particles, in ns: kIsRate divides by the CPU time, kInvert flips it.
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      1e-9 * particles * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StepScaling)->Arg(3160)->Arg(1400)->Arg(700)->Arg(313)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace polycrack

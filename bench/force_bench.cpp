// Force kernels (docs/model.md sections 3 and 4):
//   contactForce   the overlap-area contact law (force/contact_law.hpp), one call per iteration on
//                  4096 pre-generated contacts cycled in a fixed order, so the loop times the law
//                  only; counter "contacts" = contacts per CPU second, "capped" = fraction of the
//                  contacts whose tangential force is the Coulomb cap.
//   evaluateBond   the bond kind's evaluation (force/bond_forces.hpp, as the step's sweep runs it)
//                  on every intact bond of the paper's cube preloaded to 0.4 per mille of platen
//                  strain, bars and beams, in bond order, serial; all bonds per iteration; counter "bonds_per_s" = bonds per CPU second. Run with
//                  OMP_NUM_THREADS=1 (the CPU time counted is the calling thread's).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "polycrack/core/rng.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/force/contact_law.hpp"
#include "preloaded_cube.hpp"

namespace polycrack {
namespace {

constexpr std::size_t kContacts = 4096;  // power of two: index = iteration & (kContacts - 1)
constexpr double kCell = 1.4e-3;         // particle size a of the paper's cube [m]

struct ContactInput {
  double area;             // [m^2]
  Vec2 normal;             // unit
  double length;           // characteristic length l = r_p + r_q [m]
  double reducedMass;      // [kg]
  Vec2 relativeVelocity;   // [m/s]
};

// The law of examples/cube.toml (k = 3e10 Pa, d = 0.1 m, gamma_n = gamma_t = 1e5 1/s, mu = 0.3).
ContactLaw cubeLaw() {
  ContactLaw law;
  law.stiffness = 3.0e10;
  law.thickness = 0.1;
  law.normalDamping = 1.0e5;
  law.tangentialDamping = 1.0e5;
  law.friction = 0.3;
  return law;
}

// Contacts at the scale of the cube: equivalent radii 0.4..0.7 a, overlap area 1e-3..2e-2 a^2
// (overlap depths of a loaded packing), density 2400 kg/m^3, any normal, relative velocity with
// components in +-0.1 m/s (the platen speed). With these figures the viscous tangential force
// stays below the Coulomb cap (counter "capped"), as in a run of the cube.
const std::vector<ContactInput>& contactInputs() {
  static const std::vector<ContactInput> inputs = [] {
    Rng rng(3);
    std::vector<ContactInput> out(kContacts);
    for (ContactInput& c : out) {
      const double rp = rng.uniform(0.4, 0.7) * kCell, rq = rng.uniform(0.4, 0.7) * kCell;
      const double mp = 2400.0 * M_PI * rp * rp * 0.1, mq = 2400.0 * M_PI * rq * rq * 0.1;
      const double phi = rng.uniform(0.0, 2.0 * M_PI);
      c.area = rng.uniform(1e-3, 2e-2) * kCell * kCell;
      c.normal = {std::cos(phi), std::sin(phi)};
      c.length = characteristicLength(rp, rq);
      c.reducedMass = mp * mq / (mp + mq);
      c.relativeVelocity = {rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)};
    }
    return out;
  }();
  return inputs;
}

void BM_ContactForce(benchmark::State& state) {
  const ContactLaw law = cubeLaw();
  const std::vector<ContactInput>& inputs = contactInputs();
  std::size_t k = 0;
  for (auto _ : state) {
    const ContactInput& c = inputs[k++ & (kContacts - 1)];
    const Vec2 f = contactForce(law, c.area, c.normal, c.length, c.reducedMass, c.relativeVelocity, law.friction);
    benchmark::DoNotOptimize(f);
  }
  // fraction of Coulomb-capped contacts (outside the timed loop)
  double capped = 0.0;
  for (const ContactInput& c : inputs) {
    const Vec2 f = contactForce(law, c.area, c.normal, c.length, c.reducedMass, c.relativeVelocity, law.friction);
    const double fn = dot(f, c.normal), ft = dot(f, perp(c.normal));
    capped += std::abs(std::abs(ft) - law.friction * std::abs(fn)) <= 1e-12 * std::abs(fn);
  }
  state.counters["contacts"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["capped"] = capped / static_cast<double>(kContacts);
}
BENCHMARK(BM_ContactForce);

// One evaluation of every bond of the preloaded cube (particle size a = argument in micrometres).
void bondForces(benchmark::State& state, BondModel model) {
  // preloaded once per size and model (repetitions reuse it: the stage leaves positions unchanged)
  static std::map<std::pair<std::int64_t, BondModel>, LabTest> tests;
  const auto key = std::make_pair(state.range(0), model);
  auto it = tests.find(key);
  if (it == tests.end()) {
    it = tests.emplace(key, bench::preloadedCube(static_cast<double>(state.range(0)) * 1e-6, model)).first;
  }
  System& s = it->second.system();
  const std::size_t breaksBefore = s.breaks.size();
  withBondKind(bondKindOf(s.bondLaw), [&](auto kind) {
    for (auto _ : state) {
      for (std::size_t k = 0; k < s.bonds.size(); ++k) {
        if (!s.bonds.broken[k]) evaluateBond<decltype(kind)>(s, k);
      }
    }
  });
  const double bonds = static_cast<double>(s.bonds.size());
  state.counters["particles"] = s.particleCount();
  state.counters["bonds"] = bonds;
  state.counters["broken"] = static_cast<double>(s.bonds.brokenCount());
  state.counters["bonds_per_s"] = benchmark::Counter(bonds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // The stage does not move particles: repeated evaluations must not break anything new.
  if (s.breaks.size() != breaksBefore) state.SkipWithError("bonds broke during the benchmark");
}

void BM_BarForces(benchmark::State& state) { bondForces(state, BondModel::Bar); }
void BM_BeamForces(benchmark::State& state) { bondForces(state, BondModel::Beam); }
// 5 mm (400 particles) and 1.4 mm (the paper's cube, about 5,100 particles, about 15,000 bonds).
BENCHMARK(BM_BarForces)->Arg(5000)->Arg(1400)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BeamForces)->Arg(5000)->Arg(1400)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace polycrack

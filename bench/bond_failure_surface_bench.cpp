// The bond failure surface's cost per bond (force/bond_failure_surface) against the paper's break
// rule (force/bond_forces beamReachesBreakRule), on the kinematics of every beam of the paper's
// cube (1.4 mm, about 15,000 bonds) preloaded to 0.4 per mille of platen strain: the bonds'
// strains and end rotations are taken once from the preloaded System as the stage computes them,
// then each benchmark runs its law over all bonds in bond order per iteration (the stage's
// stream). Counter "ns_per_bond" = CPU ns per bond (Google Benchmark prints it with unit "s"),
// "beyond" = fraction of the bonds that took the law's exact path in the timed loop.
//   BM_PaperBreakRule        the Herrmann-Hansen-Roux rule of the step (with its strength factor)
//   BM_SurfaceFromBeam       beamFaceStrains (the bond's BeamFaceGeometry built once) +
//                            updateBondFailure (the state inside its history:
//                            the step's common case once the first pass has set lambda_max)
//   BM_SurfaceGivenStrains   updateBondFailure alone on precomputed face strains
//   BM_SurfaceSoftening      every bond loaded beyond its history (the strains x 20, the states
//                            reset before each pass, outside the timing): the exact ratio and the
//                            exponential, the cost of a bond that softens in that step
// Run with OMP_NUM_THREADS=1.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "polycrack/core/small_angle.hpp"
#include "polycrack/core/wrap_angle.hpp"
#include "polycrack/force/bond_failure_surface.hpp"
#include "polycrack/force/bond_forces.hpp"
#include "polycrack/model/system.hpp"
#include "preloaded_cube.hpp"

namespace polycrack {
namespace {

struct BeamKinematics {
  double strain, thetaI, thetaJ, phi, depth, restLength, strengthFactor;
};

// The beams of the preloaded cube, as evaluateBond sees them.
const std::vector<BeamKinematics>& cubeBeams() {
  static const std::vector<BeamKinematics> beams = [] {
    LabTest test = bench::preloadedCube(1.4e-3, BondModel::Beam);
    const System& s = test.system();
    const BondArrays& b = s.bonds;
    std::vector<BeamKinematics> out;
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (b.broken[k]) continue;
      const Vec2 d = s.position[b.second[k]] - s.position[b.first[k]];
      const double L0 = b.restLength[k];
      const double chordRotation = atan2Small(cross(b.restChordDirection[k], d), dot(b.restChordDirection[k], d));
      out.push_back({(length(d) - L0) / L0, wrapAngle(s.angle[b.first[k]] - chordRotation),
                     wrapAngle(s.angle[b.second[k]] - chordRotation), b.shearParameter[k], b.sharedEdgeLength[k], L0,
                     b.strengthFactor[k]});
    }
    return out;
  }();
  return beams;
}

const BondFailureConstants& surface() {
  static const BondFailureConstants constants = bondFailureConstants(BondFailureParameters{});
  return constants;
}

void reportPerBond(benchmark::State& state, std::size_t bonds, double beyond) {
  const double calls = static_cast<double>(bonds) * static_cast<double>(state.iterations());
  state.counters["bonds"] = static_cast<double>(bonds);
  state.counters["ns_per_bond"] =
      benchmark::Counter(calls * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["beyond"] = beyond / calls;
}

void BM_PaperBreakRule(benchmark::State& state) {
  const std::vector<BeamKinematics>& beams = cubeBeams();
  const BondLaw law;
  for (auto _ : state) {
    int breaks = 0;
    for (const BeamKinematics& k : beams) {
      breaks += beamReachesBreakRule(k.strain, k.thetaI, k.thetaJ, k.strengthFactor * law.maxStrain,
                                     k.strengthFactor * law.maxRotation);
    }
    benchmark::DoNotOptimize(breaks);
  }
  reportPerBond(state, beams.size(), 0.0);
}
BENCHMARK(BM_PaperBreakRule);

struct SurfaceBonds {
  std::vector<BondSoftening> softening;
  std::vector<BeamFaceGeometry> geometry;
  std::vector<BondFailureState> states;
};
SurfaceBonds surfaceBonds(const std::vector<BeamKinematics>& beams) {
  SurfaceBonds out;
  for (const BeamKinematics& k : beams) {
    out.softening.push_back(bondSoftening(surface(), BondParameters{}.stiffness, k.restLength, k.strengthFactor));
    out.geometry.push_back(beamFaceGeometry(k.phi, k.depth, k.restLength, surface().stiffnessRatio));
  }
  out.states.assign(beams.size(), BondFailureState{});
  return out;
}

void BM_SurfaceFromBeam(benchmark::State& state) {
  const std::vector<BeamKinematics>& beams = cubeBeams();
  const BondFailureConstants& c = surface();
  SurfaceBonds bonds = surfaceBonds(beams);
  const auto pass = [&](double& beyond) {
    double damage = 0.0;
    for (std::size_t k = 0; k < beams.size(); ++k) {
      const BeamKinematics& b = beams[k];
      const BondFaceStrains e = beamFaceStrains(b.strain, b.thetaI, b.thetaJ, bonds.geometry[k]);
      const double before = bonds.states[k].maxLoadingRatio;
      damage += updateBondFailure(c, bonds.softening[k], e, bonds.states[k]);
      beyond += bonds.states[k].maxLoadingRatio != before;
    }
    return damage;
  };
  double first = 0.0;
  pass(first);  // sets each state's history
  state.counters["first_pass_beyond"] = first / static_cast<double>(beams.size());
  double beyond = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(pass(beyond));
  reportPerBond(state, beams.size(), beyond);
}
BENCHMARK(BM_SurfaceFromBeam);

std::vector<BondFaceStrains> faceStrains(const std::vector<BeamKinematics>& beams, double scale) {
  std::vector<BondFaceStrains> out;
  for (const BeamKinematics& b : beams) {
    BondFaceStrains e =
        beamFaceStrains(b.strain, b.thetaI, b.thetaJ, beamFaceGeometry(b.phi, b.depth, b.restLength, surface().stiffnessRatio));
    out.push_back({scale * e.normal, scale * e.shear, scale * e.bending});
  }
  return out;
}

void BM_SurfaceGivenStrains(benchmark::State& state) {
  const std::vector<BeamKinematics>& beams = cubeBeams();
  const BondFailureConstants& c = surface();
  SurfaceBonds bonds = surfaceBonds(beams);
  const std::vector<BondFaceStrains> strains = faceStrains(beams, 1.0);
  for (std::size_t k = 0; k < beams.size(); ++k) updateBondFailure(c, bonds.softening[k], strains[k], bonds.states[k]);
  for (auto _ : state) {
    double damage = 0.0;
    for (std::size_t k = 0; k < beams.size(); ++k) damage += updateBondFailure(c, bonds.softening[k], strains[k], bonds.states[k]);
    benchmark::DoNotOptimize(damage);
  }
  // the passes after the first leave every history as it was: no bond took the exact path
  double beyond = 0.0;
  for (std::size_t k = 0; k < beams.size(); ++k) beyond += faceLoadsBeyond(c, bonds.softening[k], strains[k], bonds.states[k].maxLoadingRatio);
  reportPerBond(state, beams.size(), beyond * static_cast<double>(state.iterations()));
}
BENCHMARK(BM_SurfaceGivenStrains);

void BM_SurfaceSoftening(benchmark::State& state) {
  const std::vector<BeamKinematics>& beams = cubeBeams();
  const BondFailureConstants& c = surface();
  SurfaceBonds bonds = surfaceBonds(beams);
  const std::vector<BondFaceStrains> strains = faceStrains(beams, 20.0);
  double beyond = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    bonds.states.assign(beams.size(), BondFailureState{});
    state.ResumeTiming();
    double damage = 0.0;
    for (std::size_t k = 0; k < beams.size(); ++k) damage += updateBondFailure(c, bonds.softening[k], strains[k], bonds.states[k]);
    benchmark::DoNotOptimize(damage);
    state.PauseTiming();
    for (const BondFailureState& s : bonds.states) beyond += s.maxLoadingRatio > 1.0;
    state.ResumeTiming();
  }
  reportPerBond(state, beams.size(), beyond);
}
BENCHMARK(BM_SurfaceSoftening);

}  // namespace
}  // namespace polycrack

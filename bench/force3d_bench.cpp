// The 3D laws per bond and per pair (force3d/, docs/model.md section 12):
//   BM_Bond3D/<kind>      every bond of a generated specimen (512 cells of 5 mm, 3,100 bonds),
//                         its cells moved and turned slightly off rest: evaluateBond3D (kinematics,
//                         forces, deformation) and the break rule, the forces summed per body as a
//                         gather would; kind 0 the rigid-body-spring facet, 1 the Timoshenko element,
//   BM_ContactLaw3D/<spring>  the overlap-volume law on 4,096 given overlaps (volume, centroid,
//                         normal: what geometry3d/polyhedron_overlap returns) with the relative
//                         velocity at the centroid, forces and torques of the pair; spring 1 with the
//                         tangential spring's history.
// Counters: ns_per_bond, ns_per_pair (CPU time per item).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "polycrack/core/principal_axes.hpp"
#include "polycrack/core/rng.hpp"
#include "polycrack/force3d/bond_laws3d.hpp"
#include "polycrack/force3d/contact_law3d.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {
namespace {

struct BondedCells {
  std::vector<Vec3> position, velocity, angularVelocity, force, torque;
  std::vector<Quaternion> orientation;
  std::vector<BondRest3D> bonds;
  std::vector<std::uint32_t> first, second;
};

BondedCells bondedCells(BondLaw3DKind kind) {
  SpecimenParameters p;
  p.dimensions = 3;
  p.width = p.height = p.depth = 0.04;
  p.particleSize = 0.005;
  p.seed = 1;
  const Specimen3D s = generateSpecimen3D(p);
  BondedCells c;
  const std::size_t n = static_cast<std::size_t>(s.cellCount());
  std::vector<double> mass;
  for (std::size_t k = 0; k < n; ++k) {
    const PrincipalAxes axes = principalAxes(2400.0 * s.inertia[k]);
    c.orientation.push_back(quaternionFromMatrix(transpose(axes.axes)));
    mass.push_back(2400.0 * s.volume[k]);
  }
  c.position = s.centroid;
  BondMaterial3D m;
  m.modulus = 30e9;
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(s.bonds.cellA[k]),
                      j = static_cast<std::size_t>(s.bonds.cellB[k]);
    const BondFace3D face{s.bonds.area[k],
                          s.bonds.centroid[k],
                          s.bonds.normal[k],
                          s.bonds.secondMomentMinor[k],
                          s.bonds.secondMomentMajor[k],
                          s.bonds.minorAxis[k],
                          s.bonds.majorAxis[k]};
    c.bonds.push_back(makeBondRest3D(kind, m, face, c.position[i], c.orientation[i], mass[i], c.position[j],
                                     c.orientation[j], mass[j]));
    c.first.push_back(static_cast<std::uint32_t>(i));
    c.second.push_back(static_cast<std::uint32_t>(j));
  }
  Rng rng(3);
  for (std::size_t k = 0; k < n; ++k) {
    c.position[k] += 1e-7 * Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const Vec3 axis = normalized(Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
    c.orientation[k] = quaternionFromAxisAngle(axis, 1e-5) * c.orientation[k];
    c.velocity.push_back(1e-3 * Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
    c.angularVelocity.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
  }
  c.force.assign(n, {});
  c.torque.assign(n, {});
  return c;
}

void BM_Bond3D(benchmark::State& state) {
  BondedCells c =
      bondedCells(state.range(0) == 0 ? BondLaw3DKind::RigidBodySpring : BondLaw3DKind::Timoshenko);
  const std::size_t bonds = c.bonds.size();
  int broken = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < bonds; ++k) {
      const std::uint32_t i = c.first[k], j = c.second[k];
      const BondEnd3D ei{c.position[i], c.orientation[i], c.velocity[i], c.angularVelocity[i]};
      const BondEnd3D ej{c.position[j], c.orientation[j], c.velocity[j], c.angularVelocity[j]};
      BondForces3D f;
      BondDeformation3D g;
      evaluateBond3D(c.bonds[k], 1e5, ei, ej, &f, &g);
      broken += bondReachesBreakRule3D(g, 3e-3, 3e-3, 3e-3) ? 1 : 0;
      c.force[i] -= f.forceOnJ;
      c.force[j] += f.forceOnJ;
      c.torque[i] += f.torqueOnI;
      c.torque[j] += f.torqueOnJ;
    }
    benchmark::DoNotOptimize(broken);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_bond"] =
      benchmark::Counter(static_cast<double>(bonds) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["bonds"] = static_cast<double>(bonds);
}
BENCHMARK(BM_Bond3D)->Arg(0)->Arg(1);

void BM_ContactLaw3D(benchmark::State& state) {
  const bool spring = state.range(0) != 0;
  ContactLaw3D law;
  law.stiffness = 4.4e9;
  law.normalDamping = law.tangentialDamping = 1e5;
  law.shearStiffness = spring ? 1e6 : 0.0;
  constexpr std::size_t kPairs = 4096;
  Rng rng(5);
  struct Pair {
    double volume;
    Vec3 centroid, normal;
    BodyMotion3D a, b;
  };
  std::vector<Pair> pairs;
  std::vector<ShearSpring3D> springs(kPairs);
  std::vector<PairForce3D> out(kPairs);
  for (std::size_t k = 0; k < kPairs; ++k) {
    const Vec3 xa{rng.uniform(0, 0.1), rng.uniform(0, 0.1), rng.uniform(0, 0.1)};
    const Vec3 normal = normalized(Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
    pairs.push_back(
        {1e-10 * rng.uniform(0.1, 1),
         xa + 0.0025 * normal,
         normal,
         {xa, {rng.uniform(-1e-3, 1e-3), 0.0, 0.0}, {0.0, rng.uniform(-1, 1), 0.0}},
         {xa + 0.005 * normal, {0.0, rng.uniform(-1e-3, 1e-3), 0.0}, {rng.uniform(-1, 1), 0.0, 0.0}}});
  }
  for (auto _ : state) {
    for (std::size_t k = 0; k < kPairs; ++k) {
      const Pair& p = pairs[k];
      out[k] =
          contactPair3D(law, p.volume, p.centroid, p.normal, 0.006, 0.15, p.a, p.b, 0.3, 1e-7, &springs[k]);
    }
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_pair"] =
      benchmark::Counter(static_cast<double>(kPairs) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactLaw3D)->Arg(0)->Arg(1);

}  // namespace
}  // namespace polycrack

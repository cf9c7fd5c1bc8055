// Generation of the 3D specimen (specimen3d/, docs/model.md section 11): the 10 cm cube of 2.5 mm
// cells (64,000 Voronoi cells at disorder 1, the example examples/cube3d.toml), lattice, voro++
// cells and welding, mass properties and bonds. One iteration per repetition (a generation takes
// seconds). Counters: cells, bonds, and bytes_per_cell, the capacity of every array of the
// Specimen3D divided by the cell count (what a specimen holds once generated; the peak of the
// process during generation, with voro++'s container, is measured with /usr/bin/time -v,
// bench/README.md).
//   BM_OverlapPressedSpecimenPairs  intersectPolyhedra on the bonded pairs of a generated
//                                   specimen (the 5 cm cube of 2.5 mm cells, the first 10,000
//                                   bonds), b moved towards a along the line of their centroids
//                                   until the overlap is 1 % of the smaller volume (bisection);
//                                   counter median_ns: the median of single calls (the pairs in
//                                   order, 8 passes; about 20 ns of it the clock);
//   BM_OverlapSpecimenPairsAtRest   the same pairs at rest (sharing their face: no overlap).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "polycrack/geometry3d/polyhedron_overlap.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace polycrack {
namespace {

template <class T>
double bytes(const std::vector<T>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

double specimenBytes(const Specimen3D& s) {
  const CellComplex& c = s.cells;
  const FaceBonds& b = s.bonds;
  return bytes(s.generators) + bytes(c.vertices) + bytes(c.cellFaceBegin) + bytes(c.faceCornerBegin) +
         bytes(c.faceNeighbour) + bytes(c.faceTwin) + bytes(c.corners) + bytes(s.volume) + bytes(s.centroid) +
         bytes(s.inertia) + bytes(b.cellA) + bytes(b.cellB) + bytes(b.faceA) + bytes(b.area) + bytes(b.centroid) +
         bytes(b.normal) + bytes(b.secondMomentMajor) + bytes(b.secondMomentMinor) + bytes(b.majorAxis) +
         bytes(b.minorAxis);
}

void BM_GenerateCube3D(benchmark::State& state) {
  SpecimenParameters p;
  p.dimensions = 3;
  p.width = p.height = p.depth = 0.1;
  p.particleSize = 0.1 / static_cast<double>(state.range(0));
  p.disorder = 1.0;
  p.seed = 1;
  Specimen3D s;
  for (auto _ : state) {
    s = generateSpecimen3D(p);
    benchmark::DoNotOptimize(s.volume.data());
  }
  state.counters["cells"] = s.cellCount();
  state.counters["bonds"] = static_cast<double>(s.bonds.size());
  state.counters["bytes_per_cell"] = specimenBytes(s) / s.cellCount();
}
BENCHMARK(BM_GenerateCube3D)->Arg(40)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

struct PressedPair {
  ConvexPolyhedron a, b, restB;
};

const std::vector<PressedPair>& pressedPairs() {
  static const std::vector<PressedPair> pairs = [] {
    SpecimenParameters p;
    p.dimensions = 3;
    p.width = p.height = p.depth = 0.05;
    p.particleSize = 0.0025;
    const Specimen3D s = generateSpecimen3D(p);
    std::vector<PressedPair> out;
    const std::size_t count = std::min<std::size_t>(s.bonds.size(), 10000);
    for (std::size_t k = 0; k < count; ++k) {
      PressedPair pair;
      cellPolyhedron(s.cells, s.bonds.cellA[k], &pair.a);
      cellPolyhedron(s.cells, s.bonds.cellB[k], &pair.restB);
      const auto ia = static_cast<std::size_t>(s.bonds.cellA[k]), ib = static_cast<std::size_t>(s.bonds.cellB[k]);
      const double target = 0.01 * std::min(s.volume[ia], s.volume[ib]);
      const Vec3 towards = normalized(s.centroid[ia] - s.centroid[ib]);
      double lo = 0.0, hi = 0.3 * p.particleSize;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        PolyhedronOverlap o;
        const double v = intersectPolyhedra(pair.a, translated(pair.restB, mid * towards), &o) ? o.volume : 0.0;
        (v < target ? lo : hi) = mid;
      }
      pair.b = translated(pair.restB, hi * towards);
      out.push_back(pair);
    }
    return out;
  }();
  return pairs;
}

template <class Kernel>
void timeOverPairs(benchmark::State& state, Kernel kernel) {
  const std::vector<PressedPair>& pairs = pressedPairs();
  std::size_t k = 0;
  double found = 0;
  for (auto _ : state) {
    found += kernel(pairs[k]);
    k = k + 1 == pairs.size() ? 0 : k + 1;
  }
  std::vector<double> times;
  for (int pass = 0; pass < 8; ++pass) {
    for (const PressedPair& pair : pairs) {
      const auto start = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(kernel(pair));
      times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
    }
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  state.counters["median_ns"] = times[times.size() / 2];
  state.counters["found"] = found / static_cast<double>(state.iterations());
  state.counters["pair_count"] = static_cast<double>(pairs.size());
}

PolyhedronOverlapScratch& scratch() {
  static PolyhedronOverlapScratch s;
  return s;
}

void BM_OverlapPressedSpecimenPairs(benchmark::State& state) {
  timeOverPairs(state, [](const PressedPair& p) {
    PolyhedronOverlap o;
    return intersectPolyhedra(p.a, p.b, &scratch(), &o);
  });
}
BENCHMARK(BM_OverlapPressedSpecimenPairs);

void BM_OverlapSpecimenPairsAtRest(benchmark::State& state) {
  timeOverPairs(state, [](const PressedPair& p) {
    PolyhedronOverlap o;
    return intersectPolyhedra(p.a, p.restB, &scratch(), &o);
  });
}
BENCHMARK(BM_OverlapSpecimenPairsAtRest);

}  // namespace
}  // namespace polycrack

// The overlap of two convex polyhedra (geometry3d/polyhedron_overlap, docs/model.md section 11)
// on the pairs of a 3D specimen, beside CGAL's halfspace intersection and the plane model's clip:
//   BM_PolyhedronOverlapPressed   intersectPolyhedra on face-sharing Voronoi cells pressed
//                                 together to 1 % of the smaller cell's volume (the bonded pairs
//                                 of a compression test),
//   BM_PolyhedronOverlapAtRest    the same pairs at rest (sharing a face: no overlap; the exit
//                                 at the first clip),
//   BM_FindSeparatingPlane        findSeparatingPlane on the pairs at rest,
//   BM_SeparatingPlaneCached      separates() with the plane found before (the engine's cache),
//   BM_CgalHalfspaceIntersection  CGAL::halfspace_intersection_3 of both cells' planes about
//                                 our centroid, and PMP::volume of the result, on the pressed
//                                 pairs (the kind of computation of YADE's Polyhedra),
//   BM_PlaneClipPressed           intersectConvex on the bonded pairs of a 2D random-lattice
//                                 specimen pressed to 1 % of the smaller area.
// The 3D cells: one seed per cubic cell of size a = 2.5 mm in a 7 x 7 x 7 block, anywhere in its
// cell (disorder 1), each the block cut by the bisector planes with every seed within 3.5 a;
// the pairs that share a face among the 5 x 5 x 5 inner seeds. The pressed pair: b moved
// towards a along the line of their centroids until the overlap is 1 % of the smaller volume
// (bisection). The benchmark's own time is the mean over the pairs cycled in order; counter
// "median_ns" the median of single calls timed the same way (see medianNanoseconds).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "../tests/unit/geometry3d_oracle.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/geometry3d/polyhedron_clip.hpp"
#include "polycrack/geometry3d/polyhedron_overlap.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

constexpr double kCell = 2.5e-3;  // [m]
constexpr double kPressedFraction = 0.01;

struct CellPair {
  ConvexPolyhedron a, b;        // b pressed into a
  ConvexPolyhedron restB;       // b at rest (sharing a face with a)
  SeparatingPlane restPlane;    // found for (a, restB)
};

const std::vector<CellPair>& cellPairs() {
  static const std::vector<CellPair> pairs = [] {
    constexpr int n = 7;
    Rng rng(35);
    std::vector<Vec3> seeds;
    for (int k = 0; k < n * n * n; ++k) {
      const Vec3 cell{static_cast<double>(k % n), static_cast<double>(k / n % n), static_cast<double>(k / (n * n))};
      seeds.push_back(kCell * (cell + Vec3{rng.uniform01(), rng.uniform01(), rng.uniform01()}));
    }
    auto inner = [&](int k) { return k % n > 0 && k % n < n - 1 && k / n % n > 0 && k / n % n < n - 1 && k / (n * n) > 0 && k / (n * n) < n - 1; };
    std::vector<ConvexPolyhedron> cells(seeds.size());
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      if (!inner(static_cast<int>(i))) continue;
      cells[i] = makeBox({0, 0, 0}, {n * kCell, n * kCell, n * kCell});
      for (std::size_t j = 0; j < seeds.size(); ++j) {
        if (j == i || length(seeds[j] - seeds[i]) > 3.5 * kCell) continue;
        const Vec3 u = normalized(seeds[j] - seeds[i]);
        cutByPlane(&cells[i], u, dot(u, 0.5 * (seeds[i] + seeds[j])), static_cast<std::uint16_t>(6 + j));
      }
    }
    std::vector<CellPair> out;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      if (!inner(static_cast<int>(i))) continue;
      for (int f = 0; f < cells[i].faceCount; ++f) {
        const std::size_t j = cells[i].faces[static_cast<std::size_t>(f)].label - 6u;
        if (j <= i || !inner(static_cast<int>(j))) continue;
        CellPair pair;
        pair.a = cells[i];
        pair.restB = cells[j];
        if (!findSeparatingPlane(pair.a, pair.restB, &pair.restPlane)) continue;
        const double target = kPressedFraction * std::min(massProperties(cells[i]).volume, massProperties(cells[j]).volume);
        const Vec3 towards = normalized(massProperties(cells[i]).centroid - massProperties(cells[j]).centroid);
        double lo = 0.0, hi = 0.3 * kCell;
        for (int it = 0; it < 50; ++it) {
          const double mid = 0.5 * (lo + hi);
          PolyhedronOverlap o;
          const double v = intersectPolyhedra(pair.a, translated(cells[j], mid * towards), &o) ? o.volume : 0.0;
          (v < target ? lo : hi) = mid;
        }
        pair.b = translated(cells[j], hi * towards);
        out.push_back(pair);
      }
    }
    return out;
  }();
  return pairs;
}

struct PolygonPair {
  ConvexPolygon p, q;
};

// Bonded neighbours of a 2D random-lattice specimen (a = 2.5 mm, 10 cm square, full disorder),
// q moved towards p until the overlap is 1 % of the smaller area.
const std::vector<PolygonPair>& polygonPairs() {
  static const std::vector<PolygonPair> pairs = [] {
    SpecimenParameters parameters;
    parameters.width = parameters.height = 0.1;
    parameters.particleSize = kCell;
    const Specimen specimen = generateSpecimen(parameters);
    std::vector<PolygonPair> out;
    for (const BondSite& bond : specimen.bonds) {
      const ConvexPolygon& p = specimen.particles[bond.i];
      const ConvexPolygon& q0 = specimen.particles[bond.j];
      const double target = kPressedFraction * std::min(signedArea(p), signedArea(q0));
      const Vec2 towards = normalized(centroid(p) - centroid(q0));
      auto shifted = [&](double d) {
        ConvexPolygon q = q0;
        for (int k = 0; k < q.count; ++k) q[k] = q0[k] + d * towards;
        return q;
      };
      double lo = 0.0, hi = 0.3 * kCell;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        (overlapArea(p, shifted(mid)) < target ? lo : hi) = mid;
      }
      out.push_back({p, shifted(hi)});
    }
    return out;
  }();
  return pairs;
}

// Median of the time of single calls, the pairs visited in order 8 times (so that a pair is not
// timed right after itself, as in a step) [ns, real time; includes about 20 ns of the clock].
template <class Pairs, class Kernel>
double medianNanoseconds(const Pairs& pairs, Kernel kernel) {
  std::vector<double> times;
  for (int pass = 0; pass < 8; ++pass) {
    for (const auto& pair : pairs) {
      const auto start = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(kernel(pair));
      times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
    }
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

template <class Pairs, class Kernel>
void timeOverPairs(benchmark::State& state, const Pairs& pairs, Kernel kernel) {
  std::size_t k = 0;
  double found = 0;
  for (auto _ : state) {
    found += kernel(pairs[k]);
    k = k + 1 == pairs.size() ? 0 : k + 1;
  }
  state.counters["found"] = found / static_cast<double>(state.iterations());
  state.counters["pair_count"] = static_cast<double>(pairs.size());
  state.counters["median_ns"] = medianNanoseconds(pairs, kernel);
}

PolyhedronOverlapScratch& scratch() {
  static PolyhedronOverlapScratch s;
  return s;
}

void BM_PolyhedronOverlapPressed(benchmark::State& state) {
  timeOverPairs(state, cellPairs(), [](const CellPair& p) {
    PolyhedronOverlap o;
    return intersectPolyhedra(p.a, p.b, &scratch(), &o);
  });
}
BENCHMARK(BM_PolyhedronOverlapPressed);

void BM_PolyhedronOverlapAtRest(benchmark::State& state) {
  timeOverPairs(state, cellPairs(), [](const CellPair& p) {
    PolyhedronOverlap o;
    return intersectPolyhedra(p.a, p.restB, &scratch(), &o);
  });
}
BENCHMARK(BM_PolyhedronOverlapAtRest);

void BM_FindSeparatingPlane(benchmark::State& state) {
  timeOverPairs(state, cellPairs(), [](const CellPair& p) {
    SeparatingPlane plane;
    return findSeparatingPlane(p.a, p.restB, &plane);
  });
}
BENCHMARK(BM_FindSeparatingPlane);

void BM_SeparatingPlaneCached(benchmark::State& state) {
  timeOverPairs(state, cellPairs(), [](const CellPair& p) { return separates(p.restPlane, p.a, p.restB); });
}
BENCHMARK(BM_SeparatingPlaneCached);

void BM_CgalHalfspaceIntersection(benchmark::State& state) {
  std::vector<Vec3> interior;
  for (const CellPair& p : cellPairs()) {
    PolyhedronOverlap o;
    intersectPolyhedra(p.a, p.b, &o);
    interior.push_back(o.centroid);
  }
  timeOverPairs(state, cellPairs(), [&](const CellPair& p) {
    const std::size_t k = static_cast<std::size_t>(&p - cellPairs().data());
    std::vector<test3d::Plane3> planes;
    test3d::appendPlanes(p.a, p.a.centre, &planes);
    test3d::appendPlanes(p.b, p.a.centre, &planes);
    test3d::Mesh mesh;
    CGAL::halfspace_intersection_3(planes.begin(), planes.end(), mesh,
                                   boost::optional<test3d::Point3>(test3d::toCgal(interior[k] - p.a.centre)));
    test3d::PMP::triangulate_faces(mesh);
    return test3d::PMP::volume(mesh) > 0.0;
  });
}
BENCHMARK(BM_CgalHalfspaceIntersection);

void BM_PlaneClipPressed(benchmark::State& state) {
  timeOverPairs(state, polygonPairs(), [](const PolygonPair& p) {
    ContactGeometry g;
    return intersectConvex(p.p, p.q, &g);
  });
}
BENCHMARK(BM_PlaneClipPressed);

}  // namespace
}  // namespace polycrack

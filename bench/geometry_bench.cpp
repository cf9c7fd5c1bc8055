// Geometry kernels of the narrow phase (docs/model.md sections 4 and 5), one pair per iteration:
//   intersectConvex / overlapArea   on overlapping random 6..12-gons,
//   findSeparatingVector            on separated near pairs, cold start (centre difference) and
//                                   warm start (direction cached from the previous configuration
//                                   before a small motion), cap 6 as in contact/narrow_phase.hpp,
//   separatedByEdgeAxis             on the same separated near pairs, and on overlapping pairs
//                                   (its worst case: every axis is tried).
// Inputs are generated once (4096 pairs, cycled in a fixed order), so the loop times the kernel
// only; the generator is the one of the unit tests (tests/unit/geometry_oracle.hpp). The time per
// iteration is the time per pair; counter "pairs" is the rate, "found" the fraction of pairs for
// which the call returned true.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "../tests/unit/geometry_oracle.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/geometry/separating_vector.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

constexpr std::size_t kPairs = 4096;  // power of two: index = iteration & (kPairs - 1)
constexpr double kCell = 1.4e-3;      // nominal particle size [m]
// Iteration cap of the separating vector, the value of kSeparatingVectorIterations in
// contact/narrow_phase.hpp at the time of writing (kept local so that the bench does not
// depend on the contact stage).
constexpr int kSeparatingVectorCap = 6;

struct Pair {
  ConvexPolygon p, q;
  Vec2 coldDirection;    // centre difference of this configuration
  Vec2 cachedDirection;  // separating direction found for the configuration before the motion
};

// Random 6..12-gon pair at specimen scale (radii 0.25..2.5 cells, aspect up to 6, anywhere in a
// 10 cm square), q's centroid at distance t (r_p + r_q) from p's.
Pair makePair(Rng& rng, double t) {
  test::RandomPolygonSpec spec;
  spec.minVertices = 6;
  spec.maxVertices = 12;
  const Vec2 origin{0.1 * rng.uniform01(), 0.1 * rng.uniform01()};
  const double rp = kCell * 0.25 * std::exp(rng.uniform01() * std::log(10.0));
  const double rq = kCell * 0.25 * std::exp(rng.uniform01() * std::log(10.0));
  const double phi = 2.0 * M_PI * rng.uniform01();
  Pair pair;
  pair.p = test::randomConvexPolygon(rng, origin, rp, spec);
  pair.q = test::randomConvexPolygon(rng, origin + t * (rp + rq) * Vec2{std::cos(phi), std::sin(phi)}, rq, spec);
  pair.coldDirection = centroid(pair.q) - centroid(pair.p);
  return pair;
}

// Overlapping pairs with a positive overlap area, placements t in [0.2, 0.9] (contact through
// deep overlap).
const std::vector<Pair>& overlappingPairs() {
  static const std::vector<Pair> pairs = [] {
    Rng rng(1);
    std::vector<Pair> out;
    while (out.size() < kPairs) {
      Pair pair = makePair(rng, 0.2 + 0.7 * rng.uniform01());
      if (overlapArea(pair.p, pair.q) > 0.0) out.push_back(pair);
    }
    return out;
  }();
  return pairs;
}

// Separated near pairs: disjoint, closest distance at most 0.1 of the smaller radius (the
// pairs the bounding-circle test lets through). The cached direction is the one a cold run
// (cap 64) found for q before a small motion (1e-3 r translation, up to 5e-4 rad rotation);
// the stored q is the moved one, still separated.
const std::vector<Pair>& separatedNearPairs() {
  static const std::vector<Pair> pairs = [] {
    Rng rng(2);
    std::vector<Pair> out;
    while (out.size() < kPairs) {
      Pair pair = makePair(rng, 0.7 + 0.5 * rng.uniform01());
      const test::BgPolygon bp = test::toBoost(pair.p);
      if (test::bg::intersects(bp, test::toBoost(pair.q))) continue;
      const double r = std::min(test::boundingRadiusOf(pair.p), test::boundingRadiusOf(pair.q));
      if (test::bg::distance(bp, test::toBoost(pair.q)) > 0.1 * r) continue;
      Vec2 s = pair.coldDirection;
      if (!findSeparatingVector(pair.p, pair.q, &s, 64)) continue;
      const double phi = 2.0 * M_PI * rng.uniform01();
      const ConvexPolygon moved = test::rotatedAbout(test::translated(pair.q, 1e-3 * r * Vec2{std::cos(phi), std::sin(phi)}),
                                                     centroid(pair.q), 1e-3 * (rng.uniform01() - 0.5));
      if (test::bg::intersects(bp, test::toBoost(moved))) continue;
      pair.q = moved;
      pair.coldDirection = centroid(pair.q) - centroid(pair.p);
      pair.cachedDirection = s;
      out.push_back(pair);
    }
    return out;
  }();
  return pairs;
}

// The pairs of a compression test: bonded neighbours of a random-lattice specimen (a = 1.4 mm,
// 6 cm square, full disorder), which share an edge, with q pushed towards p along the centre
// line by 1e-3 a (the overlap of a specimen strained by about 1 per mille): thin slivers along
// a shared edge, the overlaps that dominate a real run. The first kPairs bonds, in order.
const std::vector<Pair>& packingPairs() {
  static const std::vector<Pair> pairs = [] {
    SpecimenParameters parameters;
    parameters.width = parameters.height = 0.06;  // about 5,300 bonds
    parameters.particleSize = kCell;
    const Specimen specimen = generateSpecimen(parameters);
    std::vector<Pair> out;
    for (const BondSite& bond : specimen.bonds) {
      if (out.size() == kPairs) break;
      Pair pair;
      pair.p = specimen.particles[bond.i];
      const Vec2 d = centroid(specimen.particles[bond.j]) - centroid(pair.p);
      pair.q = test::translated(specimen.particles[bond.j], (-1e-3 * kCell / length(d)) * d);
      pair.coldDirection = d;
      out.push_back(pair);
    }
    return out;
  }();
  return pairs;
}

void setCounters(benchmark::State& state, double found) {
  state.counters["pairs"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["found"] = found / static_cast<double>(state.iterations());
}

// Times `kernel(pair)` (returns whether it found what it looks for) over the pre-generated pairs,
// cycled in a fixed order; reports pairs per CPU second and the fraction found.
template <class Kernel>
void timeOverPairs(benchmark::State& state, const std::vector<Pair>& pairs, Kernel kernel) {
  std::size_t k = 0;
  double found = 0;
  for (auto _ : state) found += kernel(pairs[k++ & (kPairs - 1)]);
  setCounters(state, found);
}

void BM_IntersectConvex(benchmark::State& state) {
  timeOverPairs(state, overlappingPairs(), [](const Pair& pair) {
    ContactGeometry g;
    const bool found = intersectConvex(pair.p, pair.q, &g);
    benchmark::DoNotOptimize(g);
    return found;
  });
}
BENCHMARK(BM_IntersectConvex);

void BM_IntersectConvexPacking(benchmark::State& state) {
  timeOverPairs(state, packingPairs(), [](const Pair& pair) {
    ContactGeometry g;
    const bool found = intersectConvex(pair.p, pair.q, &g);
    benchmark::DoNotOptimize(g);
    return found;
  });
}
BENCHMARK(BM_IntersectConvexPacking);

void BM_OverlapArea(benchmark::State& state) {
  timeOverPairs(state, overlappingPairs(), [](const Pair& pair) {
    const double area = overlapArea(pair.p, pair.q);
    benchmark::DoNotOptimize(area);
    return area > 0.0;
  });
}
BENCHMARK(BM_OverlapArea);

// Separating vector from the given start direction (cold: centre difference; cached: the
// direction found before a small motion).
bool separatingVectorFrom(const Pair& pair, Vec2 start) {
  Vec2 s = start;
  const bool found = findSeparatingVector(pair.p, pair.q, &s, kSeparatingVectorCap);
  benchmark::DoNotOptimize(s);
  return found;
}

void BM_SeparatingVectorCold(benchmark::State& state) {
  timeOverPairs(state, separatedNearPairs(), [](const Pair& pair) { return separatingVectorFrom(pair, pair.coldDirection); });
}
BENCHMARK(BM_SeparatingVectorCold);

void BM_SeparatingVectorCached(benchmark::State& state) {
  timeOverPairs(state, separatedNearPairs(),
                [](const Pair& pair) { return separatingVectorFrom(pair, pair.cachedDirection); });
}
BENCHMARK(BM_SeparatingVectorCached);

bool edgeAxis(const Pair& pair) {
  Vec2 axis;
  const bool found = separatedByEdgeAxis(pair.p, pair.q, &axis);
  benchmark::DoNotOptimize(axis);
  return found;
}

void BM_SeparatedByEdgeAxisSeparated(benchmark::State& state) { timeOverPairs(state, separatedNearPairs(), edgeAxis); }
BENCHMARK(BM_SeparatedByEdgeAxisSeparated);

void BM_SeparatedByEdgeAxisOverlapping(benchmark::State& state) { timeOverPairs(state, overlappingPairs(), edgeAxis); }
BENCHMARK(BM_SeparatedByEdgeAxisOverlapping);

}  // namespace
}  // namespace polycrack

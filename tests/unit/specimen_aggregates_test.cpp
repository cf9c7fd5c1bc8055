// The mesostructure (specimen/aggregates, specimen/phase_cut, force/strength_scatter, the System
// builder's phase pairs): the Fuller grading of the placed aggregates, their gaps, the phases'
// areas, convex particles of one phase each, the bonds' phase pairs and parameters, the strength
// multiplier's distribution, the homogeneous lattice unchanged, and the refused packing.
// Boost.Geometry is the independent oracle of areas, distances and containment.
#include "unit/geometry_oracle.hpp"  // before any Boost.Geometry header

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "polycrack/force/bond_forces.hpp"
#include "polycrack/force/strength_scatter.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/system_state.hpp"
#include "polycrack/specimen/aggregates.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {
namespace {

using test::BgLinestring;
using test::BgPoint;
using test::BgPolygon;
namespace bg = boost::geometry;

BgPolygon toBoost(const Vec2* v, int n) {
  BgPolygon out;
  for (int i = 0; i < n; ++i) bg::append(out.outer(), BgPoint(v[i].x, v[i].y));
  bg::append(out.outer(), BgPoint(v[0].x, v[0].y));
  return out;
}
BgPolygon toBoost(const std::vector<Vec2>& v) { return toBoost(v.data(), static_cast<int>(v.size())); }
BgPolygon toBoost(const ConvexPolygon& p) { return toBoost(p.data(), p.count); }
BgLinestring boundary(const std::vector<Vec2>& v) {
  BgLinestring out;
  for (const Vec2& x : v) bg::append(out, BgPoint(x.x, x.y));
  bg::append(out, BgPoint(v[0].x, v[0].y));
  return out;
}
double intersectionArea(const BgPolygon& p, const BgPolygon& q) {
  std::vector<BgPolygon> parts;
  bg::intersection(p, q, parts);
  double area = 0.0;
  for (const BgPolygon& part : parts) area += bg::area(part);
  return area;
}

// A 150 mm square cut into 2.5 mm cells with concrete's coarse aggregate of 5-20 mm, 0.5 mm apart.
SpecimenParameters concrete(double fraction, std::uint64_t seed = 3) {
  SpecimenParameters p;
  p.width = p.height = 0.15;
  p.particleSize = 2.5e-3;
  p.seed = 11;
  p.mesostructure.areaFraction = fraction;
  p.mesostructure.minSize = 5e-3;
  p.mesostructure.maxSize = 20e-3;
  p.mesostructure.minGap = 0.5e-3;  // 0.1 D_min: packs up to 0.6
  p.mesostructure.seed = seed;
  p.mesostructure.sliverArea = 0.0;  // the exact cut; SliversJoinANeighbourOfTheirCell merges them
  return p;
}

double outlineAreaOf(const std::vector<Vec2>& outline) { return signedArea(outline.data(), static_cast<int>(outline.size())); }

// The area-weighted sieve curve of the placed aggregates against the Fuller curve: the
// Kolmogorov-Smirnov distance sup |F_n(D) - F(D)| of the area-weighted empirical distribution,
// within the 0.1 % critical value 1.95 / sqrt(n_eff) of the effective sample size
// n_eff = (sum A)^2 / sum A^2 (Kish 1965). Each placed aggregate's sieve size is its least width,
// recomputed here by brute force over all vertex-pair directions' perpendiculars (edges).
TEST(specimenAggregates, SieveCurveFollowsFuller) {
  for (double exponent : {0.5, 0.3}) {
    SpecimenParameters p = concrete(0.42);
    p.mesostructure.fullerExponent = exponent;
    const std::vector<Vec2> outline = rectangleOutline(p.width, p.height);
    const std::vector<Aggregate> aggregates = placeAggregates(outline, p.mesostructure);
    ASSERT_GT(aggregates.size(), 50u);
    std::vector<std::pair<double, double>> sizeArea;
    double total = 0.0, squares = 0.0;
    for (const Aggregate& g : aggregates) {
      // least width by the oracle: the thinnest strip between parallel lines through an edge
      double width = std::numeric_limits<double>::infinity();
      const BgPolygon poly = toBoost(g.vertices);
      for (std::size_t i = 0; i < g.vertices.size(); ++i) {
        const Vec2 a = g.vertices[i], b = g.vertices[(i + 1) % g.vertices.size()];
        double far = 0.0;
        for (const Vec2& v : g.vertices) far = std::max(far, std::abs(cross(b - a, v - a)) / length(b - a));
        width = std::min(width, far);
      }
      EXPECT_NEAR(width, g.sieveSize, 1e-12 * g.sieveSize);
      EXPECT_GE(g.sieveSize, p.mesostructure.minSize * (1 - 1e-12));
      EXPECT_LE(g.sieveSize, p.mesostructure.maxSize * (1 + 1e-12));
      EXPECT_NEAR(bg::area(poly), g.area, 1e-12 * g.area);
      sizeArea.emplace_back(g.sieveSize, g.area);
      total += g.area;
      squares += g.area * g.area;
    }
    std::sort(sizeArea.begin(), sizeArea.end());
    double below = 0.0, ks = 0.0;
    for (const auto& [size, area] : sizeArea) {
      const double fuller = fullerAreaPassing(size, p.mesostructure);
      ks = std::max(ks, std::abs(below / total - fuller));
      below += area;
      ks = std::max(ks, std::abs(below / total - fuller));
    }
    const double effective = total * total / squares;
    EXPECT_LT(ks, 1.95 / std::sqrt(effective)) << "n = " << aggregates.size() << ", n_eff = " << effective;
    // The placed fraction: never above the target, short of it by less than 1 % of the specimen.
    const double fraction = total / outlineAreaOf(outline);
    EXPECT_LE(fraction, 0.42 * (1 + 1e-12));
    EXPECT_GT(fraction, 0.41);
    // Largest first.
    for (std::size_t k = 1; k < aggregates.size(); ++k) EXPECT_GE(aggregates[k - 1].area, aggregates[k].area);
  }
}

// Each aggregate lies inside the outline (concave here: an L) at >= min_gap from its boundary
// and from every other aggregate (Boost.Geometry's distances, 1e-12 relative slack).
TEST(specimenAggregates, NoOverlapAndTheGapHeld) {
  SpecimenParameters p = concrete(0.35);
  p.mesostructure.minGap = 1.5e-3;
  p.mesostructure.elongation = 2.5;
  p.mesostructure.angularity = 1.0;
  const std::vector<Vec2> outline = {{0.0, 0.0}, {0.15, 0.0}, {0.15, 0.07}, {0.07, 0.07}, {0.07, 0.15}, {0.0, 0.15}};
  const std::vector<Aggregate> aggregates = placeAggregates(outline, p.mesostructure);
  ASSERT_GT(aggregates.size(), 20u);
  const BgPolygon region = toBoost(outline);
  const BgLinestring edge = boundary(outline);
  std::vector<BgPolygon> polys;
  for (const Aggregate& g : aggregates) {
    polys.push_back(toBoost(g.vertices));
    EXPECT_TRUE(isConvexCounterClockwise(g.vertices.data(), static_cast<int>(g.vertices.size())));
    EXPECT_TRUE(bg::within(polys.back(), region));
    EXPECT_GE(bg::distance(polys.back(), edge), 1.5e-3 * (1 - 1e-12));
  }
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polys.size(); ++i) {
    for (std::size_t j = i + 1; j < polys.size(); ++j) {
      const double d = bg::distance(polys[i], polys[j]);
      least = std::min(least, d);
      EXPECT_NEAR(convexDistance(aggregates[i].vertices, aggregates[j].vertices), d, 1e-12 * 0.15);
    }
  }
  EXPECT_GE(least, 1.5e-3 * (1 - 1e-12));
  EXPECT_LT(least, 3e-3) << "a dense packing has some pairs near the least gap";
}

TEST(specimenAggregates, ReproducibleFromTheSeed) {
  const std::vector<Vec2> outline = rectangleOutline(0.15, 0.15);
  const SpecimenParameters p = concrete(0.3, 5);
  const std::vector<Aggregate> a = placeAggregates(outline, p.mesostructure);
  const std::vector<Aggregate> b = placeAggregates(outline, p.mesostructure);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(a[k].vertices == b[k].vertices);
  const std::vector<Aggregate> c = placeAggregates(outline, concrete(0.3, 6).mesostructure);
  EXPECT_FALSE(c.size() == a.size() && c[0].vertices == a[0].vertices);
}

// Particle i of `s`: its area, the part of it inside its own aggregate (0 for mortar) and inside
// any aggregate, by the oracle's intersections.
struct AreaInAggregates {
  double area = 0.0, inOwn = 0.0, inAny = 0.0;
};
AreaInAggregates areaInAggregates(const Specimen& s, const std::vector<BgPolygon>& aggregates, std::size_t i) {
  const ConvexPolygon& particle = s.particles[i];
  AreaInAggregates out;
  out.area = signedArea(particle);
  const BgPolygon poly = toBoost(particle);
  Vec2 lo = particle[0], hi = particle[0];
  for (int v = 1; v < particle.count; ++v) {
    lo = {std::min(lo.x, particle[v].x), std::min(lo.y, particle[v].y)};
    hi = {std::max(hi.x, particle[v].x), std::max(hi.y, particle[v].y)};
  }
  for (std::size_t g = 0; g < aggregates.size(); ++g) {
    Vec2 glo, ghi;
    outlineBounds(s.aggregates[g].vertices, &glo, &ghi);
    if (ghi.x < lo.x || glo.x > hi.x || ghi.y < lo.y || glo.y > hi.y) continue;
    const double shared = intersectionArea(poly, aggregates[g]);
    out.inAny += shared;
    if (static_cast<std::int32_t>(g) == s.aggregateIndex[i]) out.inOwn = shared;
  }
  return out;
}

std::vector<BgPolygon> aggregatePolygons(const Specimen& s) {
  std::vector<BgPolygon> out;
  for (const Aggregate& g : s.aggregates) out.push_back(toBoost(g.vertices));
  return out;
}

// Every particle convex and in exactly one phase (inside its aggregate, or outside all of them,
// by the oracle's intersection areas to 1e-9 of its area); the area of every aggregate, of the
// mortar and of the specimen conserved to 1e-9 relative (the exact cut: no sliver merged).
TEST(specimenAggregates, ParticlesTileThePhases) {
  const SpecimenParameters p = concrete(0.4);
  const Specimen s = generateSpecimen(p);
  ASSERT_FALSE(s.aggregates.empty());
  ASSERT_EQ(s.phase.size(), s.particles.size());
  ASSERT_EQ(s.aggregateIndex.size(), s.particles.size());
  EXPECT_EQ(s.slivers.count, 0u);
  const std::vector<BgPolygon> aggregates = aggregatePolygons(s);
  std::vector<double> aggregateArea(s.aggregates.size(), 0.0);
  double mortarArea = 0.0, totalArea = 0.0;
  std::size_t aggregateParticles = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    ASSERT_TRUE(isConvexCounterClockwise(s.particles[i].data(), s.particles[i].count)) << "particle " << i;
    const AreaInAggregates in = areaInAggregates(s, aggregates, i);
    totalArea += in.area;
    const std::int32_t k = s.aggregateIndex[i];
    EXPECT_EQ(s.phase[i] == Phase::Aggregate, k >= 0);
    if (k >= 0) {
      EXPECT_NEAR(in.inOwn, in.area, 1e-9 * in.area) << "aggregate particle " << i << " not inside aggregate " << k;
      aggregateArea[static_cast<std::size_t>(k)] += in.area;
      ++aggregateParticles;
    } else {
      mortarArea += in.area;
      EXPECT_LE(in.inAny, 1e-9 * in.area) << "mortar particle " << i << " overlaps an aggregate";
    }
  }
  const double specimenArea = outlineAreaOf(s.outline);
  double allAggregates = 0.0;
  for (std::size_t g = 0; g < s.aggregates.size(); ++g) {
    EXPECT_NEAR(aggregateArea[g], s.aggregates[g].area, 1e-9 * s.aggregates[g].area) << "aggregate " << g;
    allAggregates += s.aggregates[g].area;
  }
  EXPECT_NEAR(mortarArea, specimenArea - allAggregates, 1e-9 * (specimenArea - allAggregates));
  EXPECT_NEAR(totalArea, specimenArea, 1e-9 * specimenArea);
  EXPECT_GT(aggregateParticles, s.particles.size() / 4);
  EXPECT_GT(s.subParticleCount, 0u);
}

// The slivers of the cut merged into a neighbouring piece of their cell (mesostructure.sliver_area,
// specimen/phase_cut.hpp), against the exact cut of the same aggregates: the area that changed
// phase is the record's, by the oracle (the aggregate particles' area outside their aggregate sums
// to `toAggregate`, the mortar particles' area inside an aggregate to `toMortar`, to 1e-9 of the
// aggregates' area); the specimen's area kept to 1e-9; every particle convex and of one phase; no
// bond joins two aggregates; below the threshold at most the slivers kept (the exact cut has
// hundreds there, down to 1e-8 a^2).
TEST(specimenAggregates, SliversJoinANeighbourOfTheirCell) {
  SpecimenParameters exact = concrete(0.4);
  SpecimenParameters merging = exact;
  merging.mesostructure.sliverArea = 0.1;
  const Specimen s0 = generateSpecimen(exact);
  const Specimen s = generateSpecimen(merging);
  ASSERT_EQ(s.aggregates.size(), s0.aggregates.size());
  for (std::size_t g = 0; g < s.aggregates.size(); ++g) EXPECT_TRUE(s.aggregates[g].vertices == s0.aggregates[g].vertices);
  const double a2 = exact.particleSize * exact.particleSize;
  const auto countBelow = [&](const Specimen& x) {
    std::size_t n = 0;
    for (const ConvexPolygon& q : x.particles) n += signedArea(q) < 0.1 * a2 ? 1 : 0;
    return n;
  };
  EXPECT_GT(countBelow(s0), 200u);
  EXPECT_LE(countBelow(s), s.slivers.kept);
  EXPECT_GT(s.slivers.count, countBelow(s0) / 2);
  EXPECT_LT(s.particles.size(), s0.particles.size());

  const std::vector<BgPolygon> aggregates = aggregatePolygons(s);
  double totalArea = 0.0, outsideOwn = 0.0, mortarInside = 0.0, allAggregates = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    ASSERT_TRUE(isConvexCounterClockwise(s.particles[i].data(), s.particles[i].count)) << "particle " << i;
    const AreaInAggregates in = areaInAggregates(s, aggregates, i);
    totalArea += in.area;
    EXPECT_EQ(s.phase[i] == Phase::Aggregate, s.aggregateIndex[i] >= 0);
    if (s.aggregateIndex[i] >= 0) {
      outsideOwn += in.area - in.inOwn;
      EXPECT_NEAR(in.inAny, in.inOwn, 1e-9 * in.area) << "aggregate particle " << i << " reaches another aggregate";
    } else {
      mortarInside += in.inAny;
    }
  }
  for (const Aggregate& g : s.aggregates) allAggregates += g.area;
  EXPECT_NEAR(outsideOwn, s.slivers.toAggregate, 1e-9 * allAggregates);
  EXPECT_NEAR(mortarInside, s.slivers.toMortar, 1e-9 * allAggregates);
  EXPECT_GT(s.slivers.toAggregate + s.slivers.toMortar, 0.0);
  EXPECT_LT(s.slivers.toAggregate + s.slivers.toMortar, 0.1 * a2 * static_cast<double>(s.slivers.count));
  EXPECT_NEAR(totalArea, outlineAreaOf(s.outline), 1e-9 * outlineAreaOf(s.outline));
  for (const BondSite& b : s.bonds) {
    const std::int32_t gi = s.aggregateIndex[b.i], gj = s.aggregateIndex[b.j];
    EXPECT_FALSE(gi >= 0 && gj >= 0 && gi != gj) << "bond " << b.i << "-" << b.j << " joins two aggregates";
  }
}

// The bonds' phase pairs are those of their particles; a bond inside an aggregate joins two
// pieces of the same one; the interface bonds' common edges lie on an aggregate's boundary and
// cover the aggregates' perimeters (the interface is a line of the tessellation, to 1e-6
// relative: the stubs below kBondEdge a carry no bond); each bond's stiffness and strength are
// its pair's scales of the [bonds] values.
TEST(specimenAggregates, BondsCarryTheirPhasePair) {
  SimulationParameters parameters;
  parameters.specimen = concrete(0.4);
  MesostructureParameters& meso = parameters.specimen.mesostructure;
  meso.aggregate = {2.8, 2.0, 0.5};
  meso.mortar = {1.0, 1.0, 1.0};
  meso.interface = {0.7, 0.25, 2.0};
  const Specimen specimen = generateSpecimen(parameters.specimen);
  const System s = buildSystem(specimen, parameters);
  ASSERT_EQ(s.bonds.phasePair.size(), s.bonds.size());
  ASSERT_EQ(s.phase.size(), s.particleCount());
  const double a = parameters.specimen.particleSize;
  const double flexibility = beamShearFlexibility(parameters.bonds);
  int counts[3] = {0, 0, 0};
  double interfaceLength = 0.0;
  const PhaseBondScales* scales[3] = {&meso.mortar, &meso.interface, &meso.aggregate};
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const std::uint32_t i = s.bonds.first[k], j = s.bonds.second[k];
    const int pair = s.bonds.phasePair[k];
    EXPECT_EQ(pair, static_cast<int>(specimen.phase[i]) + static_cast<int>(specimen.phase[j]));
    ++counts[pair];
    const PhaseBondScales& scale = *scales[pair];
    const double h = s.bonds.sharedEdgeLength[k], L0 = s.bonds.restLength[k];
    EXPECT_NEAR(s.bonds.axialStiffness[k] * L0 / (h * s.thickness), scale.stiffness * parameters.bonds.stiffness,
                1e-12 * scale.stiffness * parameters.bonds.stiffness);
    EXPECT_NEAR(s.bonds.shearParameter[k], scale.shearFlexibility * flexibility * (h / L0) * (h / L0),
                1e-12 * std::abs(scale.shearFlexibility * flexibility));
    EXPECT_EQ(s.bonds.strengthFactor[k], scale.strength);
    if (pair == static_cast<int>(PhasePair::AggregateAggregate)) {
      EXPECT_EQ(specimen.aggregateIndex[i], specimen.aggregateIndex[j]);
    }
    if (pair == static_cast<int>(PhasePair::Interface)) {
      interfaceLength += h;
      const std::int32_t g = std::max(specimen.aggregateIndex[i], specimen.aggregateIndex[j]);
      const BondSite& site = specimen.bonds[k];
      const double off = bg::distance(BgPoint(site.edgeMidpoint.x, site.edgeMidpoint.y),
                                      boundary(specimen.aggregates[static_cast<std::size_t>(g)].vertices));
      EXPECT_LE(off, 1e-9 * a) << "interface bond " << k << " off its aggregate's boundary";
    }
  }
  double perimeter = 0.0;
  for (const Aggregate& g : specimen.aggregates) perimeter += bg::perimeter(toBoost(g.vertices));
  EXPECT_NEAR(interfaceLength, perimeter, 1e-6 * perimeter);
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[1], 0);
  EXPECT_GT(counts[2], 0);
}

// The multiplier's sample mean and standard deviation against the law's (N = 2e5): the mean
// within 5 standard errors s / sqrt(N), the variance within 5 of its standard errors
// sqrt((m4 - s^4) / N) (m4 the sample's fourth central moment); every draw positive.
void expectMoments(const MesostructureParameters& p, double mean, double deviation) {
  StrengthScatter scatter(p);
  constexpr int kDraws = 200000;
  std::vector<double> w(kDraws);
  for (double& x : w) x = scatter.draw();
  const double sampleMean = std::accumulate(w.begin(), w.end(), 0.0) / kDraws;
  double m2 = 0.0, m4 = 0.0;
  for (double x : w) {
    const double d = (x - sampleMean) * (x - sampleMean);
    m2 += d;
    m4 += d * d;
  }
  m2 /= kDraws;
  m4 /= kDraws;
  EXPECT_GT(*std::min_element(w.begin(), w.end()), 0.0);
  EXPECT_NEAR(sampleMean, mean, 5.0 * std::sqrt(m2 / kDraws));
  EXPECT_NEAR(m2, deviation * deviation, 5.0 * std::sqrt((m4 - m2 * m2) / kDraws));
}

TEST(specimenAggregates, StrengthMultiplierHasItsDistribution) {
  MesostructureParameters p;
  p.strengthSpread = 0.2;
  p.strengthDistribution = StrengthDistribution::Weibull;
  const double m = weibullModulusForSpread(0.2);
  EXPECT_NEAR(std::sqrt(std::tgamma(1 + 2 / m) / std::pow(std::tgamma(1 + 1 / m), 2) - 1), 0.2, 1e-12);
  EXPECT_NEAR(m, 5.797, 1e-3);
  expectMoments(p, 1.0, 0.2);
  p.strengthSpread = 0.5;  // truncated at 0: mean 1.0276, deviation 0.4673
  p.strengthDistribution = StrengthDistribution::Gaussian;
  double mean, deviation;
  truncatedGaussianMoments(0.5, &mean, &deviation);
  EXPECT_NEAR(mean, 1.0276, 1e-4);
  expectMoments(p, mean, deviation);
  p.strengthSpread = 0.0;
  StrengthScatter none(p);
  EXPECT_EQ(none.draw(), 1.0);
}

// A homogeneous lattice with the random strength: every bond its multiplier, no phases.
TEST(specimenAggregates, RandomStrengthWithoutAggregates) {
  SimulationParameters parameters;
  parameters.specimen.particleSize = 2.5e-3;
  parameters.specimen.mesostructure.strengthSpread = 0.15;
  const System s = buildSystem(generateSpecimen(parameters.specimen), parameters);
  EXPECT_TRUE(s.phase.empty());
  EXPECT_TRUE(s.bonds.phasePair.empty());
  StrengthScatter scatter(parameters.specimen.mesostructure);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) ASSERT_EQ(s.bonds.strengthFactor[k], scatter.draw());
}

// A [mesostructure] section of defaults is today's lattice bit for bit: the same particles,
// bonds and System fingerprint as a config without it, every strength factor exactly 1.
TEST(specimenAggregates, DefaultsAreTheHomogeneousLattice) {
  const std::string base = "[specimen]\nparticle_size = 0.004\n";
  const SimulationParameters without = parseConfig(base, "without.toml", {});
  const SimulationParameters with = parseConfig(
      base + "[mesostructure]\narea_fraction = 0.0\nmortar_strength = 1.0\nstrength_spread = 0.0\n", "with.toml", {});
  const Specimen a = generateSpecimen(without.specimen), b = generateSpecimen(with.specimen);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    ASSERT_EQ(a.particles[i].count, b.particles[i].count);
    for (int v = 0; v < a.particles[i].count; ++v) ASSERT_TRUE(a.particles[i][v] == b.particles[i][v]);
  }
  EXPECT_TRUE(b.phase.empty() && b.aggregates.empty());
  const System sa = buildSystem(a, without), sb = buildSystem(b, with);
  EXPECT_EQ(systemFingerprint(sa), systemFingerprint(sb));
  for (double f : sb.bonds.strengthFactor) ASSERT_EQ(f, 1.0);
}

// A fraction the take-and-place cannot reach is refused, naming the key: beyond the key's range
// by the config reader, below it (but too dense for these aggregates) by the generator.
TEST(specimenAggregates, UnplaceableFractionRefused) {
  const std::string base = "[specimen]\nparticle_size = 0.004\n[mesostructure]\nmin_size = 0.008\nmax_size = 0.03\n";
  try {
    parseConfig(base + "area_fraction = 0.75\n", "dense.toml", {});
    ADD_FAILURE() << "0.75 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("mesostructure.area_fraction"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  const SimulationParameters p = parseConfig(base + "area_fraction = 0.65\n", "dense.toml", {});
  try {
    generateSpecimen(p.specimen);
    ADD_FAILURE() << "0.65 placed";
  } catch (const SpecimenError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mesostructure.area_fraction: 0.65 cannot be placed", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace polycrack

// The virtual laboratory tests of `polycrack calibrate` (studies/calibration) against closed forms:
// the modulus of the regular square lattice, its zero lateral ratio, the scaling of E with the
// stiffnesses, the elastic-window fit and the Brazilian formula (docs/calibration.md); the notched
// beam that an evaluation with a G_F target adds.
#include "polycrack/studies/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "polycrack/experiments/compression.hpp"
#include "polycrack/analysis/linear_fit.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/specimen/outline.hpp"
#include "polycrack/studies/calibration_search.hpp"

namespace polycrack {
namespace {

// Elastic part only: a 10 x 10 particle square of 5 mm particles, stopped at a nominal platen
// strain of 4e-4 (no bar breaks: tension only from disorder, far below max_strain 0.003).
CalibrationOptions elasticOnly() {
  CalibrationOptions o;
  o.compressionSide = 10.0;
  o.maxStrain = 4.0e-4;
  return o;
}

SimulationParameters coarse(double disorder, double contactStiffness) {
  SimulationParameters p;
  p.specimen.particleSize = 0.005;
  p.specimen.disorder = disorder;
  p.material.contactStiffness = contactStiffness;
  p.bonds.model = BondModel::Bar;
  p.bonds.stiffness = 30.0e9;
  return p;
}

ElasticFit elasticFit(const SimulationParameters& p, const CalibrationOptions& o) {
  const VirtualTestRun run = runVirtualTest(compressionTestParameters(p, o), o, {});
  EXPECT_EQ(run.endReason, EndReason::MaxDisplacement);
  EXPECT_EQ(run.series.last(channel::kBrokenBars), 0.0);
  const double area = run.width * p.specimen.thickness;
  const ElasticFit f = fitElastic(run.series, area, run.peakLoad / area, o.elasticLow, o.elasticHigh);
  return f;
}

// Near-regular lattice (disorder 1e-9: squares of side a, bars to the 4 edge neighbours only)
// compressed along a lattice axis. Per column of width a a vertical bar carries E_b a d eps and the
// overlap of two squares (area a * a eps, l = 2 a / sqrt(pi)) the contact force
// k d A / l = (sqrt(pi) / 2) k d a eps, so E = E_b + (sqrt(pi) / 2) k (band gauges, which leave
// the platen contacts out). Horizontal bars stay unstrained: nu = 0.
// Tolerance 2 % on E (the test is dynamic; the fit is over 10-40 % of the last load), 0.01 on nu.
TEST(CalibrationElastic, RegularLatticeModulusIsBarPlusContactClosedForm) {
  const double barModulus = 30.0e9;
  for (const double contactStiffness : {0.05 * barModulus, barModulus}) {
    const ElasticFit fit = elasticFit(coarse(1e-9, contactStiffness), elasticOnly());
    ASSERT_TRUE(fit.valid());
    const double expected = barModulus + 0.5 * std::sqrt(std::numbers::pi) * contactStiffness;
    EXPECT_NEAR(fit.youngsModulus, expected, 0.02 * expected) << "k = " << contactStiffness;
    EXPECT_NEAR(fit.poissonRatio, 0.0, 0.01);
    EXPECT_GT(fit.r2, 0.999);
    // The platen travel adds the two platen contacts (l = 2 r = 2 a / sqrt(pi): overlap depth
    // 2 a sigma / (sqrt(pi) k) each) to the bonds between the n = 10 rows of rigid particles,
    // which span (n - 1) a of the height n a: 1 / E_platen = (n - 1) / (n E) + 4 / (sqrt(pi) k n).
    const double n = 10.0;
    const double platen = 1.0 / ((n - 1.0) / (n * expected) + 4.0 / (std::sqrt(std::numbers::pi) * contactStiffness * n));
    EXPECT_NEAR(fit.youngsModulusPlaten, platen, 0.02 * platen);
  }
}

// E is homogeneous of degree 1 in the two stiffnesses (bars and contacts), at fixed geometry:
// doubling bonds.stiffness and material.contact_stiffness doubles E within 1 % and leaves nu
// unchanged within 0.01 (full random lattice, where both contribute).
TEST(CalibrationElastic, ModulusScalesLinearlyWithTheStiffnesses) {
  const CalibrationOptions o = elasticOnly();
  SimulationParameters p = coarse(1.0, 30.0e9);
  const ElasticFit single = elasticFit(p, o);
  p.bonds.stiffness *= 2.0;
  p.material.contactStiffness *= 2.0;
  const ElasticFit twice = elasticFit(p, o);
  ASSERT_TRUE(single.valid() && twice.valid());
  EXPECT_NEAR(twice.youngsModulus / single.youngsModulus, 2.0, 0.02);
  EXPECT_NEAR(twice.poissonRatio, single.poissonRatio, 0.01);
  EXPECT_GT(single.poissonRatio, 0.0);
}

TEST(CalibrationFormulas, BrazilianTensileStrength) {
  // 2 P / (pi D d): P = 10 kN on a disc of D = 50 mm, d = 0.1 m gives 1.2732 MPa.
  EXPECT_NEAR(brazilianTensileStrength(10.0e3, 0.05, 0.1), 2.0e4 / (std::numbers::pi * 0.005), 1e-9);
  EXPECT_NEAR(brazilianTensileStrength(10.0e3, 0.05, 0.1), 1.27324e6, 10.0);
}

TEST(CalibrationFormulas, FlattenedDiscOutline) {
  // Vertices on the circle, symmetric, bounding box D x D cos(alpha) with sin(alpha) = b / D,
  // the top and bottom edges the flats of width b; the area is the circle's less the two
  // segments, R^2 (2 alpha - sin 2 alpha) / 2 each, within the polygon's chord error.
  const double diameter = 0.06, flat = 0.1, r = 0.5 * diameter;
  const Vec2 centre{0.03, 0.03 * std::sqrt(1.0 - flat * flat)};
  const std::vector<Vec2> outline = flattenedDiscOutline(centre, diameter, flat, 128);
  EXPECT_EQ(outlineProblem(outline), "");
  for (const Vec2& v : outline) EXPECT_NEAR(length(v - centre), r, 1e-15);
  Vec2 lo, hi;
  outlineBounds(outline, &lo, &hi);
  const double alpha = std::asin(flat);
  EXPECT_NEAR(hi.x - lo.x, diameter, 1e-15);
  EXPECT_NEAR(hi.y - lo.y, diameter * std::cos(alpha), 1e-15);
  EXPECT_NEAR(lo.x, 0.0, 1e-15);
  EXPECT_NEAR(lo.y, 0.0, 1e-15);
  int flats = 0;
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec2 a = outline[k], b = outline[(k + 1) % outline.size()];
    if (std::abs(a.y - b.y) < 1e-15) {
      ++flats;
      EXPECT_NEAR(length(b - a), flat * diameter, 1e-15);
    }
  }
  EXPECT_EQ(flats, 2);
  const double segment = 0.5 * r * r * (2.0 * alpha - std::sin(2.0 * alpha));
  const double area = std::numbers::pi * r * r - 2.0 * segment;
  EXPECT_GT(signedArea(outline.data(), static_cast<int>(outline.size())), 0.0);
  EXPECT_NEAR(signedArea(outline.data(), static_cast<int>(outline.size())), area, 1e-3 * area);
}

TEST(CalibrationFormulas, LeastSquaresLineIsExactOnALine) {
  const std::vector<double> x{1e-3, 1.1e-3, 1.3e-3, 1.6e-3}, y{4.0, 4.3, 4.9, 5.8};  // y = 1 + 3000 x
  const LinearFit fit = fitLine(x, y);
  ASSERT_TRUE(fit.valid());
  EXPECT_NEAR(fit.slope, 3000.0, 1e-9);
  EXPECT_NEAR(fit.intercept, 1.0, 1e-12);
  EXPECT_NEAR(fit.r2, 1.0, 1e-12);
  EXPECT_FALSE(fitLine(std::vector<double>{1.0, 1.0}, std::vector<double>{2.0, 3.0}).valid());
}

// The elastic window: rows in [0.1, 0.4] x the peak stress, before the first broken bar.
TEST(CalibrationFormulas, ElasticWindowStopsAtTheFirstBreak) {
  const double modulus = 20.0e9, nu = 0.2;
  Series rows(compressionChannels());
  std::vector<double> r(rows.channelCount(), 0.0);
  const auto set = [&](const char* name, double value) { r[rows.channel(name)] = value; };
  for (int k = 0; k <= 100; ++k) {
    const double eps = 1e-5 * k;
    set(channel::kStrainLong, -eps);
    set(channel::kStrainLongPlaten, -1.25 * eps);
    set(channel::kStrainLat, nu * eps);
    set(channel::kStress, modulus * eps);
    set(channel::kLoad, modulus * eps * 0.01);  // area 0.01 m^2
    set(channel::kLoadLower, modulus * eps * 0.01);
    set(channel::kStrainRatioRve, nu);
    set(channel::kBrokenBars, k >= 30 ? 1.0 : 0.0);  // first break at 30 % of the peak
    rows.append(r);
  }
  const ElasticFit fit = fitElastic(rows, 0.01, modulus * 1e-3, 0.1, 0.4);
  EXPECT_EQ(fit.rows, 20u);  // rows 10..29
  EXPECT_NEAR(fit.youngsModulus, modulus, 1e-6 * modulus);
  EXPECT_NEAR(fit.youngsModulusPlaten, modulus / 1.25, 1e-6 * modulus);
  EXPECT_NEAR(fit.poissonRatio, nu, 1e-9);
  EXPECT_NEAR(fit.strainRatioRve, nu, 1e-12);
}

// The verdicts on constructed results: both tests collapsed within 100 transits: none; a test
// after 10 transits: not quasi-static (a warning); the Brazilian test stopped by max_steps: its
// strength a lower bound, with the key to raise; an unstable compression test: failed, and the
// Brazilian test (not run) is not judged.
TEST(CalibrationVerdicts, EachOutcomeGetsItsVerdictInOrder) {
  using Kind = CalibrationVerdict::Kind;
  CalibrationResult r;
  r.maxSteps = 1234;
  r.compression.endReason = r.brazilian.endReason = EndReason::Collapse;
  r.compressionTransitTimes = r.brazilianTransitTimes = 100.0;
  EXPECT_TRUE(calibrationVerdicts(r).empty());
  EXPECT_FALSE(calibrationFailed(calibrationVerdicts(r)));

  r.compressionTransitTimes = 10.0;
  r.brazilian.endReason = EndReason::MaxSteps;
  std::vector<CalibrationVerdict> v = calibrationVerdicts(r);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].kind, Kind::NotQuasiStatic);
  EXPECT_EQ(v[0].test, "compression");
  EXPECT_NE(v[0].message.find("10.0 transit times"), std::string::npos) << v[0].message;
  EXPECT_NE(v[0].message.find("loading.velocity"), std::string::npos) << v[0].message;
  EXPECT_EQ(v[1].kind, Kind::PeakNotReached);
  EXPECT_EQ(v[1].test, "brazilian");
  EXPECT_NE(v[1].message.find("run.max_steps = 1234"), std::string::npos) << v[1].message;
  EXPECT_FALSE(calibrationFailed(v)) << "warnings only";

  r.compression.endReason = EndReason::Unstable;
  r.compression.instability = "particle 7 overlaps";
  v = calibrationVerdicts(r);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].kind, Kind::Unstable);
  EXPECT_NE(v[1].message.find("particle 7 overlaps"), std::string::npos);
  EXPECT_TRUE(calibrationFailed(v));
  EXPECT_STREQ(calibrationVerdictName(Kind::PeakNotReached), "peak_not_reached");
}

// Elasticity puts the largest tensile stress of a diametrically loaded disc on the loaded
// diameter (Hertz 1883; Timoshenko & Goodier, Theory of Elasticity: the disc under diametral
// compression): the bonds that break by the peak lie mostly within D/8 of it (at least half here; seeds 1-6 give 80-100 %), and the disc collapses
// (splits). A small disc, D = 12 a, at 5 /s (about 40 transit times to the peak).
TEST(CalibrationBrazilian, SmallDiscSplitsAlongTheLoadedDiameter) {
  SimulationParameters p;
  p.specimen.particleSize = 0.005;
  p.loading.velocity = 0.5;  // over the config's 0.1 m: 5 /s
  CalibrationOptions o;
  o.discDiameter = 12.0;
  const VirtualTestRun run = runVirtualTest(brazilianTestParameters(p, o), o, {});
  ASSERT_TRUE(run.peakReached()) << endReasonName(run.endReason);
  std::size_t central = 0, total = 0;
  const double diameter = 12.0 * p.specimen.particleSize;
  for (const BondBreak& b : run.breaks) {
    if (static_cast<double>(b.step) > run.atPeak(channel::kStep)) continue;
    ++total;
    if (std::abs(b.midpoint.x - 0.5 * run.width) < diameter / 8.0) ++central;
  }
  EXPECT_GT(total, 0u);
  EXPECT_GE(2 * central, total);
}

// An evaluation with a G_F target runs the notched beam on every seed: a coarse config (5 mm
// particles, beams with the failure surface; a beam 5 a deep and 20 a long, about 100
// particles, the squares 8 a, the discs 12 a) measures a positive, finite G_F on each, and the
// bonds' fracture energy is what the beam's work of fracture is made of: ten times more bond
// energy gives a larger measured G_F (a physical fact, not a tolerance: the mean rises by more
// than the seeds' scatter).
TEST(CalibrationFractureEnergy, EvaluationMeasuresAGFThatGrowsWithTheBondsFractureEnergy) {
  SimulationParameters p;
  p.specimen.particleSize = 0.005;
  p.loading.velocity = 2.0;  // over the config's 0.1 m: 20 /s
  p.bonds.failure = BondFailure::Surface;
  p.bonds.surface.fractureEnergy = 20.0;
  CalibrationOptions o;
  o.compressionSide = 8.0;
  o.discDiameter = 12.0;
  o.beamDepth = 5.0;
  const CalibrationSearchPlan plan = planCalibrationSearch(p, {{TargetQuantity::FractureEnergy, 140.0}}, 3);
  ASSERT_EQ(plan.parameters.size(), 1u);
  ASSERT_EQ(plan.parameters[0].name, "bonds.fracture_energy");
  const SearchEvaluation low = measureSearchPoint(p, plan, {20.0}, o, {});
  const SearchEvaluation high = measureSearchPoint(p, plan, {200.0}, o, {});
  for (const SearchEvaluation* e : {&low, &high}) {
    ASSERT_FALSE(e->unstable);
    ASSERT_EQ(e->perSeed[0].size(), 3u);
    for (const double gf : e->perSeed[0]) {
      EXPECT_TRUE(std::isfinite(gf));
      EXPECT_GT(gf, 0.0);
    }
    EXPECT_GT(e->std[0], 0.0) << "three lattices, three values";
  }
  EXPECT_GT(high.mean[0] - low.mean[0], high.std[0] + low.std[0])
      << "G_F " << low.mean[0] << " +- " << low.std[0] << " N/m at 20 N/m, " << high.mean[0] << " +- " << high.std[0]
      << " N/m at 200 N/m";
  std::printf("G_F %.1f +- %.1f N/m (bond 20 N/m), %.1f +- %.1f N/m (bond 200 N/m); %.1f s + %.1f s\n", low.mean[0],
              low.std[0], high.mean[0], high.std[0], low.wallSeconds, high.wallSeconds);
  for (const std::string& v : high.verdicts) std::printf("verdict: %s\n", v.c_str());
}

}  // namespace
}  // namespace polycrack

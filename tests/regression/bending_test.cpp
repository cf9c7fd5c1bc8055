// Three-point bending on the rig (experiments/bending): the notched beam's outline and lattice,
// the supports and the nose where the standard puts them, the fracture energy's integral, and a
// small beam run through the program: its channels, its flexural strength from 3 P S / (2 d
// (h - a0)^2), its fracture energy from its own series, the crack mouth opening at the peak; the
// crack mouth opening as the clip gauge measures it (the change of the straight distance between
// its two gauge points), against closed forms under a rigid rotation and a relative offset.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "polycrack/experiments/bending.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

SimulationParameters notchedBeam() {
  SimulationParameters p;
  p.test.kind = TestKind::Bending;
  p.specimen.width = 0.1;
  p.specimen.height = 0.025;
  p.specimen.particleSize = 0.0025;
  p.specimen.notchDepth = 0.005;
  p.specimen.notchWidth = 0.002;
  p.loading.span = 0.08;
  return p;
}

TEST(BendingGeometry, NotchedBeamIsCutFromTheLattice) {
  const SimulationParameters p = notchedBeam();
  const std::vector<Vec2> outline = notchedBeamOutline(0.1, 0.025, 0.005, 0.002);
  ASSERT_EQ(outline.size(), 8u);
  EXPECT_NEAR(signedArea(outline.data(), 8), 0.1 * 0.025 - 0.005 * 0.002, 1e-18);  // CCW
  EXPECT_EQ(notchedBeamOutline(0.1, 0.025, 0.0, 0.002), rectangleOutline(0.1, 0.025));
  const Specimen specimen = generateSpecimen(p.specimen);
  // The particles tile the notched beam: their areas sum to its area, and none lies in the notch.
  double area = 0.0;
  for (const ConvexPolygon& particle : specimen.particles) {
    area += signedArea(particle);
    const Vec2 c = centroid(particle);
    EXPECT_FALSE(std::abs(c.x - 0.05) < 0.001 && c.y < 0.005) << "a particle in the notch at " << c.x << ", " << c.y;
  }
  EXPECT_NEAR(area / (0.1 * 0.025 - 0.005 * 0.002), 1.0, 1e-9);
  // No bond crosses the notch.
  for (const BondSite& bond : specimen.bonds) {
    const double xi = centroid(specimen.particles[bond.i]).x, xj = centroid(specimen.particles[bond.j]).x;
    if ((xi < 0.05) != (xj < 0.05)) {
      EXPECT_GE(bond.edgeMidpoint.y, 0.005 - 1e-12) << "a bond across the notch";
    }
  }
}

TEST(BendingGeometry, SupportsAndNoseTouchTheBeamAtSpanAndMidSpan) {
  const SimulationParameters p = notchedBeam();
  LabTest test(p, generateSpecimen(p.specimen));
  const System& s = test.system();
  const double radius = rollerRadius(p);
  EXPECT_EQ(radius, 0.005);  // 2 a
  const auto apex = [](const ConvexPolygon& polygon, bool highest) {
    Vec2 best = polygon[0];
    for (int v = 1; v < polygon.count; ++v) {
      if (highest ? polygon[v].y > best.y : polygon[v].y < best.y) best = polygon[v];
    }
    return best;
  };
  const Body& left = s.bodies[test.bodyIndex(BendingExperiment::kLeftSupport)];
  const Body& right = s.bodies[test.bodyIndex(BendingExperiment::kRightSupport)];
  const Body& nose = s.bodies[test.bodyIndex(BendingExperiment::kNose)];
  for (const Body* support : {&left, &right}) {
    EXPECT_EQ(support->control.kind, BodyControlKind::Fixed);
    EXPECT_NEAR(apex(support->polygon, true).y, 0.0, 1e-15);
    EXPECT_GT(signedArea(support->polygon), 0.0);  // CCW
    // A half-disc of the radius: its area (n / 2) r^2 sin(pi / n) of n = 14 arc sides.
    EXPECT_NEAR(signedArea(support->polygon), 7.0 * radius * radius * std::sin(std::numbers::pi / 14.0), 1e-15);
  }
  EXPECT_NEAR(apex(left.polygon, true).x, 0.01, 1e-15);
  EXPECT_NEAR(apex(right.polygon, true).x, 0.09, 1e-15);
  EXPECT_NEAR(apex(nose.polygon, false).x, 0.05, 1e-15);
  EXPECT_NEAR(apex(nose.polygon, false).y, 0.025, 1e-15);
  EXPECT_EQ(nose.control.kind, BodyControlKind::Velocity);
  EXPECT_EQ(nose.control.velocity.y, -p.loading.velocity);
  EXPECT_NEAR(supportSpan(SimulationParameters{}), 0.08, 1e-15);  // 0.8 L of the default 10 cm
}

TEST(BendingFractureEnergy, TrapezoidalWorkAndTheInverseSquareTail) {
  // A triangle to (1 mm, 2 kN) and down to (3 mm, 0): W = 0.5 * 3e-3 * 2e3 = 3 J.
  const double deflection[] = {0.5e-3, 1e-3, 2e-3, 3e-3}, load[] = {1e3, 2e3, 1e3, 0.0};
  double tail = -1.0;
  EXPECT_NEAR(fractureEnergy(deflection, load, 0.01, &tail), 300.0, 1e-12);
  EXPECT_EQ(tail, 0.0);
  // A curve that ends on the far tail P = A / delta^2: the estimate is the tail's integral
  // int_{delta_e}^inf A / delta^2 = A / delta_e.
  const double A = 2.0, end = 4e-3;
  const double tailDeflection[] = {end}, tailLoad[] = {A / (end * end)};
  fractureEnergy(tailDeflection, tailLoad, 0.5, &tail);
  EXPECT_NEAR(tail, A / end / 0.5, 1e-12);
}

// The notched beam (2 mm wide notch mouth) assembled on the rig, its particles then moved by
// hand: the crack mouth's two material points follow their particles.
struct MouthScene {
  SimulationParameters parameters = notchedBeam();
  Specimen specimen = generateSpecimen(parameters.specimen);
  System system = buildSystem(specimen, parameters);
  BendingExperiment experiment{parameters};
  MouthScene() { experiment.assemble(system, specimen); }
};

TEST(BendingCrackMouth, ClipGaugeMeasuresTheStraightDistanceOfTheMouthPoints) {
  constexpr double kMouth = 0.002;  // the notch's width, the gauge length [m]
  constexpr double kTolerance = 1e-12;  // [m], rounding of positions of order 0.1 m
  {
    MouthScene scene;
    EXPECT_EQ(scene.experiment.crackMouthOpening(scene.system), 0.0);
  }
  {
    // A rigid rotation of the whole beam by 0.1 rad about its mid-span soffit opens nothing; the
    // horizontal distance of the mouth points would shrink by w (1 - cos 0.1) = 10.0 um.
    MouthScene scene;
    System& s = scene.system;
    const double theta = 0.1;
    const Rotation rotation = Rotation::fromAngle(theta);
    for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
      s.position[i] = Vec2{0.05, 0.0} + rotation.apply(s.position[i] - Vec2{0.05, 0.0});
      s.angle[i] += theta;
    }
    EXPECT_NEAR(scene.experiment.crackMouthOpening(s), 0.0, kTolerance);
    ASSERT_GT(kMouth * (1.0 - std::cos(theta)), 1e5 * kTolerance);  // the two definitions differ
  }
  {
    // The right half moved by (dx, dy) = (30 um, 400 um), a sliding mouth (mode II) that opens a
    // little: CMOD = sqrt((w + dx)^2 + dy^2) - w = 69.0 um; the horizontal distance says 30 um.
    MouthScene scene;
    System& s = scene.system;
    const Vec2 offset{30e-6, 400e-6};
    for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
      if (s.initialPosition[i].x > 0.05) s.position[i] += offset;
    }
    const double expected = std::hypot(kMouth + offset.x, offset.y) - kMouth;
    EXPECT_NEAR(expected, 69.0e-6, 0.05e-6);
    EXPECT_NEAR(scene.experiment.crackMouthOpening(s), expected, kTolerance);
  }
  {
    // Pure opening, the right half 50 um to the right: CMOD = 50 um.
    MouthScene scene;
    System& s = scene.system;
    for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
      if (s.initialPosition[i].x > 0.05) s.position[i].x += 50e-6;
    }
    EXPECT_NEAR(scene.experiment.crackMouthOpening(s), 50e-6, kTolerance);
  }
}

TEST(BendingRun, FlexuralStrengthFractureEnergyAndCrackMouthFromTheSeries) {
  testing::TempDir work("bending", "run");
  const testing::ProcessResult r = testing::runPolycrack(
      {"run", POLYCRACK_SOURCE_DIR "/examples/bending.toml", "--out", (work.path() / "run").string(), "--no-plots",
       "--quiet", "--set", "specimen.width=0.06", "--set", "specimen.height=0.02", "--set",
       "specimen.particle_size=0.002", "--set", "specimen.notch_depth=0.004", "--set", "specimen.notch_width=0.002",
       "--set", "loading.span=0.05", "--set", "loading.velocity=1.0", "--set", "run.max_displacement=0.0003", "--set",
       "output.every=50", "--set", "output.vtk_every=0"},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(work.path() / "run" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["test"], "bending");
  const double d = 0.05, h = 0.02, a0 = 0.004, span = 0.05;
  const double peak = s["peak_load_N"], strength = s["strength_Pa"];
  EXPECT_GT(peak, 0.0);
  EXPECT_NEAR(strength, 3.0 * peak * span / (2.0 * d * (h - a0) * (h - a0)), 1e-9 * strength);
  EXPECT_EQ(s["ligament_m"], h - a0);
  const CsvTable series = readCsvTable(work.path() / "run" / "series.csv");
  for (const char* column : {"deflection_m", "cmod_m", "load_nose_N", "load_supports_N"}) {
    ASSERT_LT(series.columnIndex(column), series.columnCount()) << column;
  }
  // The fracture energy and the CMOD at the peak, recomputed from the series.
  const std::size_t deflection = series.columnIndex("deflection_m"), load = series.columnIndex("load_N");
  const std::size_t cmod = series.columnIndex("cmod_m"), travel = series.columnIndex("displacement_m");
  double work_J = 0.0, previousDeflection = 0.0, previousLoad = 0.0, largest = -1.0, cmodAtPeak = 0.0;
  for (std::size_t row = 0; row < series.rowCount(); ++row) {
    const double u = series.value(row, deflection), P = series.value(row, load);
    EXPECT_EQ(u, series.value(row, travel));
    work_J += 0.5 * (P + previousLoad) * (u - previousDeflection);
    previousDeflection = u;
    previousLoad = P;
    if (P > largest) {
      largest = P;
      cmodAtPeak = series.value(row, cmod);
    }
  }
  const double energy = s["fracture_energy_J_m2"];
  EXPECT_NEAR(energy, work_J / (d * (h - a0)), 1e-6 * energy);
  EXPECT_GT(energy, 0.0);
  EXPECT_NEAR(s["cmod_at_peak_m"].get<double>(), cmodAtPeak, 1e-12);
  // The beam bends open: the notch's mouth opens, more and more after the first breaks.
  EXPECT_GT(cmodAtPeak, 0.0);
  EXPECT_GT(series.value(series.rowCount() - 1, cmod), cmodAtPeak);
}

}  // namespace
}  // namespace polycrack

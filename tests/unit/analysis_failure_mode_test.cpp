// The failure-mode rule (analysis/failure_mode, docs/cracks.md) on constructed crack sets in a
// 0.1 m x 0.1 m specimen (a 0.1 m disc for the Brazilian test, a 0.4 m x 0.1 m beam with a 0.02 m
// notch for bending), a = 2 mm, faces 2 mm long: each pattern of the textbook gives its mode, and
// a near miss on the other side of one of the rule's thresholds gives another.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <ostream>

#include "analysis_crack_test_faces.hpp"
#include "polycrack/analysis/failure_mode.hpp"

namespace polycrack {

// gtest prints a mode by its name.
void PrintTo(FailureMode mode, std::ostream* os) { *os << failureModeName(mode); }

namespace {

constexpr double kSize = 0.002;  // a [m]

// A crack from a to b [m] with a zig-zag of +-amplitude [m] across it.
struct Line {
  Vec2 a, b;
  double amplitude = 0.0;
};

struct Case {
  std::vector<CrackFace> faces;
  std::uint32_t nextBond = 0;
  // A crack from a to b of faces about a long, with a zig-zag of +-amplitude [m] across it.
  void line(Vec2 a, Vec2 b, double amplitude = 0.0) {
    const int n = std::max(1, static_cast<int>(std::round(length(b - a) / kSize)));
    std::vector<Vec2> points = test::straightPoints(a, b, n);
    const Vec2 across = perp(normalized(b - a));
    for (int k = 1; k < n; ++k) points[static_cast<std::size_t>(k)] += (k % 2 == 0 ? amplitude : -amplitude) * across;
    test::addPolyline(&faces, points, nextBond, nextBond + 1);
    nextBond += static_cast<std::uint32_t>(n);
  }
  explicit Case(std::initializer_list<Line> lines = {}) {
    for (const Line& l : lines) line(l.a, l.b, l.amplitude);
  }
  FailureMode mode(TestKind kind, Vec2 hi = {0.1, 0.1}, double notchDepth = 0.0) const {
    CrackOptions options;
    options.particleSize = kSize;
    const CrackPattern pattern = findCracks(faces, options);
    FailureGeometry g;
    g.kind = kind;
    g.boxMin = {0.0, 0.0};
    g.boxMax = hi;
    g.particleSize = kSize;
    g.notchDepth = notchDepth;
    return classifyFailure(faces, pattern, g);
  }
};

TEST(failureMode, NamesAreTheContract) {
  EXPECT_EQ(failureModeName(FailureMode::None), "none");
  EXPECT_EQ(failureModeName(FailureMode::AxialSplitting), "axial_splitting");
  EXPECT_EQ(failureModeName(FailureMode::ShearBand), "shear_band");
  EXPECT_EQ(failureModeName(FailureMode::Cone), "cone");
  EXPECT_EQ(failureModeName(FailureMode::DiametralSplit), "diametral_split");
  EXPECT_EQ(failureModeName(FailureMode::NotchCrack), "notch_crack");
  EXPECT_EQ(failureModeName(FailureMode::TransverseCrack), "transverse_crack");
  EXPECT_EQ(failureModeName(FailureMode::Mixed), "mixed");
}

constexpr double kZig = 0.4 * kSize;  // zig-zag amplitude of the synthetic cracks [m]
constexpr Vec2 kBeam{0.4, 0.1};       // the beam's box [m]
constexpr double kNotch = 0.02;       // its notch depth [m]

TEST(failureMode, NoCracksOrOnlyMicroCracksIsNone) {
  EXPECT_EQ((Case{}.mode(TestKind::Compression)), FailureMode::None);
  // Scattered cracks of 0.02 m, below 0.25 H = 0.025 m of extent.
  const Case micro{{{0.02, 0.02}, {0.02, 0.04}}, {{0.07, 0.05}, {0.09, 0.05}}};
  EXPECT_EQ(micro.mode(TestKind::Compression), FailureMode::None);
  EXPECT_EQ(micro.mode(TestKind::Brazilian), FailureMode::None);
}

TEST(failureMode, CompressionAxialSplitting) {
  // Two tortuous splits 3 and 2 degrees off the axis, and a short crack on the side.
  const Case splits{{{0.04, 0.0}, {0.045, 0.1}, kZig}, {{0.07, 0.01}, {0.072, 0.08}, kZig}, {{0.01, 0.05}, {0.03, 0.06}}};
  EXPECT_EQ(splits.mode(TestKind::Compression), FailureMode::AxialSplitting);
  EXPECT_EQ(splits.mode(TestKind::Biaxial), FailureMode::AxialSplitting);
  // Splits over only half the height (0.05 m < 0.6 H), from the lower platen, are not an axial
  // split (nor a cone: they lie in the platen's zone).
  const Case shortSplits{{{0.045, 0.0}, {0.046, 0.05}, kZig}, {{0.055, 0.0}, {0.054, 0.05}, kZig}};
  EXPECT_EQ(shortSplits.mode(TestKind::Compression), FailureMode::Mixed);
}

TEST(failureMode, CompressionShearBand) {
  // 31 degrees off the axis, one sense.
  EXPECT_EQ((Case{{{0.02, 0.0}, {0.08, 0.1}, kZig}}.mode(TestKind::Compression)), FailureMode::ShearBand);
  // Within 20 degrees of the load: 0.1 m rise over 0.03 m is 16.7 degrees.
  EXPECT_EQ((Case{{{0.035, 0.0}, {0.065, 0.1}, kZig}}.mode(TestKind::Compression)), FailureMode::AxialSplitting);
}

TEST(failureMode, CompressionConeIsAnHourGlass) {
  // Two diagonals crossing at the centre (an X, one crack without a direction: its elongation is
  // about 0, and its face mean of +-45 degrees would read axial): the triangles under the platens
  // intact, the damage in the sectors facing the free faces.
  const Vec2 centre{0.05, 0.05};
  const Case x{{{0.0, 0.0}, centre, kZig}, {{0.1, 0.1}, centre, kZig}, {{0.0, 0.1}, centre, kZig}, {{0.1, 0.0}, centre, kZig}};
  EXPECT_EQ(x.mode(TestKind::Compression), FailureMode::Cone);
  // The same two diagonals apart (two cracks at +-45 degrees): still a cone, not a shear band.
  const Case apart{{{0.0, 0.0}, {0.1, 0.1}, kZig}, {{0.0, 0.1}, {0.1, 0.0}, kZig}};
  EXPECT_EQ(apart.mode(TestKind::Compression), FailureMode::Cone);
  // Damage on one side only is not a cone.
  const Case oneSide{{{0.0, 0.0}, {0.045, 0.045}, kZig}, {{0.0, 0.1}, {0.045, 0.055}, kZig}};
  EXPECT_EQ(oneSide.mode(TestKind::Compression), FailureMode::Mixed);
}

TEST(failureMode, BrazilianDiametralSplit) {
  EXPECT_EQ((Case{{{0.05, 0.005}, {0.051, 0.095}, kZig}}.mode(TestKind::Brazilian)), FailureMode::DiametralSplit);
  // An axial crack 0.02 m off the loaded diameter (0.2 D > 0.1 D) is not the diametral split.
  EXPECT_EQ((Case{{{0.07, 0.01}, {0.071, 0.09}, kZig}}.mode(TestKind::Brazilian)), FailureMode::Mixed);
}

TEST(failureMode, BendingNotchCrack) {
  // Beam 0.4 m x 0.1 m, notch 0.02 m deep at x = 0.2 m: a crack from the notch tip upwards.
  EXPECT_EQ((Case{{{0.2, 0.02}, {0.205, 0.08}, kZig}}.mode(TestKind::Bending, kBeam, kNotch)), FailureMode::NotchCrack);
  // The same crack 0.03 m beside the notch does not start at its tip.
  EXPECT_EQ((Case{{{0.23, 0.02}, {0.235, 0.08}, kZig}}.mode(TestKind::Bending, kBeam, kNotch)), FailureMode::Mixed);
}

TEST(failureMode, TensionTransverseCrack) {
  EXPECT_EQ((Case{{{0.0, 0.05}, {0.1, 0.055}, kZig}}.mode(TestKind::Tension)), FailureMode::TransverseCrack);
  // Across half the width only (0.05 m < 0.6 W).
  EXPECT_EQ((Case{{{0.0, 0.05}, {0.05, 0.052}, kZig}}.mode(TestKind::Tension)), FailureMode::Mixed);
}

}  // namespace
}  // namespace polycrack

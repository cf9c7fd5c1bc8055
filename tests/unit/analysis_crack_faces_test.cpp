// Crack faces (analysis/crack_faces) on a real generated specimen cut in two along y = H / 2:
// every bond whose particles' initial centroids lie on either side of the line is marked broken.
//  - the reference faces are the shared edges: their length is the bond's h (to 1e-12 relative,
//    the round-off of placing the shapes) and particle i lies to their left;
//  - the upper half moved by a rigid translation d: every face opens by d . n and slides by d . t
//    (n from i to j, t along the face) to 1e-12 |d|, and its current end points are the reference
//    ones moved by d / 2;
//  - the whole specimen moved as one rigid body (rotation by beta about a point, plus a
//    translation): no face opens or slides (to 1e-12 a), the faces turn by beta;
//  - the cut is one crack across the whole width (its end points on the two side faces, to 1e-12
//    relative) at 90 degrees to the load on average (to 20 degrees: the faces of a Voronoi path).
#include <gtest/gtest.h>

#include <cmath>

#include "polycrack/analysis/crack_faces.hpp"
#include "polycrack/analysis/cracks.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack {
namespace {

constexpr double kWidth = 0.03, kHeight = 0.04, kSize = 0.002;

class CutSpecimen : public ::testing::Test {
 protected:
  void SetUp() override {
    parameters_.specimen.width = kWidth;
    parameters_.specimen.height = kHeight;
    parameters_.specimen.particleSize = kSize;
    parameters_.specimen.seed = 7;
    system_ = buildSystem(generateSpecimen(parameters_.specimen), parameters_);
    for (std::uint32_t k = 0; k < system_.bonds.size(); ++k) {
      if (upper(system_.bonds.first[k]) != upper(system_.bonds.second[k])) {
        system_.bonds.broken[k] = 1;
        ++cutBonds_;
      }
    }
    ASSERT_GT(cutBonds_, 10u);
  }
  bool upper(std::uint32_t i) const { return system_.initialPosition[i].y > 0.5 * kHeight; }

  SimulationParameters parameters_;
  System system_;
  std::uint32_t cutBonds_ = 0;
};

TEST_F(CutSpecimen, ReferenceFacesAreTheSharedEdges) {
  const std::vector<CrackFace> faces = crackFaces(system_);
  ASSERT_EQ(faces.size(), cutBonds_);
  for (const CrackFace& f : faces) {
    EXPECT_NEAR(f.referenceLength, system_.bonds.sharedEdgeLength[f.bond], 1e-12 * kSize);
    // Particle i's centroid lies to the left of start -> end, j's to the right.
    EXPECT_GT(cross(f.referenceEnd - f.referenceStart, system_.initialPosition[f.first] - f.referenceStart), 0.0);
    EXPECT_LT(cross(f.referenceEnd - f.referenceStart, system_.initialPosition[f.second] - f.referenceStart), 0.0);
    EXPECT_TRUE(std::isnan(f.birthTime));  // no break records
  }
}

TEST_F(CutSpecimen, RigidTranslationOfOneHalfOpensEveryFaceByItsNormalPart) {
  const Vec2 d{0.3e-3, 0.7e-3};  // [m]
  for (std::uint32_t i = 0; i < system_.particleCount(); ++i) {
    if (upper(i)) system_.position[i] += d;
  }
  const std::vector<CrackFace> faces = crackFaces(system_);
  ASSERT_EQ(faces.size(), cutBonds_);
  for (const CrackFace& f : faces) {
    const Vec2 t = normalized(f.referenceEnd - f.referenceStart);
    const Vec2 n = -perp(t);
    // The jump is u_j - u_i: +d when j is the upper particle, -d when i is.
    const Vec2 jump = upper(f.second) ? d : -d;
    EXPECT_NEAR(f.opening, dot(jump, n), 1e-12 * length(d));
    EXPECT_NEAR(f.sliding, dot(jump, t), 1e-12 * length(d));
    EXPECT_NEAR(length(f.start - (f.referenceStart + 0.5 * d)), 0.0, 1e-12 * length(d));
    EXPECT_NEAR(length(f.end - (f.referenceEnd + 0.5 * d)), 0.0, 1e-12 * length(d));
  }
  // Separating the halves (d . y > 0 and the cut is roughly horizontal) opens the crack on average.
  double opening = 0.0, length = 0.0;
  for (const CrackFace& f : faces) {
    opening += f.length() * f.opening;
    length += f.length();
  }
  EXPECT_GT(opening / length, 0.0);
}

TEST_F(CutSpecimen, RigidMotionOfTheWholeSpecimenOpensNothing) {
  const double beta = 0.3;  // [rad]
  const Vec2 centre{0.01, 0.02}, shift{1e-3, -2e-3};
  const Rotation r = Rotation::fromAngle(beta);
  for (std::uint32_t i = 0; i < system_.particleCount(); ++i) {
    system_.position[i] = centre + r.apply(system_.initialPosition[i] - centre) + shift;
    system_.angle[i] = beta;
  }
  for (const CrackFace& f : crackFaces(system_)) {
    EXPECT_NEAR(f.opening, 0.0, 1e-12 * kSize);
    EXPECT_NEAR(f.sliding, 0.0, 1e-12 * kSize);
    const Vec2 expectedStart = centre + r.apply(f.referenceStart - centre) + shift;
    EXPECT_NEAR(length(f.start - expectedStart), 0.0, 1e-12 * kSize);
    EXPECT_NEAR(f.length(), f.referenceLength, 1e-12 * kSize);
  }
}

TEST_F(CutSpecimen, TheCutIsOneCrackAcrossTheWidth) {
  const std::vector<CrackFace> faces = crackFaces(system_);
  CrackOptions options;
  options.particleSize = kSize;
  const CrackPattern pattern = findCracks(faces, options);
  ASSERT_EQ(pattern.cracks.size(), 1u);
  const Crack& crack = pattern.cracks[0];
  EXPECT_EQ(crack.faces.size(), faces.size());
  EXPECT_NEAR(crack.spanAcrossLoad, kWidth, 1e-12 * kWidth);
  EXPECT_NEAR(crack.boxMin.x, 0.0, 1e-12 * kWidth);
  EXPECT_NEAR(crack.boxMax.x, kWidth, 1e-12 * kWidth);
  EXPECT_GE(crack.tortuosity, 1.0);
  EXPECT_NEAR(std::abs(crack.trendDeg), 90.0, 20.0);
  EXPECT_GT(crack.elongation, 0.9);
  // The length is the sum of the bonds' shared edges (the faces have not moved).
  double h = 0.0;
  for (const CrackFace& f : faces) h += system_.bonds.sharedEdgeLength[f.bond];
  EXPECT_NEAR(crack.length, h, 1e-12 * h);
}

TEST_F(CutSpecimen, BreakRecordsGiveTheBirth) {
  // Two of the cut bonds get break records; the crack is born with the earlier one.
  std::vector<std::uint32_t> cut;
  for (std::uint32_t k = 0; k < system_.bonds.size(); ++k) {
    if (system_.bonds.broken[k]) cut.push_back(k);
  }
  system_.breaks.push_back({cut[3], 10, 1e-3, {}, 0.0, 0.0, 500.0});
  system_.breaks.push_back({cut[1], 12, 1.2e-3, {}, 0.0, 0.0, 800.0});
  const std::vector<CrackFace> faces = crackFaces(system_);
  CrackOptions options;
  options.particleSize = kSize;
  options.peakLoad = 1000.0;
  const CrackPattern pattern = findCracks(faces, options);
  ASSERT_EQ(pattern.cracks.size(), 1u);
  EXPECT_EQ(pattern.cracks[0].birthTime, 1e-3);
  EXPECT_EQ(pattern.cracks[0].birthLoadFraction, 0.5);
  EXPECT_EQ(pattern.cracks[0].largestFirstTime, 1e-3);
  EXPECT_EQ(faces[3].birthStep, 10);
  EXPECT_EQ(faces[1].birthLoad, 800.0);
}

}  // namespace
}  // namespace polycrack

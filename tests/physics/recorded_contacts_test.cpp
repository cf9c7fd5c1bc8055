// The narrow phase's overlaps along a recorded trajectory: a compression test of a bonded
// specimen (its neighbours share collinear edges at the start, are pressed, slide and turn, and
// bonds break), stopped every output row; at every stop each active contact's area, normal and
// force point are recomputed by the clip (geometry/convex_intersection) from the world polygons
// and must agree to the rounding (u X / depth for the area of a sliver of that depth, as
// tests/unit/crossing_chain_test.cpp derives); nearly every overlap comes from the remembered
// crossing edges (geometry/crossing_chain), and no overlap the clip finds is missed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/geometry/convex_intersection.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/figures.hpp"
#include "support/small_run.hpp"

namespace polycrack {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2.0;

TEST(RecordedContacts, EveryOverlapOfACompressionTestIsTheClips) {
  SimulationParameters p = testing::smallCompressionParameters();
  p.specimen.particleSize = 0.0025;  // 4 cm square of about 256 particles
  p.output.every = 100;
  LabTest test(p, generateSpecimen(p.specimen));
  std::size_t checked = 0, remembered = 0, computed = 0, missed = 0, roundingSlivers = 0;
  double worstArea = 0.0, worstPoint = 0.0;
  int rows = 0, rowsSinceFirstBreak = 0;
  std::size_t broken = 0;
  while (rows < 2000 && rowsSinceFirstBreak < 30 && test.advance()) {
    ++rows;
    const System& s = test.system();
    remembered += s.workspace().narrowPhaseStatistics.rememberedCrossings;
    computed += s.workspace().narrowPhaseStatistics.clipped;
    for (std::size_t k = 0; k < s.workspace().candidates.size(); ++k) {
      const std::uint32_t i = s.workspace().candidates.first[k], j = s.workspace().candidates.second[k];
      ContactGeometry clip;
      const bool hit = intersectConvex(s.worldPolygon[i], s.worldPolygon[j], &clip);
      const ContactSlot& slot = s.workspace().contacts.particlePairs[k];
      if (!slot.active) {
        // Missed only within the rounding: a clip area below the roundoff of a sliver's area.
        const double x = std::max(std::abs(s.position[i].x), std::abs(s.position[i].y)) + 0.05;
        if (hit && clip.area > 64.0 * kUnitRoundoff * x * p.specimen.particleSize) ++missed;
        continue;
      }
      ASSERT_TRUE(hit) << "row " << rows << " pair " << i << " " << j;
      ++checked;
      // X: the coordinates' scale; the sliver's depth ~ area / contact line length.
      const double x = std::max({std::abs(clip.point.x), std::abs(clip.point.y), 1e-3});
      const double depth = clip.area / std::max(clip.lineLength, 1e-12);
      const double areaTolerance = 1e-12 * clip.area + 64.0 * kUnitRoundoff * x * clip.lineLength;
      EXPECT_NEAR(slot.area, clip.area, areaTolerance) << "row " << rows << " pair " << i << " " << j;
      // A sliver of rounding depth (the collinear shared edges of the unloaded specimen, area
      // below 64 u X a) has its points anywhere on its line and a force of that size: area only.
      if (clip.area <= 64.0 * kUnitRoundoff * x * p.specimen.particleSize) {
        ++roundingSlivers;
        continue;
      }
      // Crossing points: u X over the sine of the crossing angle, ~ depth / line length for a
      // sliver along a shared edge.
      const double pointTolerance = 64.0 * kUnitRoundoff * x * (1.0 + clip.lineLength / depth);
      EXPECT_LE(length(slot.point - clip.point), pointTolerance)
          << "row " << rows << " pair " << i << " " << j << ": area " << clip.area << " (" << slot.area << "), line "
          << clip.lineLength << ", depth " << depth;
      EXPECT_LE(length(slot.normal - clip.normal), 1e-14 + 4.0 * pointTolerance / clip.lineLength)
          << "row " << rows << " pair " << i << " " << j;
      worstArea = std::max(worstArea, std::abs(slot.area - clip.area) / clip.area);
      worstPoint = std::max(worstPoint, length(slot.point - clip.point) / p.specimen.particleSize);
    }
    broken = static_cast<std::size_t>(std::count(s.bonds.broken.begin(), s.bonds.broken.end(), 1));
    if (broken > 0) ++rowsSinceFirstBreak;
  }
  EXPECT_GT(checked, 20000u);
  EXPECT_GT(broken, 0u) << "the trajectory must reach the breaking of bonds";
  EXPECT_EQ(missed, 0u);
  const double share = static_cast<double>(remembered) / static_cast<double>(computed);
  EXPECT_GT(share, 0.9);
  test::recordFigure("contacts_checked", static_cast<double>(checked));
  test::recordFigure("remembered_share", share);
  test::recordFigure("worst_relative_area_difference", worstArea);
  test::recordFigure("worst_point_difference_over_a", worstPoint);
  test::recordFigure("broken_bonds", static_cast<double>(broken));
  test::recordFigure("rounding_slivers", static_cast<double>(roundingSlivers));
}

}  // namespace
}  // namespace polycrack

// The Felicity ratio of each reloading (experiments/loading_path.hpp, docs/emission.md) from a
// constructed series and constructed events: the previous maximum load is the largest load up to
// the turn (not the turn's load), the onset the first event on the reloading branch (events of the
// loading before and of the unloading do not count), FR = its load / the previous maximum; NaN
// without an event on the branch.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/experiments/loading_path.hpp"

namespace polycrack {
namespace {

// One row per millisecond: (time, travel, load, segment).
struct Row {
  double travel, load, segment;
};

Series seriesOf(const std::vector<Row>& rows) {
  Series s({{channel::kTime, "time [s]"},
            {channel::kDisplacement, "travel [m]"},
            {channel::kLoad, "load [N]"},
            {channel::kPathSegment, "segment"}});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double row[] = {1e-3 * static_cast<double>(r), rows[r].travel, rows[r].load, rows[r].segment};
    s.append(row);
  }
  return s;
}

EmissionEvent eventAt(double time, double load) {
  EmissionEvent e;
  e.time = e.lastTime = time;
  e.load = load;
  e.breaks = 1;
  return e;
}

// Path [2, 0, 3, 0] mm: up to 2 mm (rows 0-4, loads to 100 N), down to 0 (rows 5-8), up to 3 mm
// past a peak of 150 N at 2.5 mm that falls to 120 N at the turn (rows 9-15), down (rows 16-19),
// and the loading after the path (rows 20-27).
std::vector<Row> twoCycles() {
  std::vector<Row> rows;
  for (int k = 0; k <= 4; ++k) rows.push_back({0.5e-3 * k, 25.0 * k, 0});                 // rows 0-4
  for (int k = 1; k <= 4; ++k) rows.push_back({2e-3 - 0.5e-3 * k, 100.0 - 25.0 * k, 1});  // rows 5-8
  for (double f : {25.0, 50.0, 75.0, 100.0, 150.0, 130.0, 120.0})
    rows.push_back({f * 1e-5, f, 2});                                                      // rows 9-15
  for (int k = 1; k <= 4; ++k) rows.push_back({3e-3 - 0.75e-3 * k, 120.0 - 30.0 * k, 3});  // rows 16-19
  for (int k = 1; k <= 8; ++k) rows.push_back({0.5e-3 * k, 15.0 * k, 4});                  // rows 20-27
  return rows;
}

TEST(FelicityRatio, OnsetOnEachReloadingOverTheLargestLoadBefore) {
  const std::vector<double> path = {2e-3, 0.0, 3e-3, 0.0};
  const Series s = seriesOf(twoCycles());
  // Events: on the first loading (row 3), on the first unloading (row 6: not a reloading), on the
  // first reloading at row 12 (t = 12 ms) with 105 N, and at 13 ms; on the second unloading
  // (17 ms), on the last loading at 24 ms with 60 N.
  const std::vector<EmissionEvent> events = {eventAt(3e-3, 75.0),   eventAt(6e-3, 50.0),
                                             eventAt(12e-3, 105.0), eventAt(13e-3, 150.0),
                                             eventAt(17e-3, 90.0),  eventAt(24e-3, 60.0)};
  const std::vector<PathCycle> cycles = pathCycles(s, path, events);
  ASSERT_EQ(cycles.size(), 2u);
  EXPECT_EQ(cycles[0].segment, 1u);
  EXPECT_EQ(cycles[0].previousMaxLoad, 100.0);
  EXPECT_EQ(cycles[0].emissionOnsetLoad, 105.0);
  EXPECT_DOUBLE_EQ(cycles[0].felicityRatio, 1.05);  // the Kaiser effect holds
  EXPECT_EQ(cycles[1].segment, 3u);
  EXPECT_EQ(cycles[1].peakLoad, 120.0) << "the turn's load";
  EXPECT_EQ(cycles[1].previousMaxLoad, 150.0) << "the largest load before the turn, not the turn's";
  EXPECT_EQ(cycles[1].emissionOnsetLoad, 60.0);
  EXPECT_DOUBLE_EQ(cycles[1].felicityRatio, 0.4);  // emission resumes far below the previous maximum
}

TEST(FelicityRatio, BranchLimitsAndNoEvents) {
  const std::vector<double> path = {2e-3, 0.0, 3e-3, 0.0};
  const Series s = seriesOf(twoCycles());
  // An event at the last unloading row's time (8 ms) lies before the branch (t_a, t_b]; one at
  // the first reloading's last row (15 ms) on it. Nothing on the last loading.
  const std::vector<EmissionEvent> events = {eventAt(8e-3, 1.0), eventAt(15e-3, 120.0), eventAt(16e-3, 90.0)};
  const std::vector<PathCycle> cycles = pathCycles(s, path, events);
  ASSERT_EQ(cycles.size(), 2u);
  EXPECT_DOUBLE_EQ(cycles[0].felicityRatio, 1.2);
  EXPECT_TRUE(std::isnan(cycles[1].felicityRatio));
  EXPECT_TRUE(std::isnan(cycles[1].emissionOnsetLoad));
  for (const PathCycle& c : pathCycles(s, path)) EXPECT_TRUE(std::isnan(c.felicityRatio)) << "without events";
}

}  // namespace
}  // namespace polycrack

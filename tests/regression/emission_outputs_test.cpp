// The acoustic-emission outputs of every test kind (docs/emission.md), on small specimens loaded
// fast until bonds break: events.csv with its columns and one row per event, the events' breaks
// adding up to the breaks, the series channels ae_events and b_value, the summary keys, and the
// events as points in the VTK frame; a test restored from a state saved after breaks goes on with
// the same events.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "polycrack/config/config.hpp"
#include "polycrack/core/binary_stream.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/reports/emission_report.hpp"
#include "polycrack/reports/run_directory.hpp"
#include "polycrack/reports/run_visuals.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/vtp_read.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

struct KindCase {
  const char* example;
  std::vector<std::string> overrides;  // a small specimen
};

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

class EmissionOutputs : public ::testing::TestWithParam<KindCase> {};

TEST_P(EmissionOutputs, EventsAddUpToTheBreaksInEveryOutput) {
  const KindCase& kind = GetParam();
  testing::TempDir work("emission_outputs", kind.example);
  std::vector<std::string> overrides = kind.overrides;
  overrides.push_back("output.every=50");
  overrides.push_back("loading.velocity=1.0");
  const SimulationParameters p =
      loadConfig(fs::path(POLYCRACK_SOURCE_DIR) / "examples" / (std::string(kind.example) + ".toml"), overrides);
  const Specimen specimen = generateSpecimen(p.specimen);
  LabTest test(p, specimen);
  for (int row = 0; row < 1500 && test.system().breaks.size() < 40; ++row) {
    if (!test.advance()) break;
  }
  const System& s = test.system();
  ASSERT_GT(s.breaks.size(), 0u) << "the run must break bonds";
  const std::vector<EmissionEvent>& events = test.emission().events();
  ASSERT_GT(events.size(), 0u);

  // The series: ae_events (the events so far) and b_value after the test's own channels.
  const Series& series = test.series();
  ASSERT_GE(series.channelCount(), 2u);
  EXPECT_EQ(series.channels()[series.channelCount() - 2].name, "ae_events");
  EXPECT_EQ(series.channels()[series.channelCount() - 1].name, "b_value");
  EXPECT_EQ(series.last("ae_events"), static_cast<double>(events.size()));
  for (std::size_t r = 1; r < series.rowCount(); ++r) {
    EXPECT_GE(series.at(r, "ae_events"), series.at(r - 1, "ae_events")) << "cumulative";
  }

  // events.csv: the columns, one row per event, the breaks adding up, the load of the first break.
  const fs::path dir = work.path();
  writeEvents(dir / "events.csv", test.emission());
  std::ifstream in(dir / "events.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "id,time_s,x_m,y_m,breaks,energy_J,moment_Nm,magnitude,source_type,load_N");
  std::size_t rows = 0, breaks = 0;
  const std::set<std::string> types{"tensile", "mixed", "shear"};
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = splitLine(line);
    ASSERT_EQ(cells.size(), 10u) << line;
    EXPECT_EQ(std::stod(cells[0]), static_cast<double>(rows));
    breaks += static_cast<std::size_t>(std::stod(cells[4]));
    EXPECT_GT(std::stod(cells[5]), 0.0) << "a break releases stored energy: " << line;
    const double moment = std::stod(cells[6]), magnitude = std::stod(cells[7]);
    EXPECT_GT(moment, 0.0) << line;
    EXPECT_NEAR(magnitude, 2.0 / 3.0 * std::log10(moment) - 6.0, 1e-12) << line;
    EXPECT_TRUE(types.count(cells[8])) << cells[8];
    ++rows;
  }
  EXPECT_EQ(rows, events.size());
  EXPECT_EQ(breaks, s.breaks.size()) << "every break belongs to one event";
  // An event's time and load are those of its first break.
  const std::vector<std::uint32_t>& eventOf = test.emission().eventOfBreak();
  std::vector<bool> seen(events.size(), false);
  for (std::size_t b = 0; b < s.breaks.size(); ++b) {
    if (seen[eventOf[b]]) continue;
    seen[eventOf[b]] = true;
    EXPECT_EQ(events[eventOf[b]].time, s.breaks[b].time);
    EXPECT_EQ(events[eventOf[b]].load, s.breaks[b].load);
  }

  // The summary's keys.
  const nlohmann::json summary = makeSummary(test, RunFigures{}, nlohmann::json::object(), specimen.subParticleCount);
  EXPECT_EQ(summary["ae_events"].get<std::size_t>(), events.size());
  ASSERT_TRUE(summary.contains("b_value_at_peak"));
  const double bAtPeak = test.atPeak("b_value");
  if (std::isfinite(bAtPeak)) {
    EXPECT_EQ(summary["b_value_at_peak"].get<double>(), bAtPeak);
  } else {
    EXPECT_TRUE(summary["b_value_at_peak"].is_null());
  }

  // The VTK frame carries the events as vertices at their locations.
  fs::create_directories(dir / "vtk");
  fs::create_directories(dir / "pictures");
  RunVisuals visuals(dir, specimen, p);
  visuals.writeFrame(s, test.emission(), s.time, "final");
  const std::string vtp = testing::readTextFile(dir / "vtk" / "events_final.vtp");
  ASSERT_FALSE(vtp.empty());
  EXPECT_EQ(testing::vtpAttribute(vtp, "NumberOfVerts"), events.size());
  const std::vector<double> points = testing::vtpDataArray<double>(vtp, "Points");
  const std::vector<double> count = testing::vtpDataArray<double>(vtp, "breaks");
  ASSERT_EQ(points.size(), 3 * events.size());
  ASSERT_EQ(count.size(), events.size());
  for (std::size_t e = 0; e < events.size(); ++e) {
    EXPECT_EQ(points[3 * e], events[e].location().x);
    EXPECT_EQ(points[3 * e + 1], events[e].location().y);
    EXPECT_EQ(count[e], static_cast<double>(events[e].breaks));
  }
  EXPECT_NE(testing::readTextFile(dir / "vtk" / "run.pvd").find("events_final.vtp"), std::string::npos);
}

// The catalogue is not saved: loadState clusters the saved breaks afresh. A test saved after its
// first events and loaded into a fresh one (a resume) goes on to the same events.csv and the same
// ae_events and b_value rows, bit for bit.
TEST(EmissionResume, RestoredTestGoesOnWithTheSameEvents) {
  const SimulationParameters p = loadConfig(fs::path(POLYCRACK_SOURCE_DIR) / "examples" / "quick.toml",
                                            {"output.every=50", "loading.velocity=1.0", "emission.b_window=10"});
  const Specimen specimen = generateSpecimen(p.specimen);
  LabTest original(p, specimen);
  for (int row = 0; row < 3000 && original.emission().events().size() < 12; ++row) {
    if (!original.advance()) break;
  }
  ASSERT_GE(original.emission().events().size(), 12u) << "the state must hold events";
  ASSERT_EQ(original.endReason(), EndReason::Running) << "the run must go on after the save";
  std::string bytes;
  BinaryWriter out(&bytes);
  original.saveState(out);
  LabTest restored(p, specimen);
  BinaryReader in(bytes);
  restored.loadState(in);
  EXPECT_EQ(eventsCsvText(restored.emission()), eventsCsvText(original.emission()));
  for (int row = 0; row < 60; ++row) {
    const bool goesOn = original.advance();
    ASSERT_EQ(restored.advance(), goesOn);
    if (!goesOn) break;
  }
  EXPECT_EQ(eventsCsvText(restored.emission()), eventsCsvText(original.emission()));
  const Series& a = original.series();
  const Series& b = restored.series();
  ASSERT_EQ(a.rowCount(), b.rowCount());
  bool anyB = false;
  for (std::size_t r = 0; r < a.rowCount(); ++r) {
    EXPECT_EQ(a.at(r, "ae_events"), b.at(r, "ae_events")) << r;
    const double ba = a.at(r, "b_value"), bb = b.at(r, "b_value");
    EXPECT_TRUE(ba == bb || (std::isnan(ba) && std::isnan(bb))) << r;
    anyB = anyB || std::isfinite(ba);
  }
  EXPECT_TRUE(anyB) << "the rows must reach a b-value";
}

INSTANTIATE_TEST_SUITE_P(
    kind, EmissionOutputs,
    ::testing::Values(KindCase{"quick", {"specimen.width=0.04", "specimen.height=0.04"}},
                      KindCase{"brazilian", {"specimen.diameter=0.04", "specimen.particle_size=0.004"}},
                      KindCase{"tension", {"specimen.width=0.02", "specimen.height=0.04", "specimen.particle_size=0.0025"}},
                      KindCase{"biaxial", {"specimen.width=0.04", "specimen.height=0.04"}},
                      KindCase{"bending",
                               {"specimen.width=0.06", "specimen.height=0.02", "specimen.particle_size=0.0025",
                                "specimen.notch_depth=0.005", "loading.span=0.05"}}),
    [](const ::testing::TestParamInfo<KindCase>& info) { return std::string(info.param.example); });

}  // namespace
}  // namespace polycrack

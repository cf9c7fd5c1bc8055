// scripts/plot_run.py: the three plots from a synthetic series.csv / breaks.csv, and a one-line
// error for missing input (skipped when /usr/bin/python3 lacks matplotlib). The crack pictures
// (issue 19) from a synthetic crack_faces.csv: crack_opening.png, crack_rose.png and
// crack_length_load.png drawn; a run without faces (header only) or without crack_faces.csv skips
// them with a note and status 0. The rose's angles and the length curve against closed forms
// (the script's functions imported): a face along y is at 0 degrees, one turned 30 degrees
// counter-clockwise at +30 (either direction), one along x at 90; faces at 1 and 179 degrees
// have the axial mean 0 with coherence cos 1 deg; the length broken by each row is the sum of
// the reference lengths born at or before it (a face without a birth time never counts). The
// acoustic-emission pictures of a synthetic catalogue against those of a blank one: the events'
// points on the map, the b-value's curve, the magnitude-frequency markers and Aki's line are drawn
// (counted as pixels of their colours), and none of them without events.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "polycrack/formats/csv_writer.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

// prefix of this file's temporary directories
class TempDir : public testing::TempDir {
 public:
  explicit TempDir(const std::string& name) : testing::TempDir("io_plot", name) {}
};

bool pythonHasMatplotlib() {
  static const bool available = testing::pythonHas("matplotlib, numpy");
  return available;
}

using testing::readText;

// Runs the script on `runDir`; returns its exit status, stderr in `errors`.
int plotRun(const fs::path& runDir, std::string* errors) {
  const fs::path script = fs::path(POLYCRACK_SOURCE_DIR) / "scripts" / "plot_run.py";
  const testing::ProcessResult r = testing::runExecutable({"/usr/bin/python3", script.string(), runDir.string()}, runDir);
  *errors = r.err;
  return r.status;
}

// A compression test in miniature: linear rise to a 40 MPa peak at 2.2 per mille, then softening;
// strain ratio 0.18 up to 80 % of the peak, then rising.
void writeSyntheticRun(const fs::path& dir, bool withRve) {
  std::vector<std::string> columns{"time_s", "displacement_m", "load_N", "stress_Pa", "strain_long", "strain_lat",
                                   "strain_ratio", "broken_bars", "kinetic_energy_J", "contacts"};
  if (withRve) columns.push_back("strain_ratio_rve");
  CsvTable series(columns);
  CsvTable breaks({"time_s", "x_m", "y_m", "angle_rad", "load_N"});
  const double area = 0.1 * 0.1, peakStrain = 2.2e-3, peakStress = 40e6;
  int broken = 0;
  for (int i = 0; i <= 120; ++i) {
    const double strain = 3.3e-3 * i / 120.0, time = strain * 0.1 / 0.1;
    const double x = strain / peakStrain;
    const double stress = peakStress * (x <= 1.0 ? x * (2.0 - x) : std::max(0.2, 1.0 - 2.0 * (x - 1.0)));
    const double level = stress / peakStress;
    const double ratio = x <= 1.0 && level < 0.8 ? 0.18 : 0.18 + 0.8 * (level < 0.8 ? 1.0 : (level - 0.8) / 0.2);
    const int newBreaks = x < 0.5 ? 0 : static_cast<int>(20 * x);
    for (int b = 0; b < newBreaks; ++b) breaks.addRow({time, 0.05 + 0.001 * b, 0.05, 0.3 * b, -stress * area});
    broken += newBreaks;
    std::vector<double> row{time, strain * 0.1, -stress * area, -stress, -strain, ratio * strain, ratio, double(broken),
                            1e-3 * x, 9000.0 + i};
    if (withRve) row.push_back(ratio * 0.95);
    series.addRow(row);
  }
  series.writeAtomically(dir / "series.csv");
  breaks.writeAtomically(dir / "breaks.csv");
}

void expectPng(const fs::path& file) {
  ASSERT_TRUE(fs::exists(file)) << file;
  EXPECT_EQ(readText(file).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file;
  EXPECT_GT(fs::file_size(file), 10000u) << file;
}

TEST(ioPlot, WritesTheThreePlots) {
  if (!pythonHasMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  for (bool withRve : {false, true}) {
    const TempDir scratch(withRve ? "rve" : "plain");
  const fs::path& dir = scratch.path();
    writeSyntheticRun(dir, withRve);
    std::string errors;
    ASSERT_EQ(plotRun(dir, &errors), 0) << errors;
    for (const char* name : {"stress_strain.png", "strain_ratio.png", "damage.png"}) expectPng(dir / "pictures" / name);
    for (const auto& entry : fs::directory_iterator(dir / "pictures")) {
      EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
    }
  }
}

// crack_faces.csv of a synthetic run: `count` faces of 4 mm on a band at 30 degrees to the load,
// born evenly over [1, 3] ms, openings 0-40 um.
void writeSyntheticFaces(const fs::path& dir, int count) {
  CsvTable faces({"bond", "crack", "first", "second", "x0_m", "y0_m", "x1_m", "y1_m", "length_m", "opening_m",
                  "sliding_m", "birth_time_s", "birth_load_N", "reference_length_m"});
  const double angle = 30.0 * M_PI / 180.0, length = 0.004;
  for (int k = 0; k < count; ++k) {
    const double x0 = 0.02 + 0.06 * k / count, y0 = 0.01 + 0.08 * k / count;
    faces.addRow({double(k), double(k % 2), double(k), double(k + 1), x0, y0, x0 - length * std::sin(angle),
                  y0 + length * std::cos(angle), length, 40e-6 * k / count, 1e-6, 1e-3 + 2e-3 * k / count, -1e5,
                  length});
  }
  faces.writeAtomically(dir / "crack_faces.csv");
}

// With 40 faces the three crack pictures; with none (header only) or without crack_faces.csv a
// note and none of them, the other plots drawn, status 0.
TEST(ioPlot, CrackPicturesOrANoteWithoutFaces) {
  if (!pythonHasMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  struct Case {
    const char* name;
    int faces;  // -1: no crack_faces.csv
    const char* note;
  };
  for (const Case& c : {Case{"cracks", 40, nullptr}, Case{"no_faces", 0, "plot_run.py: note: no crack faces"},
                        Case{"no_faces_file", -1, "crack_faces.csv missing"}}) {
    const TempDir scratch(c.name);
    const fs::path& dir = scratch.path();
    writeSyntheticRun(dir, false);
    if (c.faces >= 0) writeSyntheticFaces(dir, c.faces);
    std::string errors;
    ASSERT_EQ(plotRun(dir, &errors), 0) << c.name << ": " << errors;
    expectPng(dir / "pictures" / "damage.png");
    if (c.note) {
      EXPECT_NE(errors.find(c.note), std::string::npos) << c.name << ": " << errors;
    } else {
      EXPECT_EQ(errors.find("note"), std::string::npos) << errors;
    }
    for (const char* name : {"crack_opening.png", "crack_rose.png", "crack_length_load.png"}) {
      if (c.note) {
        EXPECT_FALSE(fs::exists(dir / "pictures" / name)) << c.name << ": " << name;
      } else {
        expectPng(dir / "pictures" / name);
      }
    }
  }
}

TEST(ioPlot, RoseAnglesAndCrackLengthAgainstClosedForms) {
  if (!pythonHasMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  const TempDir scratch("closed_forms");
  const fs::path script = fs::path(POLYCRACK_SOURCE_DIR) / "scripts" / "plot_run.py";
  std::ofstream(scratch.path() / "check.py") <<
      "import importlib.util, math, sys\n"
      "import numpy as np\n"
      "spec = importlib.util.spec_from_file_location('plot_run', sys.argv[1])\n"
      "plot_run = importlib.util.module_from_spec(spec); spec.loader.exec_module(plot_run)\n"
      "s, c = math.sin(math.radians(30)), math.cos(math.radians(30))\n"
      "faces = {'x0_m': np.zeros(5), 'y0_m': np.zeros(5),\n"
      "         'x1_m': np.array([0.0, -s, s, 1.0, -1.0]), 'y1_m': np.array([1.0, c, -c, 0.0, 0.0])}\n"
      "print(*(f'{a:.12f}' for a in plot_run.face_angles_deg(faces)))\n"
      "mean, coherence = plot_run.axial_mean_deg(np.array([1.0, 179.0]), np.array([2.0, 2.0]))\n"
      "print(f'{mean:.12f} {coherence:.12f}')\n"
      "born = {'birth_time_s': np.array([2.0, 1.0, np.nan, 3.0]), 'length_m': np.ones(4),\n"
      "        'reference_length_m': np.array([0.5, 0.25, 8.0, 2.0])}\n"
      "print(*plot_run.crack_length_by_row(born, np.array([0.0, 1.0, 1.5, 2.0, 2.5, 3.0, 9.0])))\n";
  const testing::ProcessResult r = testing::runExecutable(
      {"/usr/bin/python3", (scratch.path() / "check.py").string(), script.string()}, scratch.path());
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream out(r.out);
  const double angles[] = {0.0, 30.0, 30.0, 90.0, 90.0};
  for (double expected : angles) {
    double angle = NAN;
    ASSERT_TRUE(out >> angle) << r.out;
    EXPECT_NEAR(angle, expected, 1e-9) << r.out;
  }
  double mean = NAN, coherence = NAN;
  ASSERT_TRUE(out >> mean >> coherence) << r.out;
  EXPECT_NEAR(mean, 0.0, 1e-9);
  EXPECT_NEAR(coherence, std::cos(M_PI / 90.0), 1e-9) << "doubled angles 2 and 358 degrees";
  const double lengths[] = {0.0, 0.25, 0.25, 0.75, 0.75, 2.75, 2.75};
  for (double expected : lengths) {
    double length = NAN;
    ASSERT_TRUE(out >> length) << r.out;
    EXPECT_EQ(length, expected) << r.out;
  }
}

TEST(ioPlot, MissingInputIsAOneLineError) {
  if (!pythonHasMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  const TempDir scratch("missing");
  const fs::path& dir = scratch.path();
  std::string errors;
  EXPECT_EQ(plotRun(dir, &errors), 2);
  EXPECT_EQ(errors, "plot_run.py: " + (dir / "series.csv").string() + ": missing\n");
  std::ofstream(dir / "series.csv") << "time_s,load_N\n0,1\n";
  EXPECT_EQ(plotRun(dir, &errors), 2);
  EXPECT_NE(errors.find("missing column(s) displacement_m"), std::string::npos) << errors;
  EXPECT_FALSE(fs::exists(dir / "pictures"));
}

// The acoustic-emission channels and events.csv of a synthetic run (docs/emission.md): `count`
// events with Gutenberg-Richter magnitudes of b = 1 above -5.5 (quantiles M = -5.5 - log10(u),
// u = (k + 1/2) / count), spread in time over the series and along a band at 30 degrees, the
// source types in turn; ae_events counts them by row, b_value is 1 from the middle of the series
// on. With count 0: events.csv of the header alone and b_value NaN throughout (a blank catalogue).
void writeSyntheticEmission(const fs::path& dir, int count) {
  const CsvTable series = readCsvTable(dir / "series.csv");
  std::vector<std::string> columns = series.columns();
  columns.push_back("ae_events");
  columns.push_back("b_value");
  CsvTable withEmission(columns);
  const std::size_t rows = series.rowCount();
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> row;
    for (std::size_t c = 0; c < series.columnCount(); ++c) row.push_back(series.value(r, c));
    row.push_back(
        std::floor(static_cast<double>(count) * static_cast<double>(r) / static_cast<double>(rows - 1)));
    row.push_back(count > 0 && 2 * r >= rows ? 1.0 : NAN);
    withEmission.addRow(row);
  }
  withEmission.writeAtomically(dir / "series.csv");
  const double endTime = series.value(rows - 1, series.columnIndex("time_s"));
  std::ofstream events(dir / "events.csv");
  events << "id,time_s,x_m,y_m,breaks,energy_J,moment_Nm,magnitude,source_type,load_N\n";
  const char* const types[] = {"tensile", "mixed", "shear"};
  for (int k = 0; k < count; ++k) {
    const double u = (k + 0.5) / count, magnitude = -5.5 - std::log10(u), along = 0.08 * k / count;
    events << k << "," << endTime * (k + 1) / (count + 1) << "," << 0.01 + along * std::sin(M_PI / 6) << ","
           << 0.01 + along * std::cos(M_PI / 6) << ",1,1e-4," << std::pow(10.0, 1.5 * (magnitude + 6.0))
           << "," << magnitude << "," << types[k % 3] << ",-1e5\n";
  }
}

// Pixels of `png` within 0.02 (of 1) of the colour `hex` in every channel ("sat" for the
// saturated ones in the left three quarters of the picture, where a map's axes are and its colour
// bar is not: max - min of R, G, B above 0.3, what no grey or white pixel is).
long colourPixels(const fs::path& png, const std::string& hex) {
  const char* code =
      "import sys, numpy as n, matplotlib.image as m\n"
      "a = m.imread(sys.argv[1])[..., :3]\n"
      "if sys.argv[2] == 'sat':\n"
      "    a = a[:, : 3 * a.shape[1] // 4]\n"
      "    print(int((a.max(axis=2) - a.min(axis=2) > 0.3).sum()))\n"
      "else:\n"
      "    c = n.array([int(sys.argv[2][i:i + 2], 16) / 255.0 for i in (0, 2, 4)])\n"
      "    print(int((n.abs(a - c).max(axis=2) < 0.02).sum()))\n";
  const testing::ProcessResult r =
      testing::runExecutable({"/usr/bin/python3", "-c", code, png.string(), hex}, png.parent_path());
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? std::stol(r.out) : -1;
}

TEST(ioPlot, EmissionPicturesDrawTheirData) {
  // The three AE pictures of a catalogue of 300 events against those of a blank one (no events,
  // no b-value), from the same series: each must show what only the data can put there.
  if (!pythonHasMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib";
  const TempDir full("emission"), blank("emission_blank");
  for (const auto& [dir, count] : {std::pair{full.path(), 300}, std::pair{blank.path(), 0}}) {
    writeSyntheticRun(dir, false);
    writeSyntheticEmission(dir, count);
    std::string errors;
    ASSERT_EQ(plotRun(dir, &errors), 0) << errors;
    for (const char* name : {"ae_events_map.png", "ae_load.png", "magnitude_frequency.png"}) {
      expectPng(dir / "pictures" / name);
    }
  }
  const auto pixels = [](const fs::path& dir, const char* picture, const char* colour) {
    return colourPixels(dir / "pictures" / picture, colour);
  };
  // The events' points over the map (coloured by time).
  EXPECT_GT(pixels(full.path(), "ae_events_map.png", "sat"), 1000) << "the events' points";
  EXPECT_EQ(pixels(blank.path(), "ae_events_map.png", "sat"), 0);
  // The b-value's curve (tab:green, no legend entry) only where there is a b-value.
  const long bFull = pixels(full.path(), "ae_load.png", "2ca02c");
  EXPECT_GT(bFull, 300) << "b-value curve";
  EXPECT_EQ(pixels(blank.path(), "ae_load.png", "2ca02c"), 0);
  // The Gutenberg-Richter markers (tab:blue) and Aki's line (tab:red) of the distribution.
  const long markers = pixels(full.path(), "magnitude_frequency.png", "1f77b4");
  const long line = pixels(full.path(), "magnitude_frequency.png", "d62728");
  EXPECT_GT(markers, 300) << "magnitude-frequency markers";
  EXPECT_GT(line, 300) << "Aki's line";
  EXPECT_EQ(pixels(blank.path(), "magnitude_frequency.png", "1f77b4"), 0);
  EXPECT_EQ(pixels(blank.path(), "magnitude_frequency.png", "d62728"), 0);
}

}  // namespace
}  // namespace polycrack

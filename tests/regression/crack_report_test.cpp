// The crack analysis of a whole run (reports/crack_report, docs/cracks.md) on the small
// compression test (tests/support/small_run.hpp: 64 particles of 5 mm, run to its end):
//  - every broken bond has a face, and its reference face is the bond's shared edge (1e-12 a);
//  - the jump of each face has |jump| = hypot(opening, sliding) with the jump from the material
//    displacements of its two particles (1e-12 relative + 1e-15 m: the displacements u = x - p0
//    lose a few ulps of the 4 cm coordinates, ~1e-17 m, to cancellation);
//  - the cracks partition the faces; their lengths sum to crack_length_m (1e-12 relative); each
//    crack's extent and spans are at most its length, its angles in range, its birth before the
//    time it first led; the largest crack at the end leads since a recorded time;
//  - cracks.csv has the contract's columns and one row per crack; crack_faces.csv one row per
//    face, whose end points read back make the same pattern (meanFaceDistance 0: numbers are
//    written round-trip exact); summary.json has the six keys.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "polycrack/analysis/crack_pattern_distance.hpp"
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/reports/crack_report.hpp"
#include "polycrack/reports/run_directory.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/small_run.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

constexpr double kRoundOff = 1e-15;  // [m]

class SmallRunCracks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    parameters_ = new SimulationParameters(testing::smallCompressionParameters());
    specimen_ = new Specimen(generateSpecimen(parameters_->specimen));
    test_ = new LabTest(*parameters_, *specimen_);
    while (test_->advance()) {
    }
  }
  static void TearDownTestSuite() {
    delete test_;
    delete specimen_;
    delete parameters_;
  }
  static SimulationParameters* parameters_;
  static Specimen* specimen_;
  static LabTest* test_;
};
SimulationParameters* SmallRunCracks::parameters_ = nullptr;
Specimen* SmallRunCracks::specimen_ = nullptr;
LabTest* SmallRunCracks::test_ = nullptr;

TEST_F(SmallRunCracks, FacesAreTheBrokenBondsSharedEdges) {
  const System& s = test_->system();
  const CrackAnalysis analysis = analyseCracks(*test_);
  ASSERT_GT(s.bonds.brokenCount(), 10u) << "the run must break bonds";
  ASSERT_EQ(analysis.faces.size(), s.bonds.brokenCount());
  const double a = parameters_->specimen.particleSize;
  for (const CrackFace& f : analysis.faces) {
    EXPECT_NEAR(f.referenceLength, s.bonds.sharedEdgeLength[f.bond], 1e-12 * a);
    const Vec2 m0 = 0.5 * (f.referenceStart + f.referenceEnd);
    const Vec2 jump = materialDisplacement(s, f.second, m0) - materialDisplacement(s, f.first, m0);
    EXPECT_NEAR(std::hypot(f.opening, f.sliding), length(jump), 1e-12 * length(jump) + kRoundOff);
    EXPECT_FALSE(std::isnan(f.birthTime)) << "bond " << f.bond << " has no break record";
  }
}

TEST_F(SmallRunCracks, CracksPartitionTheFaces) {
  const CrackAnalysis analysis = analyseCracks(*test_);
  const CrackPattern& p = analysis.pattern;
  ASSERT_FALSE(p.cracks.empty());
  std::size_t faces = 0;
  double total = 0.0, faceTotal = 0.0;
  for (const CrackFace& f : analysis.faces) faceTotal += f.length();
  for (const Crack& c : p.cracks) {
    faces += c.faces.size();
    total += c.length;
    for (std::uint32_t f : c.faces) EXPECT_EQ(p.crackOfFace[f], c.id);
    EXPECT_LE(c.extent, c.length * (1.0 + 1e-12));
    EXPECT_LE(c.spanAlongLoad, c.extent * (1.0 + 1e-12));
    EXPECT_LE(c.spanAcrossLoad, c.extent * (1.0 + 1e-12));
    EXPECT_GE(c.orientationDeg, 0.0);
    EXPECT_LE(c.orientationDeg, 90.0);
    EXPECT_GE(c.elongation, 0.0);
    EXPECT_LE(c.elongation, 1.0);
    if (!std::isnan(c.largestFirstTime)) {
      EXPECT_LE(c.birthTime, c.largestFirstTime);
    }
    if (c.id > 0) {
      EXPECT_LE(p.cracks[c.id - 1].birthTime, c.birthTime);
    }
  }
  EXPECT_EQ(faces, analysis.faces.size());
  EXPECT_NEAR(total, faceTotal, 1e-12 * faceTotal);
  EXPECT_FALSE(std::isnan(p.cracks[p.largest].largestSinceTime));
}

TEST_F(SmallRunCracks, CracksCsvAndSummaryKeys) {
  const CrackAnalysis analysis = analyseCracks(*test_);
  testing::TempDir dir("crack_report", "csv");
  writeCracks(dir.path() / "cracks.csv", analysis);
  const CsvTable table = readCsvTable(dir.path() / "cracks.csv");
  const std::vector<std::string> columns{
      "id", "faces", "length_m", "extent_m", "tortuosity", "orientation_deg", "inclination_deg",
      "orientation_coherence", "trend_deg", "elongation", "span_along_load_m", "span_across_load_m", "x_min_m",
      "y_min_m", "x_max_m", "y_max_m", "mean_opening_m", "max_opening_m", "mean_sliding_m", "birth_time_s",
      "birth_load_fraction", "largest_first_time_s", "largest_first_load_fraction", "largest_since_time_s"};
  EXPECT_EQ(table.columns(), columns);
  ASSERT_EQ(table.rowCount(), analysis.pattern.cracks.size());
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    EXPECT_EQ(table.value(r, 0), static_cast<double>(r));
    EXPECT_EQ(table.value(r, 2), analysis.pattern.cracks[r].length);  // round-trip exact
  }
  writeCrackFaces(dir.path() / "crack_faces.csv", analysis);
  const CsvTable faceTable = readCsvTable(dir.path() / "crack_faces.csv");
  ASSERT_EQ(faceTable.rowCount(), analysis.faces.size());
  std::vector<CrackFace> readBack(faceTable.rowCount());
  for (std::size_t r = 0; r < faceTable.rowCount(); ++r) {
    const auto at = [&](const char* column) { return faceTable.value(r, faceTable.columnIndex(column)); };
    readBack[r].start = {at("x0_m"), at("y0_m")};
    readBack[r].end = {at("x1_m"), at("y1_m")};
    EXPECT_EQ(at("bond"), static_cast<double>(analysis.faces[r].bond));
    EXPECT_EQ(at("crack"), static_cast<double>(analysis.pattern.crackOfFace[r]));
    EXPECT_EQ(at("opening_m"), analysis.faces[r].opening);
  }
  EXPECT_EQ(meanFaceDistance(readBack, analysis.faces), 0.0);
  const nlohmann::json summary = makeSummary(*test_, RunFigures{}, nlohmann::json::object(), 0);
  EXPECT_EQ(summary["cracks"], analysis.pattern.cracks.size());
  EXPECT_EQ(summary["largest_crack_length_m"], analysis.pattern.cracks[analysis.pattern.largest].length);
  EXPECT_EQ(summary["largest_crack"], analysis.pattern.largest);
  // The largest crack is the longest: no crack of cracks.csv is longer.
  for (std::size_t r = 0; r < table.rowCount(); ++r) EXPECT_LE(table.value(r, 2), summary["largest_crack_length_m"].get<double>());
  for (const char* key : {"crack_length_m", "crack_orientation_deg", "max_opening_m"}) {
    EXPECT_TRUE(summary[key].is_number()) << key;
  }
  const std::set<std::string> modes{"none", "axial_splitting", "shear_band", "cone", "diametral_split",
                                    "notch_crack", "transverse_crack", "mixed"};
  EXPECT_TRUE(modes.count(summary["failure_mode"].get<std::string>())) << summary["failure_mode"];
}

}  // namespace
}  // namespace polycrack

// Crack faces in the VTK frames (issue 19, reports/run_visuals.hpp): a small run of
// examples/quick.toml (4 cm, to collapse, a frame every 4 rows and the final one) writes
// vtk/cracks_<step|final>.vtp at every frame, listed in vtk/run.pvd as part 3 at the time of the
// frame's bars (part 1, the same name after the prefix).
//  - Every crack frame has one line cell per broken bond of the bars' frame of the same step (the
//    bars' `broken` field), each line its own two points (z = 0), and dense crack ids 0..n-1;
//    frames before the first break are empty but valid (0 points, 0 lines, the arrays empty), and
//    the run has both kinds.
//  - The final frame is the run's crack_faces.csv and cracks.csv: bonds, crack ids, end points,
//    opening_m, sliding_m, birth_time_s, length_m, reference_length_m read back bit for bit (both
//    written round-trip exact: CSV as shortest text, VTK as raw Float64); per crack id, the number
//    of cells is cracks.csv's `faces` and their summed length its length_m (within 1e-12 relative:
//    the same sum in the same order).
//  - Python: every crack frame parses as XML (xml.etree) and, with python3-vtk9, VTK's
//    vtkXMLPolyDataReader reads it without an error event, with as many lines as the file says
//    and the arrays bond, crack_id, opening_m, sliding_m, birth_time_s, length_m of one tuple per
//    line (skipped without python3-vtk9).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "polycrack/formats/csv_writer.hpp"
#include "support/process.hpp"
#include "support/small_run.hpp"
#include "support/temp_dir.hpp"
#include "support/vtp_read.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;
using testing::vtpAttribute;
using testing::vtpDataArray;

struct PvdDataSet {
  std::string timestep;  // as written (round-trip text)
  int part = 0;
  std::string file;
};

// The value of attribute `name` in the element text `element` ("" when absent).
std::string attributeOf(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t start = element.find(key);
  if (start == std::string::npos) return {};
  const std::size_t begin = start + key.size();
  return element.substr(begin, element.find('"', begin) - begin);
}

// Every <DataSet .../> element of a .pvd collection (a plain scan: <regex> trips GCC 12's
// -Wmaybe-uninitialized under the sanitizers' -O1).
std::vector<PvdDataSet> readPvd(const fs::path& file) {
  const std::string text = testing::readTextFile(file);
  std::vector<PvdDataSet> sets;
  for (std::size_t at = text.find("<DataSet "); at != std::string::npos; at = text.find("<DataSet ", at + 1)) {
    const std::string element = text.substr(at, text.find("/>", at) - at);
    sets.push_back({attributeOf(element, "timestep"), std::stoi(attributeOf(element, "part")),
                    attributeOf(element, "file")});
  }
  return sets;
}

// The name after the part's prefix: "cracks_000000400.vtp" -> "000000400.vtp".
std::string frameName(const std::string& file) { return file.substr(file.find('_') + 1); }

class CrackFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work_ = new testing::TempDir("crack_frames", "small");
    std::vector<std::string> args{"run", POLYCRACK_SOURCE_DIR "/examples/quick.toml", "--out",
                                  (work_->path() / "run").string(), "--quiet", "--threads", "1", "--no-plots"};
    for (const std::string& o : testing::smallQuickRunOverrides()) args.push_back(o);
    args.insert(args.end(), {"--set", "output.vtk_every=4"});  // after the overrides' vtk_every=0
    const testing::ProcessResult r = testing::runPolycrack(args, work_->path());
    status_ = r.status;
    errors_ = r.err;
  }
  static void TearDownTestSuite() {
    delete work_;
    work_ = nullptr;
  }
  void SetUp() override { ASSERT_EQ(status_, 0) << errors_; }

  static fs::path dir() { return work_->path() / "run"; }
  // The crack frames of run.pvd (part 3) and the bars' frame of each (part 1, same name).
  static std::vector<std::pair<fs::path, fs::path>> crackAndBarFrames() {
    const std::vector<PvdDataSet> sets = readPvd(dir() / "vtk" / "run.pvd");
    std::map<std::string, PvdDataSet> bars;
    for (const PvdDataSet& s : sets) {
      if (s.part == 1) bars[frameName(s.file)] = s;
    }
    std::vector<std::pair<fs::path, fs::path>> frames;
    for (const PvdDataSet& s : sets) {
      if (s.part != 3) continue;
      EXPECT_EQ(s.file.rfind("cracks_", 0), 0u) << s.file;
      const auto found = bars.find(frameName(s.file));
      EXPECT_NE(found, bars.end()) << s.file << " has no bars' frame";
      if (found == bars.end()) continue;
      EXPECT_EQ(found->second.timestep, s.timestep) << s.file;
      frames.emplace_back(dir() / "vtk" / s.file, dir() / "vtk" / found->second.file);
    }
    return frames;
  }

  static testing::TempDir* work_;
  static int status_;
  static std::string errors_;
};
testing::TempDir* CrackFrames::work_ = nullptr;
int CrackFrames::status_ = -1;
std::string CrackFrames::errors_;

TEST_F(CrackFrames, OneLinePerBrokenBondAtEveryFrame) {
  const std::vector<std::pair<fs::path, fs::path>> frames = crackAndBarFrames();
  ASSERT_GE(frames.size(), 3u) << "a few frames and the final one";
  EXPECT_EQ(frames.back().first.filename(), "cracks_final.vtp");
  std::size_t empty = 0, cracked = 0;
  for (const auto& [cracksFile, barsFile] : frames) {
    const std::string vtp = testing::readTextFile(cracksFile), bars = testing::readTextFile(barsFile);
    ASSERT_FALSE(vtp.empty()) << cracksFile;
    std::size_t broken = 0;
    for (std::uint8_t b : vtpDataArray<std::uint8_t>(bars, "broken")) broken += b;
    const std::size_t lines = vtpAttribute(vtp, "NumberOfLines");
    EXPECT_EQ(lines, broken) << cracksFile;
    EXPECT_EQ(vtpAttribute(vtp, "NumberOfPoints"), 2 * lines) << cracksFile;
    EXPECT_EQ(vtpAttribute(vtp, "NumberOfPolys"), 0u) << cracksFile;
    const std::vector<double> points = vtpDataArray<double>(vtp, "Points");
    const std::vector<std::int64_t> connectivity = vtpDataArray<std::int64_t>(vtp, "connectivity");
    const std::vector<std::int64_t> offsets = vtpDataArray<std::int64_t>(vtp, "offsets");
    const std::vector<std::int64_t> crack = vtpDataArray<std::int64_t>(vtp, "crack_id");
    ASSERT_EQ(points.size(), 6 * lines) << cracksFile;
    ASSERT_EQ(connectivity.size(), 2 * lines) << cracksFile;
    ASSERT_EQ(offsets.size(), lines) << cracksFile;
    ASSERT_EQ(crack.size(), lines) << cracksFile;
    EXPECT_EQ(vtpDataArray<std::int64_t>(vtp, "bond").size(), lines) << cracksFile;
    for (const char* field : {"opening_m", "sliding_m", "birth_time_s", "length_m", "reference_length_m"}) {
      EXPECT_EQ(vtpDataArray<double>(vtp, field).size(), lines) << cracksFile << " " << field;
    }
    for (std::size_t c = 0; c < lines; ++c) {
      EXPECT_EQ(connectivity[2 * c], static_cast<std::int64_t>(2 * c));
      EXPECT_EQ(connectivity[2 * c + 1], static_cast<std::int64_t>(2 * c + 1));
      EXPECT_EQ(offsets[c], static_cast<std::int64_t>(2 * c + 2));
      EXPECT_EQ(points[6 * c + 2], 0.0);
      EXPECT_EQ(points[6 * c + 5], 0.0);
    }
    std::vector<std::int64_t> ids = crack;
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (std::size_t k = 0; k < ids.size(); ++k) EXPECT_EQ(ids[k], static_cast<std::int64_t>(k)) << cracksFile;
    (lines == 0 ? empty : cracked) += 1;
  }
  EXPECT_GT(empty, 0u) << "a frame before the first break";
  EXPECT_GT(cracked, 0u) << "a frame with cracks";
}

TEST_F(CrackFrames, FinalFrameIsTheRunsCrackFaces) {
  const std::string vtp = testing::readTextFile(dir() / "vtk" / "cracks_final.vtp");
  const CsvTable faces = readCsvTable(dir() / "crack_faces.csv");
  const CsvTable cracks = readCsvTable(dir() / "cracks.csv");
  const std::size_t n = faces.rowCount();
  ASSERT_GT(n, 0u) << "the run cracks";
  ASSERT_EQ(vtpAttribute(vtp, "NumberOfLines"), n);
  const std::vector<double> points = vtpDataArray<double>(vtp, "Points");
  const std::vector<std::int64_t> bond = vtpDataArray<std::int64_t>(vtp, "bond");
  const std::vector<std::int64_t> crack = vtpDataArray<std::int64_t>(vtp, "crack_id");
  ASSERT_EQ(points.size(), 6 * n);
  ASSERT_EQ(bond.size(), n);
  ASSERT_EQ(crack.size(), n);
  std::map<std::string, std::vector<double>> fields;
  for (const char* name : {"opening_m", "sliding_m", "birth_time_s", "length_m", "reference_length_m"}) {
    fields[name] = vtpDataArray<double>(vtp, name);
    ASSERT_EQ(fields[name].size(), n) << name;
  }
  std::vector<std::size_t> facesOfCrack(cracks.rowCount(), 0);
  std::vector<double> lengthOfCrack(cracks.rowCount(), 0.0);
  for (std::size_t f = 0; f < n; ++f) {
    const auto at = [&](const char* column) { return faces.value(f, faces.columnIndex(column)); };
    EXPECT_EQ(static_cast<double>(bond[f]), at("bond")) << "face " << f;
    EXPECT_EQ(static_cast<double>(crack[f]), at("crack")) << "face " << f;
    EXPECT_EQ(points[6 * f], at("x0_m")) << "face " << f;
    EXPECT_EQ(points[6 * f + 1], at("y0_m")) << "face " << f;
    EXPECT_EQ(points[6 * f + 3], at("x1_m")) << "face " << f;
    EXPECT_EQ(points[6 * f + 4], at("y1_m")) << "face " << f;
    for (const auto& [name, values] : fields) EXPECT_EQ(values[f], at(name.c_str())) << name << " of face " << f;
    ASSERT_GE(crack[f], 0);
    ASSERT_LT(static_cast<std::size_t>(crack[f]), cracks.rowCount()) << "an id of cracks.csv";
    facesOfCrack[static_cast<std::size_t>(crack[f])] += 1;
    lengthOfCrack[static_cast<std::size_t>(crack[f])] += fields["length_m"][f];
  }
  for (std::size_t c = 0; c < cracks.rowCount(); ++c) {
    EXPECT_EQ(cracks.value(c, cracks.columnIndex("id")), static_cast<double>(c));
    EXPECT_EQ(static_cast<double>(facesOfCrack[c]), cracks.value(c, cracks.columnIndex("faces"))) << "crack " << c;
    const double length = cracks.value(c, cracks.columnIndex("length_m"));
    EXPECT_NEAR(lengthOfCrack[c], length, 1e-12 * length) << "crack " << c;
  }
}

TEST_F(CrackFrames, PythonAndVtkReadEveryCrackFrame) {
  const std::vector<std::pair<fs::path, fs::path>> frames = crackAndBarFrames();
  ASSERT_FALSE(frames.empty());
  const fs::path script = work_->path() / "read_cracks.py";
  std::ofstream(script) <<
      "import sys, xml.etree.ElementTree as ET\n"
      "try:\n"
      "    import vtk\n"
      "except ImportError:\n"
      "    vtk = None\n"
      "print('vtk' if vtk else 'novtk')\n"
      "for path in sys.argv[1:]:\n"
      "    piece = ET.parse(path).getroot().find('PolyData/Piece')\n"
      "    lines = int(piece.get('NumberOfLines'))\n"
      "    if vtk is None:\n"
      "        print(lines, -1, -1, -1); continue\n"
      "    errors = []\n"
      "    r = vtk.vtkXMLPolyDataReader()\n"
      "    r.AddObserver('ErrorEvent', lambda o, e: errors.append(e))\n"
      "    r.SetFileName(path); r.Update(); d = r.GetOutput()\n"
      "    tuples = [d.GetCellData().GetArray(n) for n in\n"
      "              ('bond', 'crack_id', 'opening_m', 'sliding_m', 'birth_time_s', 'length_m')]\n"
      "    good = sum(1 for a in tuples if a is not None and a.GetNumberOfTuples() == lines)\n"
      "    print(lines, d.GetNumberOfLines(), good, len(errors))\n";
  std::vector<std::string> argv{"/usr/bin/python3", script.string()};
  for (const auto& frame : frames) argv.push_back(frame.first.string());
  const testing::ProcessResult r = testing::runExecutable(argv, work_->path());
  ASSERT_EQ(r.status, 0) << r.err << "\n(a crack frame that is not well-formed XML)";
  std::istringstream out(r.out);
  std::string withVtk;
  out >> withVtk;
  for (const auto& frame : frames) {
    long long lines = -2, vtkLines = -2, arrays = -2, errors = -2;
    ASSERT_TRUE(out >> lines >> vtkLines >> arrays >> errors) << r.out;
    EXPECT_EQ(static_cast<std::size_t>(lines), vtpAttribute(testing::readTextFile(frame.first), "NumberOfLines"));
    if (withVtk != "vtk") continue;
    EXPECT_EQ(vtkLines, lines) << frame.first;
    EXPECT_EQ(arrays, 6) << frame.first << ": every array with one tuple per line";
    EXPECT_EQ(errors, 0) << frame.first;
  }
  if (withVtk != "vtk") GTEST_SKIP() << "python3-vtk9 missing: only the XML was checked";
}

}  // namespace
}  // namespace polycrack

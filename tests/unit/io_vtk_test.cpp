// VTK XML PolyData frames (formats/vtk_writer) and the .pvd collection, read back with the vtk
// Python module of Debian's /usr/bin/python3 (skipped when it cannot import vtk).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "polycrack/formats/pvd_collection.hpp"
#include "polycrack/formats/vtk_writer.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

// prefix of this file's temporary directories
class TempDir : public testing::TempDir {
 public:
  explicit TempDir(const std::string& name) : testing::TempDir("io_vtk", name) {}
};

using testing::readText;

bool pythonHasVtk() {
  static const bool available = testing::pythonHas("vtk");
  return available;
}

// Reads a .vtp with vtkXMLPolyDataReader and returns its cells and cell arrays as JSON.
nlohmann::json readWithVtk(const fs::path& vtp, const fs::path& dir) {
  const fs::path script = dir / "read_vtp.py";
  const fs::path result = dir / "result.json";
  std::ofstream(script) << R"(import json, math, sys
import vtk
reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
if reader.GetErrorCode() != 0:
    sys.exit('vtk error %d' % reader.GetErrorCode())
data = reader.GetOutput()
out = {'cells': data.GetNumberOfCells(), 'points': data.GetNumberOfPoints(),
       'polys': data.GetNumberOfPolys(), 'lines': data.GetNumberOfLines(), 'arrays': {}}
cd = data.GetCellData()
for a in range(cd.GetNumberOfArrays()):
    array = cd.GetArray(a)
    values = [array.GetComponent(t, c) for t in range(array.GetNumberOfTuples())
              for c in range(array.GetNumberOfComponents())]
    out['arrays'][array.GetName()] = {'components': array.GetNumberOfComponents(),
                                      'values': [None if math.isnan(v) else v for v in values]}
cell = data.GetCell(1)
out['cell1'] = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
out['point1'] = list(data.GetPoint(1))
time = data.GetFieldData().GetArray('TimeValue')
out['time'] = time.GetValue(0) if time is not None else None
json.dump(out, open(sys.argv[2], 'w'))
)";
  const testing::ProcessResult r =
      testing::runExecutable({"/usr/bin/python3", script.string(), vtp.string(), result.string()}, result.parent_path());
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(readText(result));
}

ConvexPolygon square(double x, double y, double side) {
  ConvexPolygon p;
  p.push({x, y});
  p.push({x + side, y});
  p.push({x + side, y + side});
  p.push({x, y + side});
  return p;
}

class VtkFrames : public ::testing::TestWithParam<VtkEncoding> {};

TEST_P(VtkFrames, ParticlesReadBackWithVtk) {
  if (!pythonHasVtk()) GTEST_SKIP() << "/usr/bin/python3 cannot import vtk";
  const TempDir scratch(GetParam() == VtkEncoding::Ascii ? "particles_ascii" : "particles_binary");
  const fs::path& dir = scratch.path();
  ConvexPolygon triangle;
  triangle.push({0.3, 0.0});
  triangle.push({0.4, 0.0});
  triangle.push({0.35, 0.1});
  const std::vector<ConvexPolygon> polygons{square(0.0, 0.0, 0.1), triangle, square(0.1, 0.0, 0.1)};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> damage{0.0, 0.1 + 0.2, 1.0};  // 0.30000000000000004: checks exactness
  const std::vector<double> velocity{1.0, 2.0, -3.0, 4.0, 5.5, -6.25};
  const std::vector<double> sigma{1e6, nan, -2.5e7};
  const std::vector<CellField> fields{{"damage", 1, damage}, {"velocity", 2, velocity}, {"sigma_xx", 1, sigma}};
  const fs::path file = dir / "particles_000001.vtp";
  writeParticlesVtp(file, polygons, fields, {GetParam(), 0.125});

  const nlohmann::json vtk = readWithVtk(file, dir);
  EXPECT_EQ(vtk["cells"], 3);
  EXPECT_EQ(vtk["polys"], 3);
  EXPECT_EQ(vtk["points"], 11);
  EXPECT_EQ(vtk["cell1"], nlohmann::json::parse("[4, 5, 6]"));
  EXPECT_EQ(vtk["point1"], nlohmann::json::parse("[0.1, 0.0, 0.0]"));
  EXPECT_EQ(vtk["time"], 0.125);
  EXPECT_EQ(vtk["arrays"]["damage"]["values"][1].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(vtk["arrays"]["velocity"]["components"], 3);
  EXPECT_EQ(vtk["arrays"]["velocity"]["values"], nlohmann::json::parse("[1, 2, 0, -3, 4, 0, 5.5, -6.25, 0]"));
  EXPECT_TRUE(vtk["arrays"]["sigma_xx"]["values"][1].is_null());  // NaN survives
  EXPECT_EQ(vtk["arrays"]["sigma_xx"]["values"][2].get<double>(), -2.5e7);
  for (const auto& entry : fs::directory_iterator(dir)) {  // no temporary file left behind
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

TEST_P(VtkFrames, BarsReadBackWithVtk) {
  if (!pythonHasVtk()) GTEST_SKIP() << "/usr/bin/python3 cannot import vtk";
  const TempDir scratch(GetParam() == VtkEncoding::Ascii ? "bars_ascii" : "bars_binary");
  const fs::path& dir = scratch.path();
  const std::vector<Vec2> centroids{{0.05, 0.05}, {0.15, 0.05}, {0.1, 0.15}};
  const std::vector<std::uint32_t> first{0, 1, 0}, second{1, 2, 2};
  const std::vector<std::uint8_t> broken{0, 1, 0};
  const std::vector<double> strain{1e-4, 3.5e-3, -2e-4};
  const std::vector<CellField> fields{{"strain", 1, strain}};
  const fs::path file = dir / "bars_000001.vtp";
  writeBarsVtp(file, centroids, first, second, broken, fields, {GetParam(), std::nullopt});

  const nlohmann::json vtk = readWithVtk(file, dir);
  EXPECT_EQ(vtk["cells"], 3);
  EXPECT_EQ(vtk["lines"], 3);
  EXPECT_EQ(vtk["points"], 3);
  EXPECT_EQ(vtk["cell1"], nlohmann::json::parse("[1, 2]"));
  EXPECT_TRUE(vtk["time"].is_null());
  EXPECT_EQ(vtk["arrays"]["broken"]["values"], nlohmann::json::parse("[0, 1, 0]"));
  EXPECT_EQ(vtk["arrays"]["strain"]["values"][1].get<double>(), 3.5e-3);
}

INSTANTIATE_TEST_SUITE_P(io, VtkFrames, ::testing::Values(VtkEncoding::Ascii, VtkEncoding::Base64),
                         [](const ::testing::TestParamInfo<VtkEncoding>& info) {
                           return std::string(info.param == VtkEncoding::Ascii ? "Ascii" : "Base64");
                         });

TEST(ioVtkWriter, RejectsFieldOfWrongLength) {
  const TempDir scratch("wrong_length");
  const fs::path& dir = scratch.path();
  const std::vector<ConvexPolygon> polygons{square(0.0, 0.0, 1.0)};
  const std::vector<double> two{1.0, 2.0};
  const std::vector<CellField> fields{{"damage", 1, two}};
  EXPECT_THROW(writeParticlesVtp(dir / "p.vtp", polygons, fields), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "p.vtp"));
  EXPECT_TRUE(fs::is_empty(dir));  // the temporary file is gone too
  const std::vector<Vec2> centroids{{0, 0}};
  const std::vector<std::uint32_t> first{0}, second{1};
  const std::vector<std::uint8_t> broken{0};
  EXPECT_THROW(writeBarsVtp(dir / "b.vtp", centroids, first, second, broken, {}), std::invalid_argument);
}

TEST(ioVtkWriter, PvdCollectionListsEveryFrame) {
  const TempDir scratch("pvd");
  const fs::path& dir = scratch.path();
  PvdCollection particles(dir / "particles.pvd");
  particles.add(0.0, "vtk/particles_000000.vtp");
  EXPECT_NE(readText(dir / "particles.pvd").find("timestep=\"0\" group=\"\" part=\"0\" file=\"vtk/particles_000000.vtp\""),
            std::string::npos);
  particles.add(1e-4, "vtk/particles_000001.vtp");
  particles.add(0.1 + 0.2, "vtk/particles_000002.vtp");
  const std::string text = readText(dir / "particles.pvd");
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("timestep=\"1e-04\""), std::string::npos) << text;
  EXPECT_NE(text.find("timestep=\"0.30000000000000004\" group=\"\" part=\"0\" file=\"vtk/particles_000002.vtp\""),
            std::string::npos) << text;
  EXPECT_EQ(particles.entries().size(), 3u);
  if (testing::pythonHas("xml.etree.ElementTree")) {
    const std::string count = "import sys, xml.etree.ElementTree as E; "
                              "n = len(list(E.parse(sys.argv[1]).getroot().iter('DataSet'))); sys.exit(0 if n == 3 else 1)";
    EXPECT_EQ(testing::runExecutable({"/usr/bin/python3", "-c", count, (dir / "particles.pvd").string()}, dir).status, 0)
        << "the .pvd is not well-formed XML with 3 data sets";
  }
  particles.reset({{0.5, "vtk/a.vtp", 1}});
  EXPECT_EQ(readText(dir / "particles.pvd").find("particles_000002"), std::string::npos);
}

}  // namespace
}  // namespace polycrack

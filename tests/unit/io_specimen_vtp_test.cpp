// The specimen file: particles as polygons and bars as lines in one VTK PolyData, read back by
// VTK itself (python3-vtk9): cell counts, and the end indices of every bar.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "polycrack/formats/vtk_writer.hpp"
#include "support/process.hpp"
#include "support/scenes.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

TEST(ioSpecimenVtp, ParticlesAndBarsReadBackByVtk) {
  if (!testing::pythonHas("vtk")) GTEST_SKIP() << "python3-vtk9 missing";
  const fs::path dir = fs::temp_directory_path() / ("polycrack_specimen_vtp_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Three squares in a row and a hexagon above the middle: bars 0-1, 1-2, 1-3.
  std::vector<ConvexPolygon> polygons = {testing::rectangle({0, 0}, 1, 1), testing::rectangle({1, 0}, 1, 1),
                                         testing::rectangle({2, 0}, 1, 1), testing::regularPolygon(6, 0.5, {1, 1})};
  std::vector<Vec2> centroids = {{0, 0}, {1, 0}, {2, 0}, {1, 1}};
  std::vector<std::uint32_t> first = {0, 1, 1}, second = {1, 2, 3};
  for (VtkEncoding encoding : {VtkEncoding::Ascii, VtkEncoding::Base64}) {
    VtkOptions options;
    options.encoding = encoding;
    writeSpecimenVtp(dir / "specimen.vtp", polygons, centroids, first, second, options);
    std::ofstream(dir / "read.py") <<
        "import sys, vtk\n"
        "r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update(); d = r.GetOutput()\n"
        "a, b, p = (d.GetCellData().GetArray(n) for n in ('bar_first', 'bar_second', 'particle'))\n"
        "print(d.GetNumberOfPolys(), d.GetNumberOfLines(), d.GetNumberOfPoints())\n"
        "for c in range(d.GetNumberOfCells()):\n"
        "    ids = d.GetCell(c).GetPointIds()\n"
        "    print(int(a.GetValue(c)), int(b.GetValue(c)), int(p.GetValue(c)), ids.GetNumberOfIds())\n";
    const testing::ProcessResult r =
        testing::runExecutable({"/usr/bin/python3", (dir / "read.py").string(), (dir / "specimen.vtp").string()}, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream in(r.out);
    std::size_t polys = 0, lines = 0, points = 0;
    in >> polys >> lines >> points;
    EXPECT_EQ(polys, 4u);
    EXPECT_EQ(lines, 3u);
    EXPECT_EQ(points, 4u + 4 + 4 + 6 + 4);  // vertices, then the centroids
    for (std::size_t c = 0; c < 7; ++c) {
      long a = 0, b = 0, p = 0, ids = 0;
      in >> a >> b >> p >> ids;
      if (c < 3) {  // lines come first in VTK's cell order
        EXPECT_EQ(a, first[c]);
        EXPECT_EQ(b, second[c]);
        EXPECT_EQ(p, -1);
        EXPECT_EQ(ids, 2);
      } else {
        EXPECT_EQ(p, static_cast<long>(c - 3));
        EXPECT_EQ(a, -1);
        EXPECT_EQ(ids, polygons[c - 3].count);
      }
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polycrack

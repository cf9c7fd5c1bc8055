// The rig's bodies in the run's outputs (issue 17), for each test on the rig (examples/*.toml on
// small specimens, a few rows): vtk/bodies_<step>.vtp holds one polygon per body, its vertices
// equal to the body's polygon at that frame within 1e-12 m, with the body's index, axial force,
// reaction and displacement as cell data, and vtk/run.pvd lists it as part 2 of the frame;
// vtk/bodies_initial.vtp holds the bodies as assembled; the pictures draw every body, clipped to
// the window around the specimen, inside the layout's world box (the biaxial test's lateral
// platens beside the specimen, left and right). VTK itself reads the names back (python3-vtk9,
// skipped without it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/reports/picture.hpp"
#include "polycrack/reports/run_visuals.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/vtp_read.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;

using testing::vtpAttribute;
using testing::vtpDataArray;

// The bodies' file against the rig's bodies: polygons, vertices, cell data.
void expectBodiesFile(const fs::path& file, const std::vector<Body>& bodies) {
  const std::string vtp = testing::readTextFile(file);
  ASSERT_FALSE(vtp.empty()) << file;
  ASSERT_EQ(vtpAttribute(vtp, "NumberOfPolys"), bodies.size()) << "one polygon per body";
  const std::vector<double> points = vtpDataArray<double>(vtp, "Points");
  const std::vector<std::int64_t> connectivity = vtpDataArray<std::int64_t>(vtp, "connectivity");
  const std::vector<std::int64_t> offsets = vtpDataArray<std::int64_t>(vtp, "offsets");
  const std::vector<std::int64_t> index = vtpDataArray<std::int64_t>(vtp, "body");
  const std::vector<double> axial = vtpDataArray<double>(vtp, "axial_force");
  const std::vector<double> reaction = vtpDataArray<double>(vtp, "reaction");
  const std::vector<double> displacement = vtpDataArray<double>(vtp, "displacement");
  ASSERT_EQ(offsets.size(), bodies.size());
  ASSERT_EQ(index.size(), bodies.size());
  std::size_t first = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const ConvexPolygon& polygon = bodies[b].polygon;
    EXPECT_EQ(index[b], static_cast<std::int64_t>(b));
    ASSERT_EQ(offsets[b] - static_cast<std::int64_t>(first), polygon.count) << bodies[b].name;
    for (int v = 0; v < polygon.count; ++v) {
      const auto point = static_cast<std::size_t>(connectivity[first + static_cast<std::size_t>(v)]);
      EXPECT_NEAR(points[3 * point], polygon[v].x, 1e-12) << bodies[b].name << " vertex " << v;
      EXPECT_NEAR(points[3 * point + 1], polygon[v].y, 1e-12) << bodies[b].name << " vertex " << v;
      EXPECT_EQ(points[3 * point + 2], 0.0);
    }
    first = static_cast<std::size_t>(offsets[b]);
    EXPECT_EQ(axial[b], bodies[b].axialForce()) << bodies[b].name;
    EXPECT_EQ(reaction[3 * b], bodies[b].reaction.x);
    EXPECT_EQ(reaction[3 * b + 1], bodies[b].reaction.y);
    EXPECT_EQ(displacement[3 * b], bodies[b].displacement.x);
    EXPECT_EQ(displacement[3 * b + 1], bodies[b].displacement.y);
  }
}

struct RigCase {
  const char* example;
  std::vector<std::string> overrides;  // a small specimen
  std::size_t bodies;
};

class BodiesInOutputs : public ::testing::TestWithParam<RigCase> {};

TEST_P(BodiesInOutputs, FramesAndPicturesHoldEveryBody) {
  const RigCase& rig = GetParam();
  testing::TempDir work("bodies_frames", rig.example);
  std::vector<std::string> overrides = rig.overrides;
  overrides.push_back("output.every=50");
  const SimulationParameters p =
      loadConfig(fs::path(POLYCRACK_SOURCE_DIR) / "examples" / (std::string(rig.example) + ".toml"), overrides);
  const Specimen specimen = generateSpecimen(p.specimen);
  LabTest test(p, specimen);
  ASSERT_EQ(test.system().bodies.size(), rig.bodies);
  const fs::path dir = work.path();
  fs::create_directories(dir / "vtk");
  fs::create_directories(dir / "pictures");
  RunVisuals visuals(dir, specimen, p);
  visuals.writeSpecimen(test.system());
  expectBodiesFile(dir / "vtk" / "bodies_initial.vtp", test.system().bodies);
  for (int row = 0; row < 4; ++row) ASSERT_TRUE(test.advance());
  const System& s = test.system();
  visuals.writeFrame(s, test.emission(), s.time, "");
  char name[64];
  std::snprintf(name, sizeof name, "bodies_%09lld.vtp", static_cast<long long>(s.stepCount));
  expectBodiesFile(dir / "vtk" / name, s.bodies);
  const std::string pvd = testing::readTextFile(dir / "vtk" / "run.pvd");
  EXPECT_NE(pvd.find(std::string("part=\"2\" file=\"") + name + "\""), std::string::npos) << pvd;
  ASSERT_EQ(visuals.frames().size(), 5u) << "particles, bars, bodies, cracks and events";

  // The pictures: every body drawn, clipped to the window, inside the layout's world box.
  PictureScene scene;
  const StateSnapshot snap = test.snapshot("now");
  scene.polygons = s.worldPolygon;
  scene.bodies = snap.bodies;
  scene.bodyWindow = bodyWindowAround(specimen.outline);
  const std::vector<BoxClippedPolygon> drawn = drawnBodies(scene);
  ASSERT_EQ(drawn.size(), rig.bodies) << "every body shows beside the specimen";
  const PictureLayout layout = layoutPicture(scene);
  for (const BoxClippedPolygon& body : drawn) {
    for (int v = 0; v < body.count; ++v) {
      EXPECT_TRUE(body[v].x >= layout.world.min.x && body[v].x <= layout.world.max.x &&
                  body[v].y >= layout.world.min.y && body[v].y <= layout.world.max.y);
      EXPECT_TRUE(body[v].x >= scene.bodyWindow->min.x && body[v].x <= scene.bodyWindow->max.x &&
                  body[v].y >= scene.bodyWindow->min.y && body[v].y <= scene.bodyWindow->max.y);
    }
  }
  if (std::string(rig.example) == "biaxial") {  // lower, upper, left, right
    const Vec2 left = centroid(drawn[2]), right = centroid(drawn[3]);
    EXPECT_LT(left.x, scene.bodyWindow->min.x + kBodyWindowMargin * p.specimen.width + 1e-12) << "the left platen at the left";
    EXPECT_GT(right.x, scene.bodyWindow->max.x - kBodyWindowMargin * p.specimen.width - 1e-12) << "the right platen at the right";
  }
  visuals.writeCrackPictures(test);
  for (const char* picture : {"specimen.png", "crack_collapse.png"}) {
    EXPECT_GT(fs::file_size(dir / "pictures" / picture), 1000u) << picture;
  }

  // VTK reads the frame: the polygons and the names in the field data.
  if (!testing::pythonHas("vtk")) GTEST_SKIP() << "python3-vtk9 missing";
  std::ofstream(dir / "read.py") <<
      "import sys, vtk\n"
      "r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update(); d = r.GetOutput()\n"
      "names = d.GetFieldData().GetAbstractArray('body_name')\n"
      "print(d.GetNumberOfPolys(), d.GetCellData().GetArray('axial_force').GetNumberOfTuples())\n"
      "for k in range(names.GetNumberOfValues()): print(names.GetValue(k))\n";
  const testing::ProcessResult r =
      testing::runExecutable({"/usr/bin/python3", (dir / "read.py").string(), (dir / "vtk" / name).string()}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::size_t polys = 0, forces = 0;
  in >> polys >> forces;
  EXPECT_EQ(polys, rig.bodies);
  EXPECT_EQ(forces, rig.bodies);
  for (const Body& body : s.bodies) {
    std::string read;
    in >> read;
    EXPECT_EQ(read, body.name);
  }
}

INSTANTIATE_TEST_SUITE_P(
    rig, BodiesInOutputs,
    ::testing::Values(RigCase{"quick", {"specimen.width=0.04", "specimen.height=0.04"}, 2},
                      RigCase{"brazilian", {"specimen.diameter=0.04", "specimen.particle_size=0.004"}, 2},
                      RigCase{"tension", {"specimen.width=0.02", "specimen.height=0.04", "specimen.particle_size=0.0025"}, 2},
                      RigCase{"biaxial", {"specimen.width=0.04", "specimen.height=0.04"}, 4},
                      RigCase{"bending",
                              {"specimen.width=0.06", "specimen.height=0.02", "specimen.particle_size=0.0025",
                               "specimen.notch_depth=0.005", "loading.span=0.05"},
                              3}),
    [](const ::testing::TestParamInfo<RigCase>& info) { return std::string(info.param.example); });

}  // namespace
}  // namespace polycrack

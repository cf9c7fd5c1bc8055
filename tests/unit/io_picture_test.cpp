// PNG pictures (reports/picture): file, signature, size, and the colour at the centre of particles.
#include <gtest/gtest.h>
#include <unistd.h>

// cairo is a private dependency of polycrack; the test reads the PNG back with it.
#include <cairo/cairo.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "polycrack/reports/picture.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

// prefix of this file's temporary directories
class TempDir : public testing::TempDir {
 public:
  explicit TempDir(const std::string& name) : testing::TempDir("io_picture", name) {}
};

ConvexPolygon square(double x, double y, double side) {
  ConvexPolygon p;
  p.push({x, y});
  p.push({x + side, y});
  p.push({x + side, y + side});
  p.push({x, y + side});
  return p;
}

struct Pixel {
  int r, g, b;
};

// The pixel at (x, y) of a PNG file, decoded by cairo.
Pixel pixelOf(const fs::path& png, Vec2 at) {
  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  const int x = static_cast<int>(std::floor(at.x)), y = static_cast<int>(std::floor(at.y));
  std::uint32_t argb = 0;
  std::memcpy(&argb, data + y * stride + 4 * x, 4);  // native-endian 0xAARRGGBB
  cairo_surface_destroy(image);
  return {static_cast<int>((argb >> 16) & 0xff), static_cast<int>((argb >> 8) & 0xff), static_cast<int>(argb & 0xff)};
}

void expectColour(Pixel p, Rgb expected, const char* what) {
  EXPECT_NEAR(p.r, 255 * expected.r, 1.5) << what;
  EXPECT_NEAR(p.g, 255 * expected.g, 1.5) << what;
  EXPECT_NEAR(p.b, 255 * expected.b, 1.5) << what;
}

std::uint32_t bigEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

TEST(ioPicture, FieldColoursAndPngHeader) {
  const TempDir scratch("field");
  const fs::path& dir = scratch.path();
  // Three particles in a row: values 0 and 1 (the ends of the colour map) and no value.
  const std::vector<ConvexPolygon> polygons{square(0.0, 0.0, 0.1), square(0.1, 0.0, 0.1), square(0.2, 0.0, 0.1)};
  const std::vector<double> damage{0.0, 1.0, std::numeric_limits<double>::quiet_NaN()};
  const std::vector<Vec2> centroids{{0.05, 0.05}, {0.15, 0.05}, {0.25, 0.05}};
  const std::vector<std::uint32_t> first{0, 1}, second{1, 2};
  const std::vector<std::uint8_t> broken{0, 1};
  const std::vector<ConvexPolygon> platens{axisAlignedBox({-0.01, 0.1}, {0.31, 0.11}),
                                           axisAlignedBox({-0.01, -0.01}, {0.31, 0.0})};
  PictureScene scene;
  scene.width_px = 640;
  scene.height_px = 360;
  scene.title = "damage at the peak";
  scene.polygons = polygons;
  scene.values = damage;
  scene.valueName = "damage";
  scene.valueUnit = "-";
  scene.centroids = centroids;
  scene.barFirst = first;
  scene.barSecond = second;
  scene.barBroken = broken;
  scene.bodies = platens;
  const fs::path file = dir / "damage.png";
  writePicture(file, scene);

  std::ifstream in(file, std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  const std::string bytes = content.str();
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(bigEndian32(bytes, 16), 640u);  // width
  EXPECT_EQ(bigEndian32(bytes, 20), 360u);  // height

  const PictureLayout layout = layoutPicture(scene);
  // A quarter in from the centre, away from the bar lines through the centroids.
  auto inside = [&](std::size_t p) { return layout.toPixel(centroids[p] + Vec2{-0.02, 0.02}); };
  expectColour(pixelOf(file, inside(0)), colormapColour(Colormap::Sequential, 0.0), "value 0");
  expectColour(pixelOf(file, inside(1)), colormapColour(Colormap::Sequential, 1.0), "value 1");
  expectColour(pixelOf(file, inside(2)), kNoValueColour, "no value");
  expectColour(pixelOf(file, {2.0, 2.0}), {1.0, 1.0, 1.0}, "background");
  const Pixel platen = pixelOf(file, layout.toPixel({0.15, 0.105}));
  EXPECT_LT(platen.r + platen.g + platen.b, 3 * 80) << "platens are dark";
  const Pixel crack = pixelOf(file, layout.toPixel({0.2, 0.05}));  // the broken bar, drawn across
  EXPECT_GT(crack.r, 150);
  EXPECT_LT(crack.g, 80);
  for (const auto& entry : fs::directory_iterator(dir)) EXPECT_EQ(entry.path(), file);  // no temporary left
}

TEST(ioPicture, SingleColourAndDivergingMap) {
  const TempDir scratch("colours");
  const fs::path& dir = scratch.path();
  const std::vector<ConvexPolygon> polygons{square(0.0, 0.0, 1.0), square(1.0, 0.0, 1.0)};
  PictureScene scene;
  scene.width_px = 200;
  scene.height_px = 100;
  scene.polygons = polygons;
  scene.fill = {0.2, 0.4, 0.6};
  writePicture(dir / "plain.png", scene);
  const PictureLayout plain = layoutPicture(scene);
  expectColour(pixelOf(dir / "plain.png", plain.toPixel({0.5, 0.5})), scene.fill, "fill");
  expectColour(pixelOf(dir / "plain.png", plain.toPixel({1.5, 0.5})), scene.fill, "fill");

  const std::vector<double> stress{-2.0e7, 1.0e7};  // diverging: symmetric range [-2e7, 2e7] Pa
  scene.values = stress;
  scene.colormap = Colormap::Diverging;
  scene.valueName = "sigma_yy";
  scene.valueUnit = "Pa";
  writePicture(dir / "stress.png", scene);
  const PictureLayout layout = layoutPicture(scene);
  expectColour(pixelOf(dir / "stress.png", layout.toPixel({0.5, 0.5})), colormapColour(Colormap::Diverging, 0.0), "-2e7");
  expectColour(pixelOf(dir / "stress.png", layout.toPixel({1.5, 0.5})), colormapColour(Colormap::Diverging, 0.75), "1e7");

  // `lighter` (an aggregate): its fill under a white veil of opacity 0.35 (cairo's OVER:
  // 0.65 c + 0.35), the other polygon untouched.
  const std::vector<std::uint8_t> lighter{0, 1};
  scene.lighter = lighter;
  writePicture(dir / "lighter.png", scene);
  const Rgb c = colormapColour(Colormap::Diverging, 0.75);
  expectColour(pixelOf(dir / "lighter.png", layout.toPixel({0.5, 0.5})), colormapColour(Colormap::Diverging, 0.0), "not lighter");
  expectColour(pixelOf(dir / "lighter.png", layout.toPixel({1.5, 0.5})),
               {0.65 * c.r + 0.35, 0.65 * c.g + 0.35, 0.65 * c.b + 0.35}, "lighter");
  const std::vector<std::uint8_t> wrongSize{1};
  scene.lighter = wrongSize;
  EXPECT_THROW(writePicture(dir / "bad.png", scene), std::invalid_argument);
}

// The rig's bodies as drawn: a long lower platen and a lateral platen clipped to the window (bars
// beside the specimen), a small octagonal nose on top whole, a body outside the window left out.
// The layout's world box holds every drawn polygon and no more than the window; the drawn parts
// are dark, the platen's part outside the window is not drawn.
TEST(ioPicture, BodiesDrawnClippedToTheWindow) {
  const TempDir scratch("bodies");
  const std::vector<ConvexPolygon> specimen{square(0.0, 0.0, 0.1)};
  ConvexPolygon nose;  // circumradius 5 mm on the top face
  for (int v = 0; v < 8; ++v) {
    const double a = M_PI / 8.0 + M_PI / 4.0 * v;
    nose.push({0.05 + 0.005 * std::cos(a), 0.105 + 0.005 * std::sin(a)});
  }
  const std::vector<ConvexPolygon> bodies{axisAlignedBox({-1.0, -0.5}, {1.0, 0.0}),   // lower platen, 2 m long
                                          axisAlignedBox({-0.05, 0.0}, {0.0, 0.1}),   // left platen
                                          nose, axisAlignedBox({5.0, 5.0}, {6.0, 6.0}), ConvexPolygon{}};
  PictureScene scene;
  scene.width_px = 400;
  scene.height_px = 400;
  scene.polygons = specimen;
  scene.bodies = bodies;
  scene.bodyWindow = WorldBox{{-0.02, -0.02}, {0.12, 0.12}};
  const std::vector<BoxClippedPolygon> drawn = drawnBodies(scene);
  ASSERT_EQ(drawn.size(), 3u) << "the body outside the window and the one without a polygon are left out";
  EXPECT_NEAR(signedArea(drawn[0]), 0.14 * 0.02, 1e-12 * 0.14 * 0.02) << "the platen, cut to a bar";
  EXPECT_NEAR(signedArea(drawn[1]), 0.02 * 0.1, 1e-12 * 0.02 * 0.1) << "the lateral platen, cut to a bar";
  ASSERT_EQ(drawn[2].count, nose.count) << "the nose whole";
  for (int v = 0; v < nose.count; ++v) EXPECT_EQ(drawn[2][v], nose[v]);

  const PictureLayout layout = layoutPicture(scene);
  for (const BoxClippedPolygon& body : drawn) {
    for (int v = 0; v < body.count; ++v) {
      EXPECT_TRUE(body[v].x >= layout.world.min.x && body[v].x <= layout.world.max.x &&
                  body[v].y >= layout.world.min.y && body[v].y <= layout.world.max.y)
          << "a drawn body's vertex outside the layout's world box";
    }
  }
  EXPECT_EQ(layout.world.min, (Vec2{-0.02, -0.02})) << "the platens reach the window's corner";
  EXPECT_EQ(layout.world.max.x, 0.12) << "the lower platen's bar reaches the window's side";
  EXPECT_NEAR(layout.world.max.y, 0.105 + 0.005 * std::sin(3.0 * M_PI / 8.0), 1e-15) << "the nose's top";

  const fs::path file = scratch.path() / "bodies.png";
  writePicture(file, scene);
  for (Vec2 at : {Vec2{0.05, -0.01}, Vec2{-0.01, 0.05}, Vec2{0.05, 0.105}}) {
    const Pixel p = pixelOf(file, layout.toPixel(at));
    EXPECT_LT(p.r + p.g + p.b, 3 * 80) << "a drawn body is dark at (" << at.x << ", " << at.y << ")";
  }
  // Below the window (within the image: the window is wider than high): the platen's part
  // outside the window is not drawn.
  const Vec2 below = layout.toPixel({0.05, -0.025});
  ASSERT_LT(below.y, scene.height_px);
  expectColour(pixelOf(file, below), {1.0, 1.0, 1.0}, "platen beyond the window");
}

TEST(ioPicture, LabelsUseSiPrefixes) {
  EXPECT_EQ(formatWithPrefix(-2.53e7, "Pa"), "-25.3 MPa");
  EXPECT_EQ(formatWithPrefix(0.0021, "m"), "2.1 mm");
  EXPECT_EQ(formatWithPrefix(0.0, "N"), "0 N");
  EXPECT_EQ(formatWithPrefix(0.25, "-"), "0.25");
}

TEST(ioPicture, BadInputThrows) {
  PictureScene scene;
  scene.width_px = 4;
  EXPECT_THROW(renderPng(scene), std::invalid_argument);
  const std::vector<ConvexPolygon> polygons{square(0.0, 0.0, 1.0)};
  const std::vector<double> two{1.0, 2.0};
  scene.width_px = 100;
  scene.polygons = polygons;
  scene.values = two;
  EXPECT_THROW(renderPng(scene), std::invalid_argument);
}

}  // namespace
}  // namespace polycrack

#pragma once
// PNG pictures of a particle scene with cairo (crack patterns, fields): particles as filled
// polygons in world coordinates (fitted into the image with a margin, y up), coloured by one
// colour or by a per-particle field through a colour map with a colour bar in physical units;
// bars as thin grey lines, broken bars marked in red; the rig's bodies as dark polygons, clipped
// to a view window around the specimen; a title.
// Plain arrays in, no dependency on the engine. Written atomically (write, then rename).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/geometry/box_clip.hpp"
#include "polycrack/geometry/convex_polygon.hpp"
#include "polycrack/geometry/polygon_list.hpp"
#include "polycrack/reports/colormap.hpp"

namespace polycrack {

struct WorldBox {
  Vec2 min;  // [m]
  Vec2 max;  // [m]
};

// How a broken bar is marked: across the bar at its midpoint (the crack face between the two
// particles, so that broken bars join into crack lines) or along the bar.
enum class BrokenBarMark { Across, Along };

struct PictureScene {
  int width_px = 1000;
  int height_px = 1000;
  std::string title;  // "" = none

  // Particles (world coordinates [m]).
  PolygonList polygons;
  Rgb fill{0.78, 0.74, 0.66};          // used when `values` is empty
  std::span<const double> values;      // one per polygon, in SI units; NaN = no value (grey)
  Colormap colormap = Colormap::Sequential;
  std::optional<double> valueMin;      // colour range; default: the finite values' range
  std::optional<double> valueMax;      // (diverging: symmetric about 0, +-max |value|)
  std::string valueName;               // colour bar label, e.g. "sigma_yy"
  std::string valueUnit;               // SI unit of `values`, e.g. "Pa" (labels get a prefix: MPa); "" or "-"
  // Per polygon (empty = none): 1 draws it lighter, under a translucent white veil over its fill,
  // e.g. the aggregates of a mesostructure (specimen.hpp Phase) in a damage picture.
  std::span<const std::uint8_t> lighter;

  // Bars between particle centroids: first[b], second[b] index `centroids`.
  std::span<const Vec2> centroids;
  std::span<const std::uint32_t> barFirst;
  std::span<const std::uint32_t> barSecond;
  std::span<const std::uint8_t> barBroken;  // 0 intact, 1 broken; one per bar
  bool drawIntactBars = true;
  BrokenBarMark brokenMark = BrokenBarMark::Across;
  // Crack traces drawn as the broken bars' marks: the k-th from traces[2k] to traces[2k + 1]
  // (world coordinates [m]; e.g. the broken faces of a 3D specimen cut by a plane).
  std::span<const Vec2> traces;

  // The rig's bodies (platens, strips, supports, a nose, grips: world polygons [m], convex, CCW),
  // filled dark; with a window, only their parts inside it (geometry/box_clip), so that a long
  // platen shows as a bar beside the specimen and a small support whole.
  PolygonList bodies;
  std::optional<WorldBox> bodyWindow;
};

// The bodies as drawn: each clipped to the window (when there is one), those with nothing left
// inside it (or without a polygon) left out.
std::vector<BoxClippedPolygon> drawnBodies(const PictureScene& scene);

// World -> pixel mapping of a scene (pixel (0, 0) top left, y down).
struct PictureLayout {
  double scale = 1.0;   // [px/m]
  Vec2 worldOrigin{};   // world point drawn at `pixelOrigin`
  Vec2 pixelOrigin{};
  WorldBox world{};     // the world box fitted into the drawing area: particles and drawn bodies [m]
  Vec2 toPixel(Vec2 world) const {
    return {pixelOrigin.x + scale * (world.x - worldOrigin.x), pixelOrigin.y - scale * (world.y - worldOrigin.y)};
  }
};

PictureLayout layoutPicture(const PictureScene& scene);
// The PNG file content.
std::string renderPng(const PictureScene& scene);
// renderPng, written atomically to `file`; throws std::runtime_error naming the file.
void writePicture(const std::filesystem::path& file, const PictureScene& scene);

// "25.3 MPa", "3.5 m" (SI prefix from p to G, 3 significant digits); a unit of "" or "-" gives
// the plain number.
std::string formatWithPrefix(double value, std::string_view unit);

}  // namespace polycrack

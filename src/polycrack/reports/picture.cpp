// Particle pictures with cairo (picture.hpp).
//
// Layout (pixels): a margin all round, the title band on top, the colour bar band on the right
// when particles carry values; the world bounding box of the particles and the drawn bodies is
// scaled uniformly into the rest and centred, y up. Drawing order: particles (fill, thin edges),
// intact bars, broken bars, bodies, title, colour bar.
#include "polycrack/reports/picture.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "polycrack/formats/atomic_file.hpp"

// fontconfig (behind cairo's text) keeps its configuration for the life of the process and loses
// some pointers to it; LeakSanitizer reports those at exit (ASan CI), also for the app and for any
// test that draws a picture. This hook of the sanitizer runtime (weak, unused without sanitizers)
// suppresses exactly those reports. Only one definition may exist per executable.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }

namespace polycrack {
namespace {

// The opacity of the white veil over a `lighter` polygon: enough to tell an aggregate from the
// mortar at any damage colour, little enough to read its colour.
constexpr double kLighterVeil = 0.35;

struct Bands {
  double margin = 0.0;      // [px]
  double titleHeight = 0.0; // [px], 0 without a title
  double titleFont = 0.0;   // [px]
  double barBand = 0.0;     // [px], 0 without values
  double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;  // the drawing area [px]
};

Bands bandsOf(const PictureScene& scene) {
  Bands b;
  const double small = std::min(scene.width_px, scene.height_px);
  b.margin = 0.04 * small;
  b.titleFont = std::clamp(0.026 * small, 9.0, 28.0);
  b.titleHeight = scene.title.empty() ? 0.0 : 1.8 * b.titleFont;
  b.barBand = scene.values.empty() ? 0.0 : std::max(0.2 * scene.width_px, 60.0);
  b.left = b.margin;
  b.top = b.margin + b.titleHeight;
  b.right = std::max(b.left + 1.0, scene.width_px - b.margin - b.barBand);
  b.bottom = std::max(b.top + 1.0, scene.height_px - b.margin);
  return b;
}

struct ValueRange {
  double lo = 0.0, hi = 1.0;
  double normalized(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.5; }
};

ValueRange valueRangeOf(const PictureScene& scene) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : scene.values) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;  // no finite value
  if (scene.colormap == Colormap::Diverging) {
    const double a = std::max(std::abs(lo), std::abs(hi));
    lo = -a;
    hi = a;
  }
  return {scene.valueMin.value_or(lo), scene.valueMax.value_or(hi)};
}

// cairo objects with their destructors.
struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

void setColour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void polygonPath(cairo_t* cr, const PictureLayout& layout, PolygonView polygon) {
  for (int v = 0; v < polygon.count; ++v) {
    const Vec2 p = layout.toPixel(polygon[v]);
    if (v == 0) cairo_move_to(cr, p.x, p.y);
    else cairo_line_to(cr, p.x, p.y);
  }
  cairo_close_path(cr);
}

void line(cairo_t* cr, Vec2 a, Vec2 b) {
  cairo_move_to(cr, a.x, a.y);
  cairo_line_to(cr, b.x, b.y);
}

void centredText(cairo_t* cr, const std::string& text, double x, double y) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, x - extents.width / 2 - extents.x_bearing, y);
  cairo_show_text(cr, text.c_str());
}

// Exponent (multiple of 3) and prefix for numbers around `magnitude`.
int prefixExponent(double magnitude) {
  if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return 0;
  return std::clamp(static_cast<int>(std::floor(std::log10(magnitude) / 3.0)) * 3, -12, 9);
}

const char* prefixFor(int exponent) {
  switch (exponent) {
    case -12: return "p";
    case -9: return "n";
    case -6: return "\u00b5";
    case -3: return "m";
    case 3: return "k";
    case 6: return "M";
    case 9: return "G";
    default: return "";
  }
}

std::string formatScaled(double value, std::string_view unit, int exponent) {
  char number[64];
  if (unit.empty() || unit == "-") {
    std::snprintf(number, sizeof number, "%.3g", value);
    return number;
  }
  std::snprintf(number, sizeof number, "%.3g ", value / std::pow(10.0, exponent));
  std::string text = number;
  text.append(prefixFor(exponent)).append(unit);
  return text;
}

void drawColourBar(cairo_t* cr, const PictureScene& scene, const Bands& bands, const ValueRange& range) {
  const double x = scene.width_px - bands.margin - 0.75 * bands.barBand;
  const double barWidth = std::max(0.14 * bands.barBand, 8.0);
  const double font = std::clamp(0.1 * bands.barBand, 8.0, 24.0);
  const double top = bands.top + 2.5 * font, bottom = bands.bottom - font;
  if (bottom <= top) return;
  constexpr int kStrips = 256;
  for (int s = 0; s < kStrips; ++s) {  // strip s covers t in [s, s + 1] / kStrips, bottom up
    const double y0 = bottom - (bottom - top) * (s + 1) / kStrips, y1 = bottom - (bottom - top) * s / kStrips;
    setColour(cr, colormapColour(scene.colormap, (s + 0.5) / kStrips));
    cairo_rectangle(cr, x, y0, barWidth, y1 - y0 + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x, top, barWidth, bottom - top);
  cairo_stroke(cr);

  const int exponent = prefixExponent(std::max(std::abs(range.lo), std::abs(range.hi)));
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font);
  const double ticks[3] = {range.lo, 0.5 * (range.lo + range.hi), range.hi};
  for (double value : ticks) {
    const double y = bottom - (bottom - top) * range.normalized(value);
    line(cr, {x + barWidth, y}, {x + barWidth + 0.3 * font, y});
    cairo_stroke(cr);
    cairo_move_to(cr, x + barWidth + 0.5 * font, y + 0.35 * font);
    cairo_show_text(cr, formatScaled(value, scene.valueUnit, exponent).c_str());
  }
  // The label above the bar, shrunk to the width of the band when it is long.
  const std::string label = scene.valueName.empty() ? std::string("value") : scene.valueName;
  cairo_text_extents_t extents;
  cairo_text_extents(cr, label.c_str(), &extents);
  const double room = bands.barBand - 0.2 * bands.margin;
  if (extents.width > room && extents.width > 0.0) cairo_set_font_size(cr, font * room / extents.width);
  cairo_text_extents(cr, label.c_str(), &extents);
  const double centre = std::min(x + 0.5 * barWidth, scene.width_px - 0.1 * bands.margin - 0.5 * extents.width);
  centredText(cr, label, centre, top - 1.2 * font);
}

}  // namespace

std::string formatWithPrefix(double value, std::string_view unit) {
  return formatScaled(value, unit, prefixExponent(std::abs(value)));
}

std::vector<BoxClippedPolygon> drawnBodies(const PictureScene& scene) {
  std::vector<BoxClippedPolygon> drawn;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const PolygonView body = scene.bodies[b];
    if (body.count < 3) continue;
    BoxClippedPolygon polygon;
    if (scene.bodyWindow) {
      polygon = clipToBox(body, scene.bodyWindow->min, scene.bodyWindow->max);
    } else {
      for (int v = 0; v < body.count; ++v) polygon.push(body[v]);
    }
    if (polygon.count >= 3) drawn.push_back(polygon);
  }
  return drawn;
}

PictureLayout layoutPicture(const PictureScene& scene) {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi = -lo;
  auto include = [&](Vec2 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  for (std::size_t p = 0; p < scene.polygons.size(); ++p) {
    const PolygonView polygon = scene.polygons[p];
    for (int v = 0; v < polygon.count; ++v) include(polygon[v]);
  }
  for (const BoxClippedPolygon& body : drawnBodies(scene)) {
    for (int v = 0; v < body.count; ++v) include(body[v]);
  }
  if (!(lo.x <= hi.x)) lo = {0.0, 0.0}, hi = {1.0, 1.0};  // nothing to draw
  const double size = std::max(hi.x - lo.x, hi.y - lo.y);
  const double pad = size > 0.0 ? 0.0 : 0.5;  // a single point
  lo -= Vec2{pad, pad};
  hi += Vec2{pad, pad};

  const Bands bands = bandsOf(scene);
  PictureLayout layout;
  layout.scale = std::min((bands.right - bands.left) / std::max(hi.x - lo.x, 1e-300),
                          (bands.bottom - bands.top) / std::max(hi.y - lo.y, 1e-300));
  layout.worldOrigin = 0.5 * (lo + hi);
  layout.pixelOrigin = {0.5 * (bands.left + bands.right), 0.5 * (bands.top + bands.bottom)};
  layout.world = {lo, hi};
  return layout;
}

std::string renderPng(const PictureScene& scene) {
  if (scene.width_px < 16 || scene.height_px < 16 || scene.width_px > 16384 || scene.height_px > 16384) {
    throw std::invalid_argument("picture: size must be 16 to 16384 pixels per side");
  }
  if (!scene.values.empty() && scene.values.size() != scene.polygons.size()) {
    throw std::invalid_argument("picture: one value per polygon expected");
  }
  if (!scene.lighter.empty() && scene.lighter.size() != scene.polygons.size()) {
    throw std::invalid_argument("picture: lighter must have one entry per polygon");
  }
  const std::size_t bars = scene.barFirst.size();
  if (scene.barSecond.size() != bars || scene.barBroken.size() != bars) {
    throw std::invalid_argument("picture: barFirst, barSecond and barBroken must have one entry per bar");
  }
  if (scene.traces.size() % 2 != 0) throw std::invalid_argument("picture: traces come in pairs of end points");
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, scene.width_px, scene.height_px));
  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface.get()));
  cairo_t* cr = context.get();
  const PictureLayout layout = layoutPicture(scene);
  const Bands bands = bandsOf(scene);
  const double small = std::min(scene.width_px, scene.height_px);

  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);

  // Particles: fill by colour or value, then a thin translucent edge.
  const ValueRange range = valueRangeOf(scene);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, std::max(0.3, 0.0006 * small));
  for (std::size_t p = 0; p < scene.polygons.size(); ++p) {
    polygonPath(cr, layout, scene.polygons[p]);
    const Rgb colour = scene.values.empty() ? scene.fill
                       : std::isfinite(scene.values[p]) ? colormapColour(scene.colormap, range.normalized(scene.values[p]))
                                                        : kNoValueColour;
    setColour(cr, colour);
    cairo_fill_preserve(cr);
    if (!scene.lighter.empty() && scene.lighter[p] != 0) {
      cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, kLighterVeil);
      cairo_fill_preserve(cr);
    }
    cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.25);
    cairo_stroke(cr);
  }

  // Bars: intact thin grey, broken red (across: the crack face at the bar's midpoint).
  auto barEnds = [&](std::size_t b, Vec2* a, Vec2* c) {
    if (scene.barFirst[b] >= scene.centroids.size() || scene.barSecond[b] >= scene.centroids.size()) {
      throw std::invalid_argument("picture: bar " + std::to_string(b) + " joins a particle beyond the centroids");
    }
    *a = scene.centroids[scene.barFirst[b]];
    *c = scene.centroids[scene.barSecond[b]];
  };
  if (scene.drawIntactBars) {
    cairo_set_source_rgba(cr, 0.35, 0.35, 0.35, 0.8);
    cairo_set_line_width(cr, std::max(0.4, 0.0008 * small));
    for (std::size_t b = 0; b < bars; ++b) {
      if (scene.barBroken[b]) continue;
      Vec2 a, c;
      barEnds(b, &a, &c);
      line(cr, layout.toPixel(a), layout.toPixel(c));
    }
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0.85, 0.08, 0.08);
  cairo_set_line_width(cr, std::max(1.2, 0.0025 * small));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t b = 0; b < bars; ++b) {
    if (!scene.barBroken[b]) continue;
    Vec2 a, c;
    barEnds(b, &a, &c);
    if (scene.brokenMark == BrokenBarMark::Along) {
      line(cr, layout.toPixel(a), layout.toPixel(c));
    } else {
      const Vec2 middle = 0.5 * (a + c), halfAcross = 0.5 * perp(c - a);
      line(cr, layout.toPixel(middle - halfAcross), layout.toPixel(middle + halfAcross));
    }
  }
  for (std::size_t k = 0; k + 1 < scene.traces.size(); k += 2) {
    line(cr, layout.toPixel(scene.traces[k]), layout.toPixel(scene.traces[k + 1]));
  }
  cairo_stroke(cr);

  cairo_set_source_rgb(cr, 0.18, 0.18, 0.22);
  for (const BoxClippedPolygon& body : drawnBodies(scene)) polygonPath(cr, layout, body);
  cairo_fill(cr);

  if (!scene.title.empty()) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, bands.titleFont);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    centredText(cr, scene.title, 0.5 * scene.width_px, bands.margin + 1.1 * bands.titleFont);
  }
  if (!scene.values.empty()) drawColourBar(cr, scene, bands, range);

  cairo_surface_flush(surface.get());
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(
      surface.get(),
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("picture: cairo cannot encode the PNG: ") + cairo_status_to_string(status));
  }
  return png;
}

void writePicture(const std::filesystem::path& file, const PictureScene& scene) {
  writeFileAtomically(file, renderPng(scene));
}

}  // namespace polycrack

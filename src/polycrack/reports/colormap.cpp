#include "polycrack/reports/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace polycrack {
namespace {

struct Rgb8 {
  std::uint8_t r, g, b;
};

// matplotlib colormaps sampled at i / 16 (sRGB, 0..255).
constexpr Rgb8 kViridis[17] = {{68, 1, 84},    {72, 24, 106},  {71, 45, 123},  {66, 64, 134},  {59, 82, 139},
                               {51, 99, 141},  {44, 114, 142}, {38, 130, 142}, {33, 145, 140}, {31, 160, 136},
                               {40, 174, 128}, {63, 188, 115}, {94, 201, 98},  {132, 212, 75}, {173, 220, 48},
                               {216, 226, 25}, {253, 231, 37}};
constexpr Rgb8 kCoolWarm[17] = {{59, 76, 192},   {78, 104, 216},  {98, 130, 234},  {119, 154, 247}, {141, 176, 254},
                                {163, 194, 254}, {185, 208, 249}, {204, 217, 237}, {221, 220, 220}, {236, 211, 197},
                                {245, 196, 172}, {247, 176, 147}, {244, 152, 122}, {235, 125, 98},  {221, 95, 75},
                                {202, 59, 55},   {180, 4, 38}};

}  // namespace

Rgb colormapColour(Colormap map, double t) {
  if (std::isnan(t)) return kNoValueColour;
  const Rgb8* samples = map == Colormap::Sequential ? kViridis : kCoolWarm;
  const double x = std::clamp(t, 0.0, 1.0) * 16.0;
  const int i = std::min(static_cast<int>(x), 15);
  const double f = x - i;
  auto mix = [f](std::uint8_t a, std::uint8_t b) { return ((1.0 - f) * a + f * b) / 255.0; };
  return {mix(samples[i].r, samples[i + 1].r), mix(samples[i].g, samples[i + 1].g), mix(samples[i].b, samples[i + 1].b)};
}

}  // namespace polycrack
